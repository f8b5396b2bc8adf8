#pragma once
// Neighbours of a contiguous range of owner particles in compressed rows.
#include <cstdint>
#include <vector>

#include "particles/particle_system.hpp"

namespace capsim {

struct PairList {
  IndexRange owners;
  std::vector<std::uint32_t> offset;    // size owners.size() + 1
  std::vector<std::uint32_t> neighbor;  // particle indices
  bool enabled = false;

  std::uint32_t begin(std::uint32_t i) const { return offset[i - owners.begin]; }
  std::uint32_t end(std::uint32_t i) const { return offset[i - owners.begin + 1]; }
  std::size_t pairs() const { return neighbor.size(); }
};

}  // namespace capsim
