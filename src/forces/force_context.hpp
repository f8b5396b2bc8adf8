#pragma once
// What the force terms of one pass read, and the one thing a pass may change:
// with `breaking` set, overstretched bonds break in the bond pass.
#include <cstdint>

#include "forces/dt_limits.hpp"
#include "neighbor/neighbor_lists.hpp"
#include "particles/bond_network.hpp"
#include "particles/particle_system.hpp"

namespace capsim {

// When and how bonds break in the step's force pass.
struct BondBreakRule {
  double ratio;       // 1, r_max / r0 (shell.break_ratio)
  std::int64_t step;  // recorded as the break step
  double time;        // s, recorded as the break time
};

// Which parts of the terms a pass evaluates: every part (velocity Verlet), or the parts of one time
// class (integrator.respa > 1 steps them apart; ForceTerm::has_part).
enum class PassParts { All, Fast, Slow };
inline bool pass_includes(PassParts parts, TimeClass c) {
  return parts == PassParts::All || (parts == PassParts::Fast) == (c == TimeClass::Fast);
}

struct ForceContext {
  ParticleSystem& particles;
  const std::vector<Vec3>& velocity_estimate;  // m/s, v(t+dt) predicted, for viscosity
  const NeighborLists& neighbors;
  BondNetwork& bonds;
  double upper_plate_z;                     // m, contact plane of the upper plate now
  double lower_plate_z;                     // m
  const BondBreakRule* breaking = nullptr;  // nullptr: no bond breaks in this pass
  PassParts parts = PassParts::All;         // a term with parts in both classes evaluates only these
};

}  // namespace capsim
