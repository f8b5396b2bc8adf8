#include "lsm/bond_forces.hpp"

namespace capsim {

void add_bond_forces(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  const BondNetwork& bonds = ctx.bonds;
  acc.potential_energy += acc.for_each_owner(p, p.shell, [&](std::uint32_t i, ForceAccumulator::ThreadView& t) {
    const Vec3 xi = p.position[i], vi = ctx.velocity_estimate[i];
    Vec3 fi = Vec3::Zero();
    int intact = 0;
    for (std::uint32_t n = bonds.row_begin(i); n < bonds.row_end(i); ++n) {
      const std::uint32_t b = bonds.row_bond(n);
      if (!bonds.intact(b)) continue;
      const std::uint32_t j = bonds.i(b) == i ? bonds.j(b) : bonds.i(b);
      const Vec3 d = xi - p.position[j];
      const double r = d.norm();
      double s = bond.force_over_r(r, bonds.r0(b));
      if (bond.gamma > 0) s += bond.damping_over_r(d, vi - ctx.velocity_estimate[j], r);
      fi += s * d;
      ++intact;
      if (acc.track_energy) t.energy += 0.5 * bond.energy(r, bonds.r0(b));  // each bond is seen twice
    }
    t.force[i] += fi;
    if (acc.track_stiffness) t.stiffness[i] += intact * bond.stiffness();
  });
}

}  // namespace capsim
