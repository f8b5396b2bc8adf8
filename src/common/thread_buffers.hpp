#pragma once
// Per-thread accumulation arrays for half-list pair loops. Thread 0 adds
// straight into the destination array (bound with bind()); every other thread
// adds into its own copy, and reduce_into() adds the copies in thread order.
// A fixed thread count thus gives bit-identical sums run to run, one thread
// needs no copy and no reduction at all, and T threads keep T - 1 copies.
#include <vector>

#include "common/error.hpp"
#include "common/vec3.hpp"

namespace capsim {

template <typename T>
class ThreadBuffers {
 public:
  // `target` is the destination of the sums and thread 0's buffer; it must
  // outlive this object and keep its size n. The caller zeroes it before the
  // terms add to it (as for the sums: out = 0 + b0 + b1 + ...).
  void bind(int threads, std::vector<T>& target, const T& zero) {
    if (threads < 1) throw Error("internal: ThreadBuffers needs at least one thread");
    zero_ = zero;
    target_ = &target;
    size_ = target.size();
    buffers_.assign(static_cast<std::size_t>(threads - 1), std::vector<T>(target.size(), zero));
  }
  bool bound_to(const std::vector<T>& target) const { return target_ == &target && target.size() == size_; }
  int threads() const { return static_cast<int>(buffers_.size()) + 1; }
  std::vector<T>& of(int thread) { return thread == 0 ? *target_ : buffers_[static_cast<std::size_t>(thread - 1)]; }

  // Adds element i of threads 1.. to the target (in thread order) and clears
  // their copies. Call inside an OpenMP parallel region: each thread reduces a slice.
  void reduce_into_target(std::size_t begin, std::size_t end) {
    if (buffers_.empty()) return;
    std::vector<T>& out = *target_;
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
  std::vector<T>* target_ = nullptr;
  std::size_t size_ = 0;
  std::vector<std::vector<T>> buffers_;
};

}  // namespace capsim
