#pragma once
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
