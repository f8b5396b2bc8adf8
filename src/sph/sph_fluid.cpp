#include "sph/sph_fluid.hpp"

namespace capsim {

SphFluid::SphFluid(const SphParams& params, int threads)
    : params_(params),
      kernel_(make_force_kernel(params.kernel, params.support)),
      density_kernel_(make_density_kernel(params.density_kernel, params.support)),
      eos_(params.rest_density, params.sound_speed),
      visc_{params.alpha, params.support, params.viscosity_b},
      threads_(threads) {}

void SphFluid::compute_density(const ForceContext& ctx) {
  with_kernel(density_kernel_, [&](const auto& w) { sum_density(ctx, w); });
}

template <typename Kernel>
void SphFluid::sum_density(const ForceContext& ctx, const Kernel& kernel) {
  ParticleSystem& p = ctx.particles;
  const PairList& ff = ctx.neighbors.fluid_fluid();
  const PairList& fs = ctx.neighbors.fluid_solid();
  const double h_sq = kernel.support() * kernel.support();
  const double m = params_.fluid_mass;
  const bool virtual_particles = fs.enabled && params_.virtual_particles;
  const IndexRange fluid = p.fluid;
  if (!density_buffers_.bound_to(p.density)) density_buffers_.bind(threads_, p.density, 0.0);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k)
      if (p.active[fluid.begin + k]) p.density[fluid.begin + k] = 0.0;
    std::vector<double>& buf = density_buffers_.of(ForceAccumulator::thread());
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k) {
      const auto i = fluid.begin + static_cast<std::uint32_t>(k);
      if (!p.active[i]) continue;
      const Vec3 xi = p.position[i];
      double rho_i = m * kernel.value(0.0);
      for (std::uint32_t n = ff.begin(i); n < ff.end(i); ++n) {
        const std::uint32_t j = ff.neighbor[n];
        const double r_sq = (xi - p.position[j]).squaredNorm();
        if (r_sq >= h_sq) continue;
        const double w = m * kernel.value(std::sqrt(r_sq));
        rho_i += w;
        buf[j] += w;
      }
      if (virtual_particles)
        for (std::uint32_t n = fs.begin(i); n < fs.end(i); ++n) {
          const double r_sq = (xi - p.position[fs.neighbor[n]]).squaredNorm();
          if (r_sq < h_sq) rho_i += m * kernel.value(std::sqrt(r_sq));
        }
      buf[i] += rho_i;
    }
    density_buffers_.reduce_into_target(fluid.begin, fluid.end);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k) {
      const auto i = fluid.begin + k;
      p.pressure[i] = eos_.pressure(p.density[i]);
    }
  }
}

}  // namespace capsim
