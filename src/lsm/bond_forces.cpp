#include "lsm/bond_forces.hpp"

namespace capsim {
namespace {

// The bond loop; breaks(b, r_sq) decides (and records) whether bond b breaks now.
template <typename Breaks>
std::size_t bond_pass(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc, Breaks&& breaks) {
  const ParticleSystem& p = ctx.particles;
  const BondNetwork& bonds = ctx.bonds;
  const auto& v = ctx.velocity_estimate;
  const auto n = static_cast<std::int64_t>(bonds.size());
  const double k = bond.stiffness();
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
      if (breaks(b, r_sq)) {
        ++broke;
        continue;
      }
      const double r = std::sqrt(r_sq);
      double s = bond.force_over_r(r, bonds.r0(b));
      if (bond.gamma > 0) s += bond.damping_over_r(d, v[i] - v[j], r);
      f[i] += s * d;
      f[j] -= s * d;
      if (acc.track_stiffness) {
        stiff[i] += k;
        stiff[j] += k;
      }
      if (acc.track_energy) e += bond.energy(r, bonds.r0(b));
    }
  }
  acc.potential_energy += energy.total();
  return broke;
}

}  // namespace

void add_bond_forces(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc) {
  bond_pass(ctx, bond, acc, [](std::int64_t, double) { return false; });
}

std::size_t break_and_add_bond_forces(const ForceContext& ctx, BondNetwork& bonds, const BondBreakRule& rule,
                                      const HarmonicBond& bond, ForceAccumulator& acc) {
  const double ratio_sq = rule.ratio * rule.ratio;
  const std::size_t broke = bond_pass(ctx, bond, acc, [&](std::int64_t b, double r_sq) {
    return bonds.break_if_overstretched(static_cast<std::size_t>(b), r_sq, ratio_sq, rule.step, rule.time);
  });
  bonds.count_new_breaks(broke);
  return broke;
}

}  // namespace capsim
