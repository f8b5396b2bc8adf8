#include "sph/fluid_force_term.hpp"

#include <algorithm>

namespace capsim {

void FluidForceTerm::plan_neighbors(NeighborPlan& plan) const {
  plan.fluid_fluid = true;
  plan.cutoff_ff = std::max(plan.cutoff_ff, sph_.support());
}

void FluidForceTerm::add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport&) {
  const ParticleSystem& p = ctx.particles;
  const double m = sph_.fluid_mass(), c_sum = 2.0 * sph_.eos().sound_speed();
  with_kernel(sph_.kernel(), [&](const auto& w) {
    const FluidPair<std::decay_t<decltype(w)>> eval{
        p.density.data(), sph_.pressure_over_rho_sq(), ctx.velocity_estimate.data(), w, sph_.viscosity(), m, c_sum};
    add_pair_forces(p, ctx.neighbors.fluid_fluid(), p.fluid, eval, acc);
  });
}

}  // namespace capsim
