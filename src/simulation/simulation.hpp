#pragma once
// One capsule compression: the scene, its force terms, the integrator and the
// plate drive. step() advances one timestep (under integrator.respa = K > 1 one
// outer step of K fast steps, simulation/respa_step.cpp); observe() measures.
// Every parallel pass of it runs on its own thread count, given at construction,
// so that simulations of different counts can share a process.
#include <memory>
#include <string>

#include "config/scene_config.hpp"
#include "forces/force_accumulator.hpp"
#include "forces/force_term.hpp"
#include "integrate/timestep_control.hpp"
#include "integrate/velocity_verlet.hpp"
#include "neighbor/neighbor_lists.hpp"
#include "plates/upper_plate.hpp"
#include "scene/scene.hpp"
#include "simulation/blow_up.hpp"
#include "simulation/observables.hpp"
#include "simulation/simulation_state.hpp"
#include "simulation/stage_times.hpp"
#include "terms/term_registry.hpp"

namespace capsim {

class Simulation {
 public:
  Simulation(const SceneConfig& config, int threads);
  // The force accumulator is bound to this object's arrays: not copyable or movable.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();
  Observables observe() const;
  // Why the run should stop now ("" while it should go on).
  std::string stop_reason() const;

  // Forces of the chosen terms at the current state (diagnostics, tests).
  void compute_forces(std::uint32_t terms = kAllTerms);
  // Forces of the parts of one time class alone at the current state, as the passes of
  // integrator.respa > 1 make them (slow: the density pass too, and no stiffness; tests).
  void compute_class_forces(TimeClass c);
  // J, of the chosen terms (recomputes their forces). The SPH fluid's internal
  // energy sum m u(rho) is not in it (tests/energy_support.hpp adds it).
  double potential_energy(std::uint32_t terms = kAllTerms);
  double kinetic_energy() const;

  const SceneConfig& config() const { return config_; }
  int threads() const { return threads_; }
  const Scene& scene() const { return scene_; }
  Scene& mutable_scene() { return scene_; }
  ParticleSystem& particles() { return scene_.particles; }
  const ParticleSystem& particles() const { return scene_.particles; }
  const BondNetwork& bonds() const { return scene_.bonds; }
  const UpperPlate& upper_plate() const { return plate_; }
  const PlateLoads& loads() const { return loads_; }
  const NeighborLists& neighbors() const { return neighbors_; }
  // N/m per particle, the stiffness sums of the last force evaluation (adaptive dt only).
  const std::vector<double>& stiffness() const { return stiffness_; }
  // m/s per particle, the predicted v(t+dt) the viscous terms read.
  const std::vector<Vec3>& velocity_estimate() const { return velocity_estimate_; }
  bool has_fluid_solver() const { return terms_.sph != nullptr; }
  // The scene's force terms, in evaluation order (terms/term_registry.hpp).
  const std::vector<std::unique_ptr<ForceTerm>>& terms() const { return terms_.terms; }
  const StageTimes& times() const { return times_; }
  StageTimes& times() { return times_; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }
  double dt() const { return dt_; }  // s, the fast step (integrator.respa > 1: the outer step is respa x dt)
  int respa() const { return respa_; }
  double dt_min_used() const { return dt_min_used_; }
  double dt_max_used() const { return dt_max_used_; }
  std::int64_t first_break_step() const { return first_break_step_; }
  double first_break_displacement() const { return first_break_displacement_; }
  double displacement() const;
  double contact_gap() const { return contact_gap_; }
  // The bounds on the adaptive dt now: each term's, the plate's and the integrator's (forces/dt_limits.hpp).
  DtLimits stability_limits() const;

  // The whole dynamic state, and its exact restoration (checkpoint/restart,
  // the blow-up guard's last good state); simulation_state.cpp.
  void save_state(SimulationState& s) const;  // reuses s's memory
  SimulationState save_state() const {
    SimulationState s;
    save_state(s);
    return s;
  }
  void restore(const SimulationState& s);

 private:
  NeighborPlan neighbor_plan() const;
  // One velocity-Verlet step of the forces of `parts` (every force, or the fast ones under
  // integrator.respa > 1), up to and including the blow-up check; returns the closing scan.
  KickScan verlet_step(PassParts parts);
  // integrator.respa > 1 (respa_step.cpp): one outer step; the start of it (the forces of each class apart).
  void respa_step();
  void start_respa();
  // p.force and loads_ as the outputs see them: the fast and the slow parts summed.
  void sum_respa_parts();
  // Rebuilds the lists when a free particle moved too far (the drift pass tested them) or a plate did.
  void refresh_neighbors(bool free_particles_moved);
  void deactivate_escaped();
  void move_upper_plate_particles();
  // The forces; with `breaking`, overstretched bonds break in the same pass (returns how many).
  // `free_zeroed`: the drift pass has already zeroed the fluid and shell forces and stiffness.
  // `parts`: every term, or the parts of one time class (a slow pass keeps the stiffness sums).
  std::size_t compute_forces(std::uint32_t terms, const BondBreakRule* breaking, bool free_zeroed = false,
                             PassParts parts = PassParts::All);
  // Loads on the plates after a pass: from an analytic-plate term, or summed over the plate particles.
  PlateLoads plate_loads(const TermReport& report) const;
  double& stage_time(Stage stage);  // the StageTimes bucket of a stage
  DtLimits stability_limits(const KickScan& scan) const;
  // Speed bound of the blow-up guard now: max_speed, or max_step_travel x dL per step if lower.
  double guard_speed() const;
  // Throws BlowUpError when the closing scan flagged a particle, or the plate is not finite.
  void check_blow_up(const KickScan& scan);
  // Throws BlowUpError when the upper plate is at or below the lower one, or (force drive) when it
  // is faster than max_speed or than `speed_limit` (m/s, the travel bound of guard_speed()).
  void check_plate(double speed_limit);
  // The adaptive step; a collapse below dt_min is a blow-up naming its particle.
  double next_adaptive_dt(const KickScan& scan);
  BlowUpReport diagnose(std::int64_t i, const std::string& cause);

  int threads_;
  SceneConfig config_;
  Scene scene_;
  NeighborLists neighbors_;
  SceneTerms terms_;
  UpperPlate plate_;
  TimestepController dt_control_;
  ForceAccumulator acc_;
  std::vector<double> stiffness_;        // N/m per particle
  std::vector<Vec3> velocity_estimate_;  // m/s
  std::vector<double> upper_plate_base_z_;
  PlateLoads loads_;  // N, N/m; under integrator.respa > 1 the sum of the two below
  // integrator.respa > 1: the forces (N) and plate loads of each class at the current positions;
  // p.force holds their sum between steps (what the outputs and the checkpoint see).
  int respa_ = 1;
  std::vector<Vec3> fast_force_, slow_force_;
  PlateLoads fast_loads_, slow_loads_;
  StageTimes times_;
  double time_ = 0, dt_ = 0, dt_min_used_ = 0, dt_max_used_ = 0;
  double compression_start_ = 0, contact_gap_ = 0;
  bool compressing_ = false;
  std::int64_t step_ = 0, first_break_step_ = -1;
  double first_break_displacement_ = -1;
};

}  // namespace capsim
