#pragma once
// Everything the trajectory of a Simulation depends on beyond its
// configuration: with it, Simulation::restore continues a run bit for bit
// (same thread count). The checkpoint file (io/checkpoint.hpp) stores it;
// the blow-up guard keeps one in memory as the last good state.
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "simulation/stage_times.hpp"

namespace capsim {

struct SimulationState {
  // Particles (all of them, plates included).
  std::vector<Vec3> position;  // m
  std::vector<Vec3> velocity;  // m/s
  std::vector<Vec3> force;     // N, at the current positions: the next half kick uses them
  // integrator.respa > 1: `force` and the loads below are the fast class's, these the slow class's
  // (the outer step's opening slow kick uses them); empty and 0 under velocity Verlet.
  std::vector<Vec3> slow_force;                     // N
  double slow_load_upper = 0, slow_load_lower = 0;  // N
  std::vector<double> density;                      // kg/m^3
  std::vector<double> pressure;                     // Pa
  std::vector<std::uint8_t> active;
  // Positions at the last neighbour-list build: the lists (and the order in
  // which they sum forces) are rebuilt from these.
  std::vector<Vec3> neighbor_reference;  // m
  long neighbor_builds = 0;
  // Bond break record.
  std::vector<std::int64_t> bond_break_step;
  std::vector<double> bond_break_time;  // s
  // Upper plate and the loads on the plates (the next plate kick uses them).
  double plate_z = 0, plate_velocity = 0;  // m, m/s
  double load_upper = 0, load_lower = 0;   // N
  double load_upper_stiffness = 0;         // N/m
  // Clock and run record.
  std::int64_t step = 0;
  double time = 0, dt = 0, dt_min_used = 0, dt_max_used = 0;  // s
  bool compressing = false;
  double contact_gap = 0;  // m
  std::int64_t first_break_step = -1;
  double first_break_displacement = -1;  // -
  StageTimes times;                      // s of wall time per stage (reporting only)
};

}  // namespace capsim
