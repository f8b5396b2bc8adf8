#include "coupling/fluid_solid_coupling.hpp"

#include <algorithm>

namespace capsim {

void FluidSolidCoupling::plan_neighbors(NeighborPlan& plan) const {
  // The list also carries the virtual particles of the density sum, so it is built even without repulsion.
  plan.fluid_solid = true;
  plan.cutoff_fs = std::max({plan.cutoff_fs, sph_.support(), repulsion_.active() ? repulsion_.cutoff() : 0.0});
}

void FluidSolidCoupling::add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport&) {
  const ParticleSystem& p = ctx.particles;
  const PairList& fs = ctx.neighbors.fluid_solid();
  if (!fs.enabled) return;
  const double h_sq = sph_.support() * sph_.support();
  // A cutoff of 0 leaves a part out: the contact in a slow pass, the virtual particles in a fast one.
  const bool contact = repulsion_.active() && pass_includes(ctx.parts, TimeClass::Fast);
  const bool virtuals = sph_.virtual_particles() && pass_includes(ctx.parts, TimeClass::Slow);
  const double sigma_sq = contact ? repulsion_.cutoff() * repulsion_.cutoff() : 0.0;
  const double m = sph_.fluid_mass(), c_sum = 2.0 * sph_.eos().sound_speed();
  const double h_sq_virtual = virtuals ? h_sq : 0.0;
  with_kernel(sph_.kernel(), [&](const auto& w) {
    with_viscosity(sph_.viscosity(), [&](const auto& visc) {
      const CouplingPair<std::decay_t<decltype(w)>, std::decay_t<decltype(visc)>> eval{p.density.data(),
                                                                                       p.pressure.data(),
                                                                                       ctx.velocity_estimate.data(),
                                                                                       w,
                                                                                       visc,
                                                                                       repulsion_,
                                                                                       m,
                                                                                       c_sum,
                                                                                       h_sq_virtual,
                                                                                       sigma_sq,
                                                                                       no_slip_};
      add_pair_forces(p, fs, p.fluid, eval, acc);
    });
  });
}

void FluidSolidCoupling::add_lammps(const LammpsContext&, LammpsScript& out) const {
  if (sph_.virtual_particles())
    out.dropped.emplace_back(
        "capsim's virtual particles (solids in the fluid's density and pressure, no-slip): LAMMPS couples "
        "fluid and solids by Eq. 12 alone; set coupling.virtual_particles=false for the same physics");
  const int fluid = lammps_type(Kind::Fluid);
  add_eq12_lammps(repulsion_,
                  {{lammps_type(Kind::Shell), fluid},
                   {lammps_type(Kind::LowerPlate), fluid},
                   {lammps_type(Kind::UpperPlate), fluid}},
                  out);
}

}  // namespace capsim
