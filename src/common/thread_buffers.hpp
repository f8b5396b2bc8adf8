#pragma once
// Per-thread accumulation arrays for half-list pair loops. Each thread adds
// into its own copy; reduce() sums the copies in thread order, so a fixed
// thread count gives bit-identical sums run to run.
#include <vector>

#include "common/vec3.hpp"

namespace capsim {

template <typename T>
class ThreadBuffers {
 public:
  void resize(int threads, std::size_t n, const T& zero) {
    zero_ = zero;
    buffers_.assign(static_cast<std::size_t>(threads), std::vector<T>(n, zero));
  }
  int threads() const { return static_cast<int>(buffers_.size()); }
  std::vector<T>& of(int thread) { return buffers_[static_cast<std::size_t>(thread)]; }

  // Sums element i over threads into out[i] (+=) and clears the buffers.
  // Call inside an OpenMP parallel region: each thread reduces a slice.
  void reduce_into(std::vector<T>& out, std::size_t begin, std::size_t end) {
#pragma omp for schedule(static)
    for (std::size_t i = begin; i < end; ++i) {
      for (auto& b : buffers_) {
        out[i] += b[i];
        b[i] = zero_;
      }
    }
  }

 private:
  T zero_{};
  std::vector<std::vector<T>> buffers_;
};

}  // namespace capsim

#include <omp.h>

#include <array>

namespace capsim {

// Per-thread partial sums of a scalar, added in thread order so that the
// total does not depend on which thread finishes first. Lives on the stack:
// force terms create one per call, inside the step loop.
class OrderedSum {
 public:
  static constexpr int kMaxThreads = 64;  // Simulation rejects more
  double& local() { return parts_[static_cast<std::size_t>(omp_get_thread_num()) * kStride]; }
  double total() const {
    double s = 0;
    for (std::size_t t = 0; t < parts_.size(); t += kStride) s += parts_[t];
    return s;
  }

 private:
  static constexpr std::size_t kStride = 8;  // one cache line per thread
  std::array<double, kMaxThreads * kStride> parts_{};
};

}  // namespace capsim
