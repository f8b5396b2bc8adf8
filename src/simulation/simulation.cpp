#include "simulation/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/error.hpp"
#include "forces/particle_fault.hpp"
#include "integrate/velocity_verlet.hpp"
#include "simulation/release.hpp"

namespace capsim {
namespace {

// Height of the body between the plates: shell and fluid (the fluid lies inside
// the shell of a capsule, so this is the shell's height; a fluid box has no shell).
double body_height(const ParticleSystem& p) {
  double lo = 1e300, hi = -1e300;
  for (auto i = p.fluid.begin; i < p.shell.end; ++i) {
    lo = std::min(lo, p.position[i].z());
    hi = std::max(hi, p.position[i].z());
  }
  return hi - lo;
}

int checked_threads(int threads) {
  if (threads < 1 || threads > OrderedSum::kMaxThreads)
    throw Error("--threads " + std::to_string(threads) + ": expected 1 to " + std::to_string(OrderedSum::kMaxThreads));
  return threads;
}

}  // namespace

Simulation::Simulation(const SceneConfig& config, int threads)
    : threads_(checked_threads(threads)),
      config_(config),
      scene_(build_scene(config)),
      terms_(build_terms(config, scene_, threads_)),
      plate_(config.plates, scene_.plates.upper_z, config.settle.duration),
      dt_control_(config.integrator.safety, config.integrator.dt_max, config.integrator.dt_min),
      respa_(config.integrator.respa) {
  ParticleSystem& p = scene_.particles;
  stiffness_.assign(p.size(), 0.0);
  acc_.bind(threads_, p, stiffness_);
  acc_.track_stiffness = config.integrator.mode == TimestepMode::Adaptive;
  velocity_estimate_.assign(p.size(), Vec3::Zero());
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) p.density[i] = config.fluid.rest_density;
  for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i) upper_plate_base_z_.push_back(p.position[i].z());
  compression_start_ = config.settle.duration;
  if (compression_start_ <= 0) {
    compressing_ = true;
    contact_gap_ = body_height(p) + scene_.plates.contact_reach;
  }
  neighbors_.configure(neighbor_plan(), p, threads_);
  neighbors_.build(p);
  if (respa_ > 1)
    start_respa();
  else
    compute_forces();
  dt_ =
      config.integrator.mode == TimestepMode::Fixed ? config.integrator.dt : dt_control_.next(stability_limits(), 0.0);
}

NeighborPlan Simulation::neighbor_plan() const {
  NeighborPlan plan;
  for (const auto& term : terms_.terms) term->plan_neighbors(plan);
  plan.skin = config_.integrator.skin_ratio * config_.lattice.spacing;
  const double w = scene_.domain_half_width;
  plan.domain_lo = Vec3(-w, -w, scene_.domain_z_lo);
  plan.domain_hi = Vec3(w, w, scene_.domain_z_hi);
  return plan;
}

void Simulation::move_upper_plate_particles() {
  ParticleSystem& p = scene_.particles;
  const double shift = plate_.z() - scene_.plates.upper_z;
  for (std::uint32_t k = 0; k < p.upper_plate.size(); ++k)
    p.position[p.upper_plate.begin + k].z() = upper_plate_base_z_[k] + shift;
}

void Simulation::deactivate_escaped() {
  ParticleSystem& p = scene_.particles;
  const double w = scene_.domain_half_width;
  for (auto i = p.fluid.begin; i < p.shell.end; ++i) {
    if (!p.active[i]) continue;
    const Vec3& x = p.position[i];
    if (std::abs(x.x()) < w && std::abs(x.y()) < w && x.z() > scene_.domain_z_lo && x.z() < scene_.domain_z_hi)
      continue;
    p.active[i] = 0;
    p.velocity[i] = Vec3::Zero();
    // A shell particle that left takes its bonds with it.
    if (p.kind[i] == Kind::Shell)
      for (auto n = scene_.bonds.row_begin(i); n < scene_.bonds.row_end(i); ++n) {
        const auto b = scene_.bonds.row_bond(n);
        if (scene_.bonds.intact(b)) scene_.bonds.set_broken(b, step_, time_);
      }
  }
}

void Simulation::refresh_neighbors(bool free_particles_moved) {
  const double t0 = omp_get_wtime();
  const ParticleSystem& p = scene_.particles;
  if (free_particles_moved || neighbors_.needs_rebuild(p, {p.lower_plate, p.upper_plate})) {
    deactivate_escaped();
    neighbors_.build(scene_.particles);
  }
  times_.neighbor += omp_get_wtime() - t0;
}

