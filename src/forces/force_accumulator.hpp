#pragma once
// Where every force term adds its contributions: per-thread force and
// stiffness buffers (thread 0's are the particle arrays themselves), summed in
// thread order into the particle arrays.
#include <omp.h>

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
  static int thread() { return omp_get_thread_num(); }

  // Zeroes p.force and `stiff` (the bound destinations) of the particles of `blocks` before
  // the terms add to them, in parallel over the kind blocks that the force passes split the
  // same way, so each thread zeroes the lines its own passes then write (a serial fill was
  // 7 % of a 2-thread step). The drift pass zeroes the free particles' own (integrate/).
  static void clear(ParticleSystem& p, std::vector<double>& stiff, std::initializer_list<IndexRange> blocks) {
    Vec3* const f = p.force.data();
    double* const k = stiff.data();
#pragma omp parallel
    for_each_in_blocks(blocks, [=](std::uint32_t i) {
      f[i] = Vec3::Zero();
      k[i] = 0.0;
    });
  }

  // Adds the other threads' buffers into the bound p.force and stiffness
  // (which the caller zeroed before the terms ran).
  void reduce(const ParticleSystem& p) {
    if (force.threads() == 1) return;
    const std::size_t n = p.size();
#pragma omp parallel
    {
      force.reduce_into_target(0, n);
      if (track_stiffness) stiffness.reduce_into_target(0, n);
    }
  }
};

}  // namespace capsim
