#include "integrate/velocity_verlet.hpp"

#include <algorithm>
#include <limits>

#include "particles/block_loops.hpp"

namespace capsim {
namespace {

// Shared body of closing_kick and scan_state; `kick` is 0 for a pure scan.
KickScan kick_and_scan(ParticleSystem& p, double half_dt, bool kick, const std::vector<double>& stiffness,
                       double speed_limit_sq) {
  double v_sq = 0, a_sq = 0, omega_sq = 0, rho = 0;
  // "None" is the largest index: an OpenMP min reduction starts each thread's copy there.
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
  std::int64_t bad = kNone;
#pragma omp parallel reduction(max : v_sq, a_sq, omega_sq, rho) reduction(min : bad)
  for_each_in_blocks({p.fluid, p.shell}, [&](std::uint32_t i) {
    if (!p.active[i]) return;
    const double m = p.mass[i];
    if (kick) p.velocity[i] += (half_dt / m) * p.force[i];
    const double s = p.velocity[i].squaredNorm();
    if (!(s <= speed_limit_sq) && i < bad) bad = i;
    v_sq = std::max(v_sq, s);
    a_sq = std::max(a_sq, p.force[i].squaredNorm() / (m * m));
    omega_sq = std::max(omega_sq, 2.0 * stiffness[i] / m);
    if (p.kind[i] == Kind::Fluid) rho = std::max(rho, p.density[i]);
  });
  return {v_sq, a_sq, omega_sq, rho, bad == kNone ? -1 : bad};
}

}  // namespace

void opening_kick_drift(ParticleSystem& p, double half_dt, double dt, std::vector<Vec3>& v_est) {
  v_est.resize(p.size());
#pragma omp parallel
  for_each_in_blocks({p.fluid, p.shell}, [&](std::uint32_t i) {
    const Vec3 dv = (half_dt / p.mass[i]) * p.force[i];
    if (p.active[i]) {
      p.velocity[i] += dv;
      p.position[i] += dt * p.velocity[i];
    }
    v_est[i] = p.velocity[i] + dv;
  });
}

void plate_velocity_estimate(const ParticleSystem& p, double upper_plate_velocity, std::vector<Vec3>& v_est) {
  for (std::uint32_t i = p.lower_plate.begin; i < p.lower_plate.end; ++i) v_est[i] = Vec3::Zero();
  for (std::uint32_t i = p.upper_plate.begin; i < p.upper_plate.end; ++i) v_est[i] = Vec3(0, 0, upper_plate_velocity);
}

KickScan closing_kick(ParticleSystem& p, double half_dt, const std::vector<double>& stiffness, double speed_limit_sq) {
  return kick_and_scan(p, half_dt, true, stiffness, speed_limit_sq);
}

KickScan scan_state(const ParticleSystem& p, const std::vector<double>& stiffness, double speed_limit_sq) {
  // The pass with kick = false only reads p.
  return kick_and_scan(const_cast<ParticleSystem&>(p), 0.0, false, stiffness, speed_limit_sq);
}

}  // namespace capsim