void Simulation::step() {
  if (respa_ > 1) {
    respa_step();
    return;
  }
  const KickScan scan = verlet_step(PassParts::All);
  if (config_.integrator.mode == TimestepMode::Adaptive) {
    const double t0 = omp_get_wtime();
    dt_ = next_adaptive_dt(scan);
    times_.integrate += omp_get_wtime() - t0;
  }
}

KickScan Simulation::verlet_step(PassParts parts) {
  ParticleSystem& p = scene_.particles;
  const double t0 = omp_get_wtime();
  const double half = 0.5 * dt_;
  // The drift pass also makes the neighbour lists' rebuild test for the particles it moves,
  // and zeroes their forces and stiffness for this step's force pass.
  const bool moved = opening_kick_drift(threads_, p, half, dt_, velocity_estimate_,
                                        {&neighbors_.reference(), neighbors_.rebuild_limit_sq(), &stiffness_});
  plate_.kick(half, loads_.upper, time_);
  plate_.drift(time_, dt_);
  move_upper_plate_particles();
  plate_velocity_estimate(p, plate_.velocity(), velocity_estimate_);
  time_ += dt_;
  ++step_;
  dt_min_used_ = step_ == 1 ? dt_ : std::min(dt_min_used_, dt_);
  dt_max_used_ = std::max(dt_max_used_, dt_);
  if (!compressing_ && time_ >= compression_start_) {
    compressing_ = true;
    contact_gap_ = body_height(p) + scene_.plates.contact_reach;
  }
  times_.integrate += omp_get_wtime() - t0;

  refresh_neighbors(moved);
  const BondBreakRule rule{config_.shell.break_ratio, step_, time_};
  std::size_t broke = 0;
  try {
    broke = compute_forces(kAllTerms, &rule, true, parts);
  } catch (const ParticleFault& fault) {
    throw BlowUpError(diagnose(fault.particle(), fault.cause()));
  }
  if (broke > 0 && first_break_step_ < 0) {
    first_break_step_ = step_;
    first_break_displacement_ = displacement();
  }

  const double t1 = omp_get_wtime();
  const double limit = guard_speed();
  const KickScan scan = closing_kick(threads_, p, half, stiffness_, limit * limit);
  plate_.kick(half, loads_.upper, time_);
  check_blow_up(scan);
  times_.integrate += omp_get_wtime() - t1;
  return scan;
}

void Simulation::compute_forces(std::uint32_t terms) { compute_forces(terms, nullptr); }

void Simulation::compute_class_forces(TimeClass c) {
  compute_forces(kAllTerms, nullptr, false, c == TimeClass::Fast ? PassParts::Fast : PassParts::Slow);
}

std::size_t Simulation::compute_forces(std::uint32_t terms, const BondBreakRule* breaking, bool free_zeroed,
                                       PassParts parts) {
  ParticleSystem& p = scene_.particles;
  // A slow pass adds no stiffness and keeps the fast pass's sums (the adaptive dt and the plate read them).
  const bool slow = parts == PassParts::Slow;
  if (slow)
    acc_.clear_forces(p, {p.fluid, p.shell, p.lower_plate, p.upper_plate});
  else if (free_zeroed)
    acc_.clear(p, stiffness_, {p.lower_plate, p.upper_plate});
  else
    acc_.clear(p, stiffness_, {p.fluid, p.shell, p.lower_plate, p.upper_plate});
  acc_.potential_energy = 0;
  const ForceContext ctx{p,          velocity_estimate_,    neighbors_, scene_.bonds,
                         plate_.z(), scene_.plates.lower_z, breaking,   parts};
  auto chosen = [&](const ForceTerm& term) {
    return (terms & term.bit()) != 0 &&
           (parts == PassParts::All || term.has_part(parts == PassParts::Fast ? TimeClass::Fast : TimeClass::Slow));
  };
  const bool track_stiffness = acc_.track_stiffness;
  if (slow) acc_.track_stiffness = false;

  double t = omp_get_wtime();
  auto lap = [&](double& stage) {
    const double now = omp_get_wtime();
    stage += now - t;
    t = now;
  };
  // The density pass is slow: a fast pass reads the density of the last slow one.
  bool density = false;
  for (const auto& term : terms_.terms) density = density || (chosen(*term) && term->reads_density());
  density = density && parts != PassParts::Fast;
  if (density) terms_.sph->compute_density(ctx);
  lap(times_.density);
  TermReport report;
  try {
    for (const auto& term : terms_.terms)
      if (chosen(*term) && !term->after_reduction()) {
        term->add_forces(ctx, acc_, report);
        lap(stage_time(term->stage()));
      }
  } catch (const ParticleFault&) {
    acc_.discard();  // the pass stopped before its reduction
    throw;
  }
  acc_.reduce(p);
  lap(times_.repulsion);
  for (const auto& term : terms_.terms)
    if (chosen(*term) && term->after_reduction()) term->add_forces(ctx, acc_, report);
  acc_.track_stiffness = track_stiffness;
  loads_ = plate_loads(report);
  if (slow) loads_.upper_stiffness = 0;  // the fast pass's, summed into stiffness_
  return report.bonds_broken;
}

