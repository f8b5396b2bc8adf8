#include "lsm/bond_forces.hpp"

namespace capsim {

void add_bond_forces(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  const BondNetwork& bonds = ctx.bonds;
  const auto& v = ctx.velocity_estimate;
  const auto n = static_cast<std::int64_t>(bonds.size());
  const double k = bond.stiffness();
  OrderedSum energy;
#pragma omp parallel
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
      const double r = d.norm();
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
}

}  // namespace capsim
