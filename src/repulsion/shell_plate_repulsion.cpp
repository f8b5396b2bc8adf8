#include "repulsion/shell_plate_repulsion.hpp"

namespace capsim {

void add_shell_plate_repulsion(const ForceContext& ctx, const RepulsivePair& repulsion, ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  const PairList& sp = ctx.neighbors.shell_plate();
  if (!sp.enabled || !repulsion.active()) return;
  const double sigma_sq = repulsion.cutoff() * repulsion.cutoff();
  acc.potential_energy += acc.for_each_owner(p, p.shell, [&](std::uint32_t i, ForceAccumulator::ThreadView& t) {
    const Vec3 xi = p.position[i];
    Vec3 fi = Vec3::Zero();
    for (std::uint32_t n = sp.begin(i); n < sp.end(i); ++n) {
      const std::uint32_t j = sp.neighbor[n];
      const Vec3 d = xi - p.position[j];
      const double r_sq = d.squaredNorm();
      if (r_sq >= sigma_sq) continue;
      const double r = std::sqrt(r_sq);
      const Vec3 f = repulsion.force_over_r(r) * d;
      fi += f;
      t.force[j] -= f;
      if (acc.track_stiffness) {
        const double k = std::abs(repulsion.stiffness(r));
        t.stiffness[i] += k;
        t.stiffness[j] += k;
      }
      if (acc.track_energy) t.energy += repulsion.energy(r);
    }
    t.force[i] += fi;
  });
}

}  // namespace capsim
