#pragma once
// Which fluid particles have left the capsule. The shell's envelope is taken
// per direction from the shell centroid (12 x 24 bins in cos(theta) x phi):
// a fluid particle is released when it is farther from the centroid than the
// outermost shell particle of its bin plus one lattice spacing, or when it
// has left the domain. A bin with no shell particle (a hole) releases all
// fluid beyond the shell's mean radius.
#include <vector>

#include "particles/particle_system.hpp"

namespace capsim {

struct ReleaseState {
  std::vector<std::uint8_t> released;  // per particle, fluid only
  std::size_t count = 0;
  Vec3 shell_centroid = Vec3::Zero();
};

ReleaseState classify_release(const ParticleSystem& p, double spacing);

}  // namespace capsim