PlateLoads Simulation::plate_loads(const TermReport& report) const {
  if (report.has_wall_loads) return report.wall_loads;
  const ParticleSystem& p = scene_.particles;
  PlateLoads loads;
  for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i) {
    loads.upper += p.force[i].z();
    loads.upper_stiffness += stiffness_[i];
  }
  for (auto i = p.lower_plate.begin; i < p.lower_plate.end; ++i) loads.lower += p.force[i].z();
  return loads;
}

double& Simulation::stage_time(Stage stage) {
  switch (stage) {
    case Stage::Sph:
      return times_.sph;
    case Stage::Bonds:
      return times_.bonds;
    case Stage::Repulsion:
      break;
  }
  return times_.repulsion;
}

double Simulation::potential_energy(std::uint32_t terms) {
  acc_.track_energy = true;
  compute_forces(terms);
  acc_.track_energy = false;
  return acc_.potential_energy;
}

double Simulation::kinetic_energy() const {
  const ParticleSystem& p = scene_.particles;
  double e = 0;
  for (auto i = p.fluid.begin; i < p.shell.end; ++i)
    if (p.active[i]) e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  return e;
}

double Simulation::displacement() const {
  if (!compressing_) return 0.0;
  return (contact_gap_ - (plate_.z() - scene_.plates.lower_z)) / scene_.capsule_height;
}

DtLimits Simulation::stability_limits() const {
  const double limit = config_.integrator.max_speed;
  return stability_limits(scan_state(threads_, scene_.particles, stiffness_, limit * limit));
}

DtLimits Simulation::stability_limits(const KickScan& scan) const {
  const LimitScan measured{scan.speed_sq_max, scan.fluid_density_max, scan.omega_sq_max, loads_.upper_stiffness};
  DtLimits l;
  l.set_respa(respa_);
  for (const auto& term : terms_.terms) term->add_dt_limits(measured, l);
  plate_.add_dt_limits(measured, l);
  // The integrator's own: a step resolves the motion at the largest acceleration over the
  // scene's resolution length (h with fluid, else dL).
  const double length = scene_.particles.fluid.size() ? config_.support_radius() : config_.lattice.spacing;
  if (scan.accel_sq_max > 0) l.add_integrator(std::sqrt(length / std::sqrt(scan.accel_sq_max)), "force/acceleration");
  return l;
}

double Simulation::guard_speed() const {
  // A particle faster than max_speed, or one that crosses more than
  // max_step_travel x dL in one step (the step no longer resolves its motion).
  const double travel_speed = config_.integrator.max_step_travel * config_.lattice.spacing / dt_;
  return std::min(config_.integrator.max_speed, travel_speed);
}

void Simulation::check_blow_up(const KickScan& scan) {
  const ParticleSystem& p = scene_.particles;
  const std::int64_t bad = scan.first_too_fast;
  if (bad >= 0) {
    const double v = p.velocity[bad].norm();
    char cause[200];
    if (!std::isfinite(v))
      std::snprintf(cause, sizeof cause, "non-finite velocity (NaN or Inf)");
    else if (v > config_.integrator.max_speed)
      std::snprintf(cause, sizeof cause, "speed %.4g m/s above integrator.max_speed = %.4g m/s", v,
                    config_.integrator.max_speed);
    else
      std::snprintf(cause, sizeof cause,
                    "speed %.4g m/s moves it %.3g lattice spacings in one step of %.3g s "
                    "(integrator.max_step_travel = %.3g)",
                    v, v * dt_ / config_.lattice.spacing, dt_, config_.integrator.max_step_travel);
    throw BlowUpError(diagnose(bad, cause));
  }
  if (!std::isfinite(plate_.z()) || !std::isfinite(plate_.velocity()))
    throw BlowUpError(diagnose(-1, "non-finite upper plate position or velocity"));
  check_plate(guard_speed());
}

void Simulation::check_plate(double speed_limit) {
  char cause[200];
  if (!(plate_.z() > scene_.plates.lower_z)) {
    std::snprintf(cause, sizeof cause, "it crossed the lower plate (at z = %.4g m)", scene_.plates.lower_z);
    throw BlowUpError(diagnose(-1, cause));
  }
  // The displacement drive's speed is the scene's; the force drive's is the plate's own dynamics,
  // guarded as a particle's is.
  if (!plate_.force_driven()) return;
  const double v = std::abs(plate_.velocity());
  if (v > config_.integrator.max_speed)
    std::snprintf(cause, sizeof cause, "speed %.4g m/s above integrator.max_speed = %.4g m/s", v,
                  config_.integrator.max_speed);
  else if (v > speed_limit)
    std::snprintf(cause, sizeof cause,
                  "speed %.4g m/s moves it %.3g lattice spacings in one step of %.3g s "
                  "(integrator.max_step_travel = %.3g)",
                  v, v * dt_ / config_.lattice.spacing, dt_, config_.integrator.max_step_travel);
  else
    return;
  throw BlowUpError(diagnose(-1, cause));
}

