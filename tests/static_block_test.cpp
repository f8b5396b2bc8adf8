// common/static_block.hpp must give each thread exactly the iterations that
// `omp for schedule(static)` gives it: the bond and pair loops split by hand
// with it, and the other passes with the pragma, and both must touch the same
// particles from the same thread (and sum in the same order as before).
#include "common/static_block.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <vector>

#include "common/bool_dispatch.hpp"

namespace capsim {
namespace {

// Which thread libgomp's static schedule runs each of n iterations on, and how many threads it ran.
int owners_of_iterations(std::int64_t n, int threads, std::vector<int>& owner) {
  owner.assign(static_cast<std::size_t>(n), -1);
  int team = 0;
#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    team = omp_get_num_threads();
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) owner[static_cast<std::size_t>(k)] = omp_get_thread_num();
  }
  return team;
}

TEST(StaticBlock, GivesEachThreadTheIterationsOfTheStaticSchedule) {
  omp_set_dynamic(0);
  for (const std::int64_t n : {0, 1, 2, 3, 7, 100, 15761})
    for (const int threads : {1, 2, 3, 4}) {
      std::vector<int> owner;
      const int team = owners_of_iterations(n, threads, owner);
      std::int64_t next = 0;
      for (int t = 0; t < team; ++t) {
        const StaticBlock b = static_block(n, t, team);
        EXPECT_EQ(b.begin, next) << "n " << n << ", thread " << t << " of " << team;
        for (std::int64_t k = b.begin; k < b.end; ++k) ASSERT_EQ(owner[static_cast<std::size_t>(k)], t) << "n " << n;
        next = b.end;
      }
      EXPECT_EQ(next, n) << "the blocks of " << team << " threads tile all " << n << " iterations";
    }
}

TEST(BoolDispatch, PassesEachFlagAsItsCompileTimeValue) {
  for (int bits = 0; bits < 8; ++bits) {
    const bool a = bits & 4, b = bits & 2, c = bits & 1;
    const int got = with_flags(a, b, c, [](auto A, auto B, auto C) {
      static_assert(std::is_same_v<decltype(A), std::true_type> || std::is_same_v<decltype(A), std::false_type>);
      return 4 * int(decltype(A)::value) + 2 * int(decltype(B)::value) + int(decltype(C)::value);
    });
    EXPECT_EQ(got, bits);
    EXPECT_EQ(with_flags(a, b, [](auto A, auto B) { return 2 * int(A()) + int(B()); }), bits >> 1);
  }
}

}  // namespace
}  // namespace capsim
