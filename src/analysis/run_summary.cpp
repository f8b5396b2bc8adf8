#include "analysis/run_summary.hpp"

#include "capsim/version.hpp"

namespace capsim {

void RunSummary::record(const Observables& o) {
  if (rows_ == 0 || o.plate_force > peak_force_) {
    peak_force_ = o.plate_force;
    displacement_at_peak_ = o.displacement;
  }
  released_ = o.fluid_released_fraction;
  const bool ruptured = has_fluid_ ? o.fluid_released_fraction > kRuptureFraction
                                   : double(o.broken_bonds) > kRuptureFraction * double(bonds_total_);
  if (ruptured && rupture_displacement_ < 0) {
    rupture_displacement_ = o.displacement;
    rupture_force_ = o.plate_force;
  }
  ++rows_;
}

nlohmann::json RunSummary::to_json(const Simulation& sim, double wall_seconds, int threads,
                                   const std::string& status) const {
  const ParticleSystem& p = sim.particles();
  const long fluid = p.fluid.size(), shell = p.shell.size();
  const long plates = p.lower_plate.size() + p.upper_plate.size();
  const StageTimes& t = sim.times();
  const double particle_steps = double(fluid + shell + plates) * double(sim.step_count());
  nlohmann::json j;
  j["capsim_version"] = kVersion;
  j["scene"] = sim.config().name;
  j["status"] = status;
  j["peak_force_N"] = peak_force_;
  j["displacement_at_peak"] = displacement_at_peak_;
  j["first_break_displacement"] =
      sim.first_break_step() >= 0 ? nlohmann::json(sim.first_break_displacement()) : nlohmann::json(nullptr);
  j["first_break_step"] = sim.first_break_step();
  const bool ruptured = rupture_displacement_ >= 0;
  j["rupture_displacement"] = ruptured ? nlohmann::json(rupture_displacement_) : nlohmann::json(nullptr);
  j["rupture_force_N"] = ruptured ? nlohmann::json(rupture_force_) : nlohmann::json(nullptr);
  j["rupture_criterion"] = has_fluid_ ? "fluid released > 1 %" : "bonds broken > 1 %";
  j["bonds_broken"] = sim.bonds().broken_count();
  j["bonds_total"] = sim.bonds().size();
  j["fluid_released_fraction"] = released_;
  j["final_displacement"] = sim.displacement();
  j["particles"] = {{"fluid", fluid}, {"shell", shell}, {"plate", plates}};
  j["paper_particles"] = {{"fluid", kPaperFluidParticles}, {"shell", kPaperShellParticles}};
  j["particles_vs_paper"] = {
      {"fluid_relative_difference", fluid > 0 ? double(fluid) / kPaperFluidParticles - 1.0 : -1.0},
      {"shell_relative_difference", double(shell) / kPaperShellParticles - 1.0}};
  j["steps"] = sim.step_count();
  j["simulated_time_s"] = sim.time();
  j["dt_min_s"] = sim.dt_min_used();
  j["dt_max_s"] = sim.dt_max_used();
  j["wall_seconds"] = wall_seconds;
  j["threads"] = threads;
  j["particle_steps_per_second"] = wall_seconds > 0 ? particle_steps / wall_seconds : 0.0;
  j["neighbor_builds"] = sim.neighbors().builds();
  j["stage_seconds"] = {{"neighbor", t.neighbor},   {"density", t.density},     {"sph", t.sph},      {"bonds", t.bonds},
                        {"repulsion", t.repulsion}, {"integrate", t.integrate}, {"output", t.output}};
  j["fluid_particle_mass_kg"] = sim.scene().fluid_particle_mass;
  j["spring_constant_N_per_m"] = sim.config().shell.kb();
  j["capsule_height_m"] = sim.scene().capsule_height;
  return j;
}

}  // namespace capsim
