#pragma once
// Refuses a scene whose particles start on top of each other: coincident or
// overlapping particles give the repulsion of Eq. 12 a near-singular force
// (r^-(a+1)) and a pair direction of 0/0 at r = 0, so the run would blow up
// at its first step. A lattice scene has no pair closer than
// min(dL, sigma) (lattice neighbours dL, shell-plate contact sigma); the
// check rejects pairs closer than kMinSeparationRatio x dL.
#include "particles/particle_system.hpp"

namespace capsim {

inline constexpr double kMinSeparationRatio = 0.5;  // -, of lattice.spacing

// Throws capsim::Error naming the closest pair (indices, kinds, positions,
// distance), the number of such pairs and what was expected.
void check_initial_separation(const ParticleSystem& p, double spacing);

}  // namespace capsim
