#pragma once
// Velocity-Verlet (kick-drift-kick) for the free particles (fluid and shell);
// plates are moved rigidly by plates/upper_plate.hpp.
//   v += dt/2 F/m;  x += dt v;  [forces at new x];  v += dt/2 F/m
// Each half of the step is one pass over the particles: the opening pass also
// predicts v(t+dt) for the viscous terms, the closing pass also gathers what
// the blow-up guard and the adaptive timestep need (fewer sweeps over memory
// and fewer OpenMP regions per step). `threads` is the team of each pass (the
// Simulation's thread count), split block by block as the force passes are.
#include <cstdint>
#include <vector>

#include "particles/particle_system.hpp"

namespace capsim {

// What the drift pass also does while it holds each particle, so that the step
// needs no pass of its own for them:
// - the neighbour lists' rebuild test (neighbor/neighbor_lists.hpp) on the positions
//   it has just written: has an active particle moved more than sqrt(limit_sq) from
//   its reference position? No reference: no test;
// - zeroing the force and the stiffness it has used, for the force terms that follow.
struct DriftExtras {
  const std::vector<Vec3>* reference = nullptr;  // m, one entry per particle
  double limit_sq = 0;                           // m^2
  std::vector<double>* stiffness = nullptr;      // N/m per particle: zeroed with p.force when set
};

// v += dt/2 F/m; x += dt v; v_est = v + dt/2 F/m, the predicted v(t+dt) of the
// velocity-dependent terms (the role of LAMMPS's vest). Plates are not touched.
// Returns whether a fluid or shell particle failed the rebuild test of `extras`.
bool opening_kick_drift(int threads, ParticleSystem& p, double half_dt, double dt, std::vector<Vec3>& v_est,
                        const DriftExtras& extras = {});

// Velocity estimate of the plate particles: at rest (lower), plate velocity (upper).
void plate_velocity_estimate(const ParticleSystem& p, double upper_plate_velocity, std::vector<Vec3>& v_est);

// What the closing pass measures over the active free particles.
struct KickScan {
  double speed_sq_max = 0;           // m^2/s^2
  double accel_sq_max = 0;           // m^2/s^4
  double omega_sq_max = 0;           // 1/s^2, Gershgorin bound 2 S_i / m_i
  double fluid_density_max = 0;      // kg/m^3
  std::int64_t first_too_fast = -1;  // lowest index with speed^2 > limit (or NaN), -1 if none
};

// v += dt/2 F/m, then the scan above (stiffness: N/m per particle).
KickScan closing_kick(int threads, ParticleSystem& p, double half_dt, const std::vector<double>& stiffness,
                      double speed_limit_sq);

// The slow half kick of multiple time stepping (simulation/respa_step.cpp): v += half_dt F/m over
// the active free particles, with F (N per particle) the slow force held apart from p.force.
void impulse_kick(int threads, ParticleSystem& p, double half_dt, const std::vector<Vec3>& force);

// v_est = v + half_dt F/m of the free particles: the predicted velocity at the end of an outer step
// that the slow viscous terms read, before its closing slow half kick (F the last slow force, N).
void predict_velocity(int threads, const ParticleSystem& p, double half_dt, const std::vector<Vec3>& force,
                      std::vector<Vec3>& v_est);

// The same scan without a kick (state at rest, before the first step).
KickScan scan_state(int threads, const ParticleSystem& p, const std::vector<double>& stiffness, double speed_limit_sq);

}  // namespace capsim
