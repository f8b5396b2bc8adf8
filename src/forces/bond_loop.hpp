#pragma once
// The one loop over the shell's bonds, templated on a bond law (lsm/*_bond.hpp).
// For every intact bond b = (i, j) with d = x_i - x_j, r = |d|:
//   s = law.force_over_r(r, r0) [+ dashpot.force_over_r(d, v_i - v_j, r)],
//   F_i += s d, F_j -= s d,
// plus law.stiffness(r, r0) (N/m) on both and law.energy(r, r0) (J) when the
// accumulator tracks them. With ctx.breaking set, a bond longer than
// ratio x r0 breaks now (recorded in the BondNetwork) and exerts no force:
// breakage fused into the force pass. In parallel over contiguous blocks of the
// bond list, each thread adding to both ends in its own buffer (reduced in
// thread order, so a fixed thread count gives identical sums).
#include <cmath>
#include <cstddef>

#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"

namespace capsim {

// Optional dashpot along a bond (not in the paper; default off):
//   F_i += -gamma ((v_i - v_j) . e) e,  e = (x_i - x_j)/r,
//   gamma = damping_ratio * 2 sqrt(2 kb * m/2)  (critical damping of one harmonic bond).
// It removes the shell's ringing without touching the static force curve.
struct BondDashpot {
  double gamma = 0;  // N s/m (0: undamped)
  // Scalar s with F_i = s * (x_i - x_j), for relative velocity v_ij.
  double force_over_r(const Vec3& d, const Vec3& v_ij, double r) const { return -gamma * v_ij.dot(d) / (r * r); }
  static double gamma_for(double damping_ratio, double kb, double mass) {
    return damping_ratio * 2.0 * std::sqrt(2.0 * kb * 0.5 * mass);
  }
};

// Returns the number of bonds that broke in this pass.
template <typename Law>
std::size_t add_bond_forces(const ForceContext& ctx, const Law& law, const BondDashpot& dashpot,
                            ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  BondNetwork& bonds = ctx.bonds;
  const auto& v = ctx.velocity_estimate;
  const auto n = static_cast<std::int64_t>(bonds.size());
  const BondBreakRule* rule = ctx.breaking;
  const double ratio_sq = rule ? rule->ratio * rule->ratio : 0.0;
  OrderedSum energy;
  std::size_t broke = 0;
#pragma omp parallel reduction(+ : broke)
  {
    const int t = ForceAccumulator::thread();
    std::vector<Vec3>& f = acc.force.of(t);
    std::vector<double>& stiff = acc.stiffness.of(t);
    double& e = energy.local();
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < n; ++b) {
      if (!bonds.intact(b)) continue;
      const std::uint32_t i = bonds.i(b), j = bonds.j(b);
      const Vec3 d = p.position[i] - p.position[j];
      const double r_sq = d.squaredNorm();
      if (rule && bonds.break_if_overstretched(static_cast<std::size_t>(b), r_sq, ratio_sq, rule->step, rule->time)) {
        ++broke;
        continue;
      }
      const double r = std::sqrt(r_sq), r0 = bonds.r0(b);
      double s = law.force_over_r(r, r0);
      if (dashpot.gamma > 0) s += dashpot.force_over_r(d, v[i] - v[j], r);
      f[i] += s * d;
      f[j] -= s * d;
      if (acc.track_stiffness) {
        const double k = law.stiffness(r, r0);
        stiff[i] += k;
        stiff[j] += k;
      }
      if (acc.track_energy) e += law.energy(r, r0);
    }
  }
  acc.potential_energy += energy.total();
  if (rule) bonds.count_new_breaks(broke);
  return broke;
}

}  // namespace capsim
