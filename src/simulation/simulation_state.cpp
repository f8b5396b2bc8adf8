// Simulation::save_state / restore: the checkpoint side of the Simulation,
// and the adaptive step's collapse diagnostic.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "simulation/simulation.hpp"

namespace capsim {
namespace {

void check_size(std::size_t got, std::size_t want, const char* what) {
  if (got != want)
    throw Error(std::string("restore: ") + what + " has " + std::to_string(got) + " entries, the scene has " +
                std::to_string(want) + " (the state belongs to another scene)");
}

}  // namespace

void Simulation::save_state(SimulationState& s) const {
  const ParticleSystem& p = scene_.particles;
  s.position = p.position;
  s.velocity = p.velocity;
  // Under integrator.respa > 1 p.force and loads_ are the sums the outputs see; the state keeps the parts.
  const bool split = respa_ > 1;
  s.force = split ? fast_force_ : p.force;
  s.slow_force = slow_force_;
  s.slow_load_upper = slow_loads_.upper;
  s.slow_load_lower = slow_loads_.lower;
  s.density = p.density;
  s.pressure = p.pressure;
  s.active = p.active;
  s.neighbor_reference = neighbors_.reference();
  s.neighbor_builds = neighbors_.builds();
  s.bond_break_step = scene_.bonds.broken_step();
  s.bond_break_time = scene_.bonds.broken_time();
  s.plate_z = plate_.z();
  s.plate_velocity = plate_.velocity();
  const PlateLoads& loads = split ? fast_loads_ : loads_;
  s.load_upper = loads.upper;
  s.load_lower = loads.lower;
  s.load_upper_stiffness = loads.upper_stiffness;
  s.step = step_;
  s.time = time_;
  s.dt = dt_;
  s.dt_min_used = dt_min_used_;
  s.dt_max_used = dt_max_used_;
  s.compressing = compressing_;
  s.contact_gap = contact_gap_;
  s.first_break_step = first_break_step_;
  s.first_break_displacement = first_break_displacement_;
  s.times = times_;
}

void Simulation::restore(const SimulationState& s) {
  ParticleSystem& p = scene_.particles;
  const std::size_t n = p.size();
  check_size(s.position.size(), n, "position");
  check_size(s.velocity.size(), n, "velocity");
  check_size(s.force.size(), n, "force");
  if (respa_ > 1) check_size(s.slow_force.size(), n, "slow_force (integrator.respa > 1)");
  check_size(s.density.size(), n, "density");
  check_size(s.pressure.size(), n, "pressure");
  check_size(s.active.size(), n, "active");
  check_size(s.neighbor_reference.size(), n, "neighbor_reference");
  check_size(s.bond_break_step.size(), scene_.bonds.size(), "bond_break_step");
  check_size(s.bond_break_time.size(), scene_.bonds.size(), "bond_break_time");
  p.active = s.active;
  p.velocity = s.velocity;
  p.density = s.density;
  p.pressure = s.pressure;
  // The lists are rebuilt where they were last built, so that they hold the
  // same pairs in the same order as in the run that saved the state.
  p.position = s.neighbor_reference;
  neighbors_.build(p);
  neighbors_.set_builds(s.neighbor_builds);
  p.position = s.position;
  p.force = s.force;
  scene_.bonds.restore_record(s.bond_break_step, s.bond_break_time);
  plate_.restore(s.plate_z, s.plate_velocity);
  loads_ = PlateLoads{s.load_upper, s.load_lower, s.load_upper_stiffness};
  if (respa_ > 1) {
    fast_force_ = s.force;
    slow_force_ = s.slow_force;
    fast_loads_ = loads_;
    slow_loads_ = PlateLoads{s.slow_load_upper, s.slow_load_lower, 0.0};
    sum_respa_parts();
  }
  step_ = s.step;
  time_ = s.time;
  dt_ = s.dt;
  dt_min_used_ = s.dt_min_used;
  dt_max_used_ = s.dt_max_used;
  compressing_ = s.compressing;
  contact_gap_ = s.contact_gap;
  first_break_step_ = s.first_break_step;
  first_break_displacement_ = s.first_break_displacement;
  times_ = s.times;
}

double Simulation::next_adaptive_dt(const KickScan& scan) {
  const DtLimits limits = stability_limits(scan);
  try {
    return dt_control_.next(limits, dt_);
  } catch (const Error& e) {
    // Name the particle behind the limiting bound: the term's own measure (SPH: c + |v|, |v|),
    // S/m for a class's stiffness, |a| for the integrator's.
    const ParticleSystem& p = scene_.particles;
    const DtBound bound = limits.limiting();
    auto measure = [&](std::uint32_t i) {
      if (bound.term) return bound.term->limit_measure(bound.id, p, stiffness_, i);
      if (bound.integrator) return p.force[i].norm() / p.mass[i];
      return stiffness_[i] / p.mass[i];
    };
    std::int64_t worst = -1;
    double worst_value = -1;
    for (auto i = p.fluid.begin; i < p.shell.end; ++i) {
      if (!p.active[i]) continue;
      const double v = measure(i);
      if (!(v <= worst_value)) {
        worst = i;
        worst_value = v;
      }
    }
    throw BlowUpError(diagnose(worst, e.what()));
  }
}

}  // namespace capsim
