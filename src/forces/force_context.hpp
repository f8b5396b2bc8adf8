#pragma once
// Read-only inputs shared by the force terms of one step.
#include "lsm/bond_network.hpp"
#include "neighbor/neighbor_lists.hpp"
#include "particles/particle_system.hpp"

namespace capsim {

struct ForceContext {
  ParticleSystem& particles;
  const std::vector<Vec3>& velocity_estimate;  // m/s, v(t+dt) predicted, for viscosity
  const NeighborLists& neighbors;
  const BondNetwork& bonds;
  double upper_plate_z;  // m, contact plane of the upper plate now
  double lower_plate_z;  // m
};

}  // namespace capsim