BlowUpReport Simulation::diagnose(std::int64_t i, const std::string& cause) {
  ParticleSystem& p = scene_.particles;
  BlowUpReport r;
  r.step = step_;
  r.time = time_;
  r.particle = i;
  r.cause = cause;
  char head[512];
  if (i < 0) {
    r.kind = "upper plate";
    r.position = Vec3(0, 0, plate_.z());
    r.velocity = Vec3(0, 0, plate_.velocity());
    r.term = "plate drive";
    r.term_force = loads_.upper;
    std::snprintf(head, sizeof head,
                  "blow-up at step %lld (t = %.6g s): upper plate at z = %.4g m: %s; load on it %.3g N",
                  static_cast<long long>(step_), time_, plate_.z(), cause.c_str(), loads_.upper);
    r.message = head;
    return r;
  }
  r.kind = kind_name(p.kind[i]);
  r.position = p.position[i];
  r.velocity = p.velocity[i];
  std::snprintf(head, sizeof head,
                "blow-up at step %lld (t = %.6g s): %s particle %lld at (%.4g, %.4g, %.4g) m: %s; "
                "force on it by term:",
                static_cast<long long>(step_), time_, r.kind.c_str(), static_cast<long long>(i), p.position[i].x(),
                p.position[i].y(), p.position[i].z(), cause.c_str());
  std::string msg = head;
  const std::vector<Vec3> saved = p.force;
  const PlateLoads saved_loads = loads_;
  double worst = -1;
  std::string worst_name = "none", unable;
  for (const auto& term : terms_.terms) {
    char part[128];
    try {
      compute_forces(term->bit());
    } catch (const ParticleFault&) {  // the term that cannot evaluate this state: no force to report
      std::snprintf(part, sizeof part, " %s cannot evaluate the state;", term->name());
      msg += part;
      unable = term->name();
      continue;
    }
    const double f = p.force[i].norm();
    std::snprintf(part, sizeof part, " %s %.3g N;", term->name(), f);
    msg += part;
    if (!(f <= worst)) {
      worst = f;
      worst_name = term->name();
    }
  }
  p.force = saved;
  loads_ = saved_loads;
  // A term that cannot evaluate the state is the one that found the failure: it is named.
  r.term = unable.empty() ? worst_name : unable;
  r.term_force = unable.empty() ? worst : 0.0;
  r.message = msg + (unable.empty() ? " largest: " : " failing: ") + r.term;
  return r;
}

std::string Simulation::stop_reason() const {
  if (compressing_ && displacement() >= config_.run.end_displacement) return "reached run.end_displacement";
  if (time_ >= config_.run.max_time) return "reached run.max_time";
  if (config_.run.max_steps > 0 && step_ >= config_.run.max_steps) return "reached run.max_steps";
  return "";
}

Observables Simulation::observe() const {
  const ParticleSystem& p = scene_.particles;
  Observables o;
  o.step = step_;
  o.time = time_;
  o.dt = dt_;
  o.plate_gap = plate_.z() - scene_.plates.lower_z;
  o.displacement = displacement();
  o.plate_force = loads_.upper;
  o.lower_plate_force = loads_.lower;
  o.applied_force = plate_.applied_force(time_);
  o.broken_bonds = static_cast<std::int64_t>(scene_.bonds.broken_count());
  o.kinetic_energy = kinetic_energy();
  for (auto i = p.fluid.begin; i < p.shell.end; ++i)
    if (p.active[i]) o.max_speed = std::max(o.max_speed, p.velocity[i].norm());
  if (p.fluid.size() == 0) return o;
  const ReleaseState release = classify_release(p, config_.lattice.spacing);
  o.fluid_released_fraction = double(release.count) / double(p.fluid.size());
  double p_sum = 0;
  std::size_t inside = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) {
    if (release.released[i]) continue;
    p_sum += p.pressure[i];
    ++inside;
    o.max_density_deviation =
        std::max(o.max_density_deviation, std::abs(p.density[i] / config_.fluid.rest_density - 1.0));
  }
  o.mean_fluid_pressure = inside ? p_sum / double(inside) : 0.0;
  return o;
}

}  // namespace capsim
