#pragma once
// The contiguous block of iterations [begin, end) that OpenMP's schedule(static)
// (no chunk size) gives thread `t` of `threads` in libgomp: n / threads each, the
// first n % threads threads one more. Loops that split their iterations by hand
// with it touch the same particles from the same thread as the `omp for` loops,
// and sum in the same order.
#include <algorithm>
#include <cstdint>

namespace capsim {

struct StaticBlock {
  std::int64_t begin, end;
};

inline StaticBlock static_block(std::int64_t n, std::int64_t t, std::int64_t threads) {
  const std::int64_t q = n / threads, rem = n % threads;
  const std::int64_t begin = t * q + std::min(t, rem);
  return {begin, begin + q + (t < rem ? 1 : 0)};
}

}  // namespace capsim
