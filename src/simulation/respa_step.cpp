// Simulation::step under integrator.respa = K > 1: multiple time stepping, the
// reversible split of Tuckerman, Berne and Martyna (r-RESPA). The forces are
// split by the time class each term states (forces/dt_limits.hpp): the slow
// ones (the density pass, the SPH pressure and viscosity, the coupling's
// virtual particles, gravity) act as impulses at the ends of an outer step
// of K dt, the fast ones (bonds, every repulsion, the coupling's contact, the
// plates) in K velocity-Verlet steps of dt between them:
//   v += (K dt / 2) F_slow / m
//   K times: v += dt/2 F_fast / m;  x += dt v;  [F_fast(x)];  v += dt/2 F_fast / m
//   [F_slow(x)];  v += (K dt / 2) F_slow / m
// The force-driven plate is split the same way (its fast load, applied force and
// damping every fast step; the slow load as impulses). Bonds break, lists are
// rebuilt and the blow-up guard looks in every fast step; the outputs, the
// checkpoints and the stop test see the state between outer steps, with p.force
// and the loads the sum of both classes. The velocity the slow viscous terms
// read is predicted with the last slow force (as the fast step's v_est is).
//
// Adaptive dt, once per outer step: the fast class bounds dt and the slow class
// bounds K dt (DtLimits::set_respa divides each slow bound by K), so when the
// fluid's bound is the tighter one the fast dt shrinks until K dt meets it. K is
// kept rather than lowered, so that an outer step is always K fast steps (the
// cycle a checkpoint and a restart agree on) and no bound is ever exceeded; the
// progress line's dt and the limiting bound's name ("on the outer step of
// integrator.respa = K") say when K is too large for the scene (docs/design.md).
// The integrator's force/acceleration bound sqrt(L / a) takes a = max(a_fast,
// K^2 a_slow): each class's acceleration resolved over the step it is applied on.
#include <omp.h>

#include <algorithm>

#include "simulation/simulation.hpp"

namespace capsim {

void Simulation::start_respa() {
  ParticleSystem& p = scene_.particles;
  // Slow first, so that the stiffness sums the first dt reads are the fast pass's.
  compute_forces(kAllTerms, nullptr, false, PassParts::Slow);
  slow_force_ = p.force;
  slow_loads_ = loads_;
  compute_forces(kAllTerms, nullptr, false, PassParts::Fast);
  fast_force_ = p.force;
  fast_loads_ = loads_;
  sum_respa_parts();
}

void Simulation::sum_respa_parts() {
  ParticleSystem& p = scene_.particles;
  for (std::size_t i = 0; i < p.size(); ++i) p.force[i] = fast_force_[i] + slow_force_[i];
  loads_ = PlateLoads{fast_loads_.upper + slow_loads_.upper, fast_loads_.lower + slow_loads_.lower,
                      fast_loads_.upper_stiffness + slow_loads_.upper_stiffness};
}

void Simulation::respa_step() {
  ParticleSystem& p = scene_.particles;
  const double t0 = omp_get_wtime();
  const double half_outer = 0.5 * respa_ * dt_;
  impulse_kick(threads_, p, half_outer, slow_force_);
  plate_.impulse(half_outer, slow_loads_.upper);
  // The fast steps kick with the fast force alone.
  p.force = fast_force_;
  loads_ = fast_loads_;
  times_.integrate += omp_get_wtime() - t0;

  KickScan fast{};
  for (int k = 0; k < respa_; ++k) {
    const KickScan s = verlet_step(PassParts::Fast);
    fast.accel_sq_max = std::max(fast.accel_sq_max, s.accel_sq_max);
  }
  fast_force_ = p.force;
  fast_loads_ = loads_;

  const double t1 = omp_get_wtime();
  predict_velocity(threads_, p, half_outer, slow_force_, velocity_estimate_);
  times_.integrate += omp_get_wtime() - t1;
  compute_forces(kAllTerms, nullptr, false, PassParts::Slow);
  slow_force_ = p.force;
  slow_loads_ = loads_;

  const double t2 = omp_get_wtime();
  const double limit = guard_speed();
  // The stiffness sums are the last fast pass's: the closing scan's frequency is the fast class's.
  KickScan scan = closing_kick(threads_, p, half_outer, stiffness_, limit * limit);
  plate_.impulse(half_outer, slow_loads_.upper);
  sum_respa_parts();
  check_blow_up(scan);
  if (config_.integrator.mode == TimestepMode::Adaptive) {
    const double k2 = double(respa_) * double(respa_);
    scan.accel_sq_max = std::max(fast.accel_sq_max, k2 * k2 * scan.accel_sq_max);
    dt_ = next_adaptive_dt(scan);
  }
  times_.integrate += omp_get_wtime() - t2;
}

}  // namespace capsim
