#include "sph/sph_fluid.hpp"

#include "common/static_block.hpp"

namespace capsim {

namespace {

FluidViscosity make_viscosity(const SphParams& p) {
  const double guard_sq = p.viscosity_b * p.support * p.support;
  if (p.viscosity_law == ViscosityLaw::Morris) return MorrisViscosity{2.0 * p.dynamic_viscosity, guard_sq};
  return ArtificialViscosity{p.alpha, p.support, p.viscosity_b};
}

}  // namespace

SphFluid::SphFluid(const SphParams& params, int threads)
    : params_(params),
      kernel_(make_force_kernel(params.kernel, params.support)),
      density_kernel_(make_density_kernel(params.density_kernel, params.support)),
      eos_(params.rest_density, params.sound_speed),
      visc_(make_viscosity(params)),
      threads_(threads) {}

void SphFluid::compute_density(const ForceContext& ctx) {
  with_kernel(density_kernel_, [&](const auto& w) { sum_density(ctx, w); });
}

namespace {

// One thread's density sums, on locals (see forces/bond_loop.hpp: through
// references GCC reloads every pointer after each store).
struct DensityArrays {
  const Vec3* x;                   // m
  const std::uint8_t* active;      // ParticleSystem::active
  const std::uint32_t* ff_offset;  // fluid_fluid list, indexed by owner - ff_begin
  const std::uint32_t* ff_neighbor;
  std::uint32_t ff_begin;
  const std::uint32_t* fs_offset;  // fluid_solid list (virtual particles), indexed by owner - fs_begin
  const std::uint32_t* fs_neighbor;
  std::uint32_t fs_begin;
  double* rho;  // kg/m^3, this thread's buffer
};

// rho_i = m W(0) + sum_j m W(r_ij) over the half list (both ends) plus, with
// virtual particles, the solids within h of i (i's end only).
template <typename Kernel>
void density_block(const DensityArrays a, const Kernel w, double m, bool virtual_particles, std::uint32_t fluid_begin,
                   StaticBlock block) {
  const double h_sq = w.support() * w.support();
  for (std::int64_t k = block.begin; k < block.end; ++k) {
    const auto i = fluid_begin + static_cast<std::uint32_t>(k);
    if (!a.active[i]) continue;
    const Vec3 xi = a.x[i];
    double rho_i = m * w.value(0.0);
    for (std::uint32_t n = a.ff_offset[i - a.ff_begin]; n < a.ff_offset[i - a.ff_begin + 1]; ++n) {
      const std::uint32_t j = a.ff_neighbor[n];
      const double r_sq = (xi - a.x[j]).squaredNorm();
      if (r_sq >= h_sq) continue;
      const double wij = m * w.value(std::sqrt(r_sq));
      rho_i += wij;
      a.rho[j] += wij;
    }
    if (virtual_particles)
      for (std::uint32_t n = a.fs_offset[i - a.fs_begin]; n < a.fs_offset[i - a.fs_begin + 1]; ++n) {
        const double r_sq = (xi - a.x[a.fs_neighbor[n]]).squaredNorm();
        if (r_sq < h_sq) rho_i += m * w.value(std::sqrt(r_sq));
      }
    a.rho[i] += rho_i;
  }
}

}  // namespace

template <typename Kernel>
void SphFluid::sum_density(const ForceContext& ctx, const Kernel& kernel) {
  ParticleSystem& p = ctx.particles;
  const PairList& ff = ctx.neighbors.fluid_fluid();
  const PairList& fs = ctx.neighbors.fluid_solid();
  const double m = params_.fluid_mass;
  const bool virtual_particles = fs.enabled && params_.virtual_particles;
  const IndexRange fluid = p.fluid;
  const TaitEOS eos = eos_;
  if (!density_buffers_.bound_to(p.density)) density_buffers_.bind(threads_, p.density, 0.0);
  p_over_rho_sq_.resize(p.size(), 0.0);
  double* p_over_rho_sq = p_over_rho_sq_.data();
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k)
      if (p.active[fluid.begin + k]) p.density[fluid.begin + k] = 0.0;
    const int t = ForceAccumulator::thread();
    const DensityArrays a{p.position.data(),  p.active.data(), ff.offset.data(),
                          ff.neighbor.data(), ff.owners.begin, fs.offset.data(),
                          fs.neighbor.data(), fs.owners.begin, density_buffers_.of(t).data()};
    density_block(a, kernel, m, virtual_particles, fluid.begin,
                  static_block(std::int64_t(fluid.size()), t, omp_get_num_threads()));
#pragma omp barrier
    density_buffers_.reduce_into_target(fluid.begin, fluid.end);
    double* pressure = p.pressure.data();
    const double* density = p.density.data();
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(fluid.size()); ++k) {
      const auto i = fluid.begin + k;
      pressure[i] = eos.pressure(density[i]);
      p_over_rho_sq[i] = pressure[i] / (density[i] * density[i]);
    }
  }
}

}  // namespace capsim
