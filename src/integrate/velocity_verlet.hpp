#pragma once
// Velocity-Verlet (kick-drift-kick) for the free particles (fluid and shell);
// plates are moved rigidly by plates/upper_plate.hpp.
//   v += dt/2 F/m;  x += dt v;  [forces at new x];  v += dt/2 F/m
#include "particles/particle_system.hpp"

namespace capsim {

void half_kick(ParticleSystem& p, double half_dt);
void drift(ParticleSystem& p, double dt);
// Predicted v(t+dt) = v(t+dt/2) + dt/2 F(t)/m for the velocity-dependent terms
// (the role of LAMMPS's vest); plates get the plate velocity.
void estimate_velocity(const ParticleSystem& p, double half_dt, double upper_plate_velocity,
                       std::vector<Vec3>& out);

}  // namespace capsim
