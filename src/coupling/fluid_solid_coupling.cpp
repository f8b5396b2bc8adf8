#include "coupling/fluid_solid_coupling.hpp"

namespace capsim {

void FluidSolidCoupling::add_forces(const ForceContext& ctx, ForceAccumulator& acc) const {
  const ParticleSystem& p = ctx.particles;
  const PairList& fs = ctx.neighbors.fluid_solid();
  if (!fs.enabled) return;
  const auto& v = ctx.velocity_estimate;
  const LucyKernel& w = sph_.kernel();
  const ArtificialViscosity& visc = sph_.viscosity();
  const double h_sq = w.support() * w.support();
  const double sigma_sq = repulsion_.active() ? repulsion_.cutoff() * repulsion_.cutoff() : 0.0;
  const double m = sph_.fluid_mass(), c_sum = 2.0 * sph_.eos().sound_speed();
  // Without virtual particles only Eq. 12 acts here (h_sq = 0 skips the SPH part).
  const double h_sq_virtual = sph_.virtual_particles() ? h_sq : 0.0;
  acc.potential_energy += acc.for_each_owner(p, p.fluid, [&](std::uint32_t i, ForceAccumulator::ThreadView& t) {
    const Vec3 xi = p.position[i], vi = v[i];
    const double rho_i = p.density[i];
    const double p_i = p.pressure[i] / (rho_i * rho_i);
    Vec3 fi = Vec3::Zero();
    for (std::uint32_t n = fs.begin(i); n < fs.end(i); ++n) {
      const std::uint32_t j = fs.neighbor[n];
      const Vec3 d = xi - p.position[j];
      const double r_sq = d.squaredNorm();
      double s = 0;
      if (r_sq < h_sq_virtual) {
        const double r = std::sqrt(r_sq);
        const double pi = no_slip_ ? visc.pi((vi - v[j]).dot(d), r_sq, c_sum, 2.0 * rho_i) : 0.0;
        s -= m * m * (p_i + pi) * w.gradient_over_r(r);
      }
      if (r_sq < sigma_sq) {
        const double r = std::sqrt(r_sq);
        s += repulsion_.force_over_r(r);
        if (acc.track_stiffness) {
          const double k = std::abs(repulsion_.stiffness(r));
          t.stiffness[i] += k;
          t.stiffness[j] += k;
        }
        if (acc.track_energy) t.energy += repulsion_.energy(r);
      }
      if (s == 0) continue;
      fi += s * d;
      t.force[j] -= s * d;
    }
    t.force[i] += fi;
  });
}

}  // namespace capsim
