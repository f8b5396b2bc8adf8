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
  const IndexRange fluid = p.fluid;
  OrderedSum energy;
#pragma omp parallel
  {
    const int t = ForceAccumulator::thread();
    std::vector<Vec3>& buf = acc.force.of(t);
    std::vector<double>& stiff = acc.stiffness.of(t);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k) {
      const auto i = fluid.begin + static_cast<std::uint32_t>(k);
      if (!p.active[i]) continue;
      const Vec3 xi = p.position[i], vi = v[i];
      const double rho_i = p.density[i];
      const double two_p = 2.0 * p.pressure[i] / (rho_i * rho_i);
      Vec3 fi = Vec3::Zero();
      for (std::uint32_t n = fs.begin(i); n < fs.end(i); ++n) {
        const std::uint32_t j = fs.neighbor[n];
        const Vec3 d = xi - p.position[j];
        const double r_sq = d.squaredNorm();
        double s = 0;
        if (r_sq < h_sq) {
          const double r = std::sqrt(r_sq);
          const double pi = no_slip_ ? visc.pi((vi - v[j]).dot(d), r_sq, c_sum, 2.0 * rho_i) : 0.0;
          s -= m * m * (two_p + pi) * w.gradient_over_r(r);
        }
        if (r_sq < sigma_sq) {
          const double r = std::sqrt(r_sq);
          s += repulsion_.force_over_r(r);
          if (acc.track_stiffness) {
            const double kk = std::abs(repulsion_.stiffness(r));
            stiff[i] += kk;
            stiff[j] += kk;
          }
          if (acc.track_energy) energy.local() += repulsion_.energy(r);
        }
        if (s == 0) continue;
        fi += s * d;
        buf[j] -= s * d;
      }
      buf[i] += fi;
    }
  }
  acc.potential_energy += energy.total();
}

}  // namespace capsim
