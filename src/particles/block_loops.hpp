#pragma once
// Per-particle passes split among the threads block by block (fluid, shell,
// plates), each block with the static schedule that the pair loops over that
// block's owners use. A thread then touches the same particles in the
// integrator, the rebuild check and the force passes: on 2 cores at
// paper size (16k particles, a few MB, cache-resident) this keeps cache lines
// from moving between the cores every pass.
#include <cstdint>
#include <initializer_list>

#include "particles/particle_system.hpp"

namespace capsim {

// body(i) for every particle of `blocks`. Call inside an OpenMP parallel
// region (every thread of it); no barrier between or after the blocks.
template <typename Body>
void for_each_in_blocks(std::initializer_list<IndexRange> blocks, Body&& body) {
  for (const IndexRange& r : blocks) {
#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < std::int64_t(r.size()); ++k) body(r.begin + static_cast<std::uint32_t>(k));
  }
}

}  // namespace capsim
