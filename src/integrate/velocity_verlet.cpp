#include "integrate/velocity_verlet.hpp"

#include <algorithm>
#include <limits>

#include "particles/block_loops.hpp"

namespace capsim {
namespace {

// Shared body of closing_kick and scan_state; `kick` is 0 for a pure scan.
KickScan kick_and_scan(int threads, ParticleSystem& p, double half_dt, bool kick, const std::vector<double>& stiffness,
                       double speed_limit_sq) {
  double v_sq = 0, a_sq = 0, omega_sq = 0, rho = 0;
  // "None" is the largest index: an OpenMP min reduction starts each thread's copy there.
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
  std::int64_t bad = kNone;
  // Raw arrays captured by value: through p, GCC reloads every pointer after each store.
  Vec3* const vel = p.velocity.data();
  const Vec3* const f = p.force.data();
  const double *const mass = p.mass.data(), *const density = p.density.data(), *const stiff = stiffness.data();
  const std::uint8_t* const active = p.active.data();
  const Kind* const kind = p.kind.data();
#pragma omp parallel num_threads(threads) reduction(max : v_sq, a_sq, omega_sq, rho) reduction(min : bad)
  for_each_in_blocks({p.fluid, p.shell}, [=, &v_sq, &a_sq, &omega_sq, &rho, &bad](std::uint32_t i) {
    if (!active[i]) return;
    const double m = mass[i];
    if (kick) vel[i] += (half_dt / m) * f[i];
    const double s = vel[i].squaredNorm();
    if (!(s <= speed_limit_sq) && i < bad) bad = i;
    v_sq = std::max(v_sq, s);
    a_sq = std::max(a_sq, f[i].squaredNorm() / (m * m));
    omega_sq = std::max(omega_sq, 2.0 * stiff[i] / m);
    if (kind[i] == Kind::Fluid) rho = std::max(rho, density[i]);
  });
  return {v_sq, a_sq, omega_sq, rho, bad == kNone ? -1 : bad};
}

}  // namespace

bool opening_kick_drift(int threads, ParticleSystem& p, double half_dt, double dt, std::vector<Vec3>& v_est,
                        const DriftExtras& extras) {
  v_est.resize(p.size());
  // Raw arrays captured by value (see kick_and_scan).
  Vec3 *const x = p.position.data(), *const vel = p.velocity.data(), *const ve = v_est.data();
  Vec3* const f = p.force.data();
  const double* const mass = p.mass.data();
  const std::uint8_t* const active = p.active.data();
  // A reference of another size (lists not built yet) is no reference.
  const bool checked = extras.reference && extras.reference->size() == p.size();
  const Vec3* const x_ref = checked ? extras.reference->data() : nullptr;
  const double limit_sq = extras.limit_sq;
  double* const stiff = extras.stiffness ? extras.stiffness->data() : nullptr;
  int moved = 0;
#pragma omp parallel num_threads(threads) reduction(| : moved)
  for_each_in_blocks({p.fluid, p.shell}, [=, &moved](std::uint32_t i) {
    const Vec3 dv = (half_dt / mass[i]) * f[i];
    if (active[i]) {
      vel[i] += dv;
      x[i] += dt * vel[i];
      if (x_ref && (x[i] - x_ref[i]).squaredNorm() > limit_sq) moved = 1;
    }
    ve[i] = vel[i] + dv;
    if (stiff) {
      f[i] = Vec3::Zero();
      stiff[i] = 0.0;
    }
  });
  return moved != 0;
}

void plate_velocity_estimate(const ParticleSystem& p, double upper_plate_velocity, std::vector<Vec3>& v_est) {
  for (std::uint32_t i = p.lower_plate.begin; i < p.lower_plate.end; ++i) v_est[i] = Vec3::Zero();
  for (std::uint32_t i = p.upper_plate.begin; i < p.upper_plate.end; ++i) v_est[i] = Vec3(0, 0, upper_plate_velocity);
}

KickScan closing_kick(int threads, ParticleSystem& p, double half_dt, const std::vector<double>& stiffness,
                      double speed_limit_sq) {
  return kick_and_scan(threads, p, half_dt, true, stiffness, speed_limit_sq);
}

void impulse_kick(int threads, ParticleSystem& p, double half_dt, const std::vector<Vec3>& force) {
  Vec3* const vel = p.velocity.data();
  const Vec3* const f = force.data();
  const double* const mass = p.mass.data();
  const std::uint8_t* const active = p.active.data();
#pragma omp parallel num_threads(threads)
  for_each_in_blocks({p.fluid, p.shell}, [=](std::uint32_t i) {
    if (active[i]) vel[i] += (half_dt / mass[i]) * f[i];
  });
}

void predict_velocity(int threads, const ParticleSystem& p, double half_dt, const std::vector<Vec3>& force,
                      std::vector<Vec3>& v_est) {
  const Vec3* const vel = p.velocity.data();
  const Vec3* const f = force.data();
  const double* const mass = p.mass.data();
  Vec3* const ve = v_est.data();
#pragma omp parallel num_threads(threads)
  for_each_in_blocks({p.fluid, p.shell}, [=](std::uint32_t i) { ve[i] = vel[i] + (half_dt / mass[i]) * f[i]; });
}

KickScan scan_state(int threads, const ParticleSystem& p, const std::vector<double>& stiffness, double speed_limit_sq) {
  // The pass with kick = false only reads p.
  return kick_and_scan(threads, const_cast<ParticleSystem&>(p), 0.0, false, stiffness, speed_limit_sq);
}

}  // namespace capsim
