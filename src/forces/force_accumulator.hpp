#pragma once
// Where every force term adds its contributions: per-thread force and
// stiffness buffers (thread 0's are the particle arrays themselves), summed in
// thread order into the particle arrays. The thread count bound here is the
// team of every parallel region that adds to them (`num_threads(threads())`).
#include <omp.h>

#include <algorithm>
#include <initializer_list>

#include "common/ordered_sum.hpp"
#include "common/thread_buffers.hpp"
#include "particles/block_loops.hpp"
#include "particles/particle_system.hpp"

namespace capsim {

struct ForceAccumulator {
  ThreadBuffers<Vec3> force;        // N
  ThreadBuffers<double> stiffness;  // N/m, sum of pair stiffnesses per particle (adaptive dt)
  bool track_stiffness = false;
  bool track_energy = false;
  double potential_energy = 0;  // J, summed by terms when track_energy

  // Binds the destinations: p.force (N) and `stiff` (N/m), one entry per particle.
  void bind(int threads, ParticleSystem& p, std::vector<double>& stiff) {
    force.bind(threads, p.force, Vec3::Zero());
    stiffness.bind(threads, stiff, 0.0);
  }
  int threads() const { return force.threads(); }
  static int thread() { return omp_get_thread_num(); }

  // Zeroes p.force and `stiff` (the bound destinations) of the particles of `blocks` before
  // the terms add to them, in parallel over the kind blocks that the force passes split the
  // same way, so each thread zeroes the lines its own passes then write (the serial fill it
  // replaces was 1.5 % of the instructions, all on one core). The drift pass zeroes the free
  // particles' own (integrate/).
  void clear(ParticleSystem& p, std::vector<double>& stiff, std::initializer_list<IndexRange> blocks) const {
    Vec3* const f = p.force.data();
    double* const k = stiff.data();
#pragma omp parallel num_threads(threads())
    for_each_in_blocks(blocks, [=](std::uint32_t i) {
      f[i] = Vec3::Zero();
      k[i] = 0.0;
    });
  }

  // Zeroes p.force alone of the particles of `blocks` (a pass that adds no stiffness: the slow
  // class's under integrator.respa > 1, which keeps the fast pass's stiffness sums).
  void clear_forces(ParticleSystem& p, std::initializer_list<IndexRange> blocks) const {
    Vec3* const f = p.force.data();
#pragma omp parallel num_threads(threads())
    for_each_in_blocks(blocks, [=](std::uint32_t i) { f[i] = Vec3::Zero(); });
  }

  // Adds the other threads' buffers into the bound p.force and stiffness (which the
  // caller zeroed before the terms ran): both in one loop, one pass and one barrier, each
  // element summed in thread order as ThreadBuffers::reduce_into_target does.
  void reduce(const ParticleSystem& p) {
    const int threads = force.threads();
    if (threads == 1) return;
    const auto n = static_cast<std::int64_t>(p.size());
    const bool with_stiffness = track_stiffness;
    std::vector<Vec3*> f(static_cast<std::size_t>(threads));
    std::vector<double*> k(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
      f[static_cast<std::size_t>(t)] = force.of(t).data();
      k[static_cast<std::size_t>(t)] = stiffness.of(t).data();
    }
    Vec3* const* const fp = f.data();
    double* const* const kp = k.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::int64_t i = 0; i < n; ++i)
      for (int t = 1; t < threads; ++t) {
        fp[0][i] += fp[t][i];
        fp[t][i] = Vec3::Zero();
        if (with_stiffness) {
          kp[0][i] += kp[t][i];
          kp[t][i] = 0.0;
        }
      }
  }

  // Zeroes the other threads' buffers after a pass that stopped before its reduction (a term
  // threw), so that the next pass starts from zero as reduce() would have left them.
  void discard() {
    for (int t = 1; t < threads(); ++t) {
      std::vector<Vec3>& f = force.of(t);
      std::vector<double>& k = stiffness.of(t);
      std::fill(f.begin(), f.end(), Vec3::Zero());
      std::fill(k.begin(), k.end(), 0.0);
    }
  }
};

}  // namespace capsim
