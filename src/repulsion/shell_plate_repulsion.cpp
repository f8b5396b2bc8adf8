#include "repulsion/shell_plate_repulsion.hpp"

namespace capsim {

void add_shell_plate_repulsion(const ForceContext& ctx, const RepulsivePair& repulsion, ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  const PairList& sp = ctx.neighbors.shell_plate();
  if (!sp.enabled || !repulsion.active()) return;
  const double sigma_sq = repulsion.cutoff() * repulsion.cutoff();
  const IndexRange shell = p.shell;
  OrderedSum energy;
#pragma omp parallel
  {
    const int t = ForceAccumulator::thread();
    std::vector<Vec3>& buf = acc.force.of(t);
    std::vector<double>& stiff = acc.stiffness.of(t);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(shell.size()); ++k) {
      const auto i = shell.begin + static_cast<std::uint32_t>(k);
      if (!p.active[i]) continue;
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
        buf[j] -= f;
        if (acc.track_stiffness) {
          const double kk = std::abs(repulsion.stiffness(r));
          stiff[i] += kk;
          stiff[j] += kk;
        }
        if (acc.track_energy) energy.local() += repulsion.energy(r);
      }
      buf[i] += fi;
    }
  }
  acc.potential_energy += energy.total();
}

}  // namespace capsim
