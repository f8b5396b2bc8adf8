#include "sph/fluid_force_term.hpp"

#include <algorithm>
#include <cmath>

namespace capsim {

void FluidForceTerm::plan_neighbors(NeighborPlan& plan) const {
  plan.fluid_fluid = true;
  plan.cutoff_ff = std::max(plan.cutoff_ff, sph_.support());
}

void FluidForceTerm::add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport&) {
  const ParticleSystem& p = ctx.particles;
  const double m = sph_.fluid_mass(), c_sum = 2.0 * sph_.eos().sound_speed();
  with_kernel(sph_.kernel(), [&](const auto& w) {
    with_viscosity(sph_.viscosity(), [&](const auto& visc) {
      const FluidPair<std::decay_t<decltype(w)>, std::decay_t<decltype(visc)>> eval{
          p.density.data(), sph_.pressure_over_rho_sq(), ctx.velocity_estimate.data(), w, visc, m, c_sum};
      add_pair_forces(p, ctx.neighbors.fluid_fluid(), p.fluid, eval, acc);
    });
  });
}

namespace {

// The Tait sound speed c0 (rho/rho0)^3, never below c0 (sph/tait_eos.hpp, gamma = 7).
double sound_speed_at(const SphParams& s, double rho) {
  const double x = rho / s.rest_density;
  return s.sound_speed * std::max(1.0, x * x * x);
}

}  // namespace

void FluidForceTerm::add_dt_limits(const LimitScan& scan, DtLimits& limits) const {
  const SphParams& s = sph_.params();
  const double h = s.support;
  const double c = sound_speed_at(s, scan.fluid_density_max);
  limits.add(TimeClass::Slow, h / (c + std::sqrt(scan.speed_sq_max)), "acoustic CFL", *this, kAcoustic);
  const double nu = s.viscosity_law == ViscosityLaw::Morris ? s.dynamic_viscosity / s.rest_density
                                                            : s.alpha * h * s.sound_speed / 8.0;
  if (nu > 0) limits.add(TimeClass::Slow, h * h / (8.0 * nu), "viscous diffusion", *this, kViscous);
}

void FluidForceTerm::add_lammps(const LammpsContext&, LammpsScript& out) const {
  const SphParams& s = sph_.params();
  if (s.kernel != SphKernel::Lucy) {
    out.refuse("fluid.kernel = wendland_c2: LAMMPS's SPH package (sph/taitwater) has the Lucy kernel only; use lucy");
    return;
  }
  const std::string fluid = std::to_string(lammps_type(Kind::Fluid)), h = lammps_number(s.support);
  const bool morris = s.viscosity_law == ViscosityLaw::Morris;
  // sph/taitwater/morris: the same pressure, Morris's viscosity with the dynamic viscosity mu in place of
  // the artificial one (its coefficient is mu, mass / (distance time)), without a guard: r . grad W / r^2.
  const char* style = morris ? "sph/taitwater/morris" : "sph/taitwater";
  const double viscosity = morris ? s.dynamic_viscosity : s.alpha;
  out.pair_styles.push_back({"sph/rhosum", "1", ""});
  out.pair_styles.push_back({style, "", ""});
  out.pair_coeffs.push_back({fluid + " " + fluid, "sph/rhosum", h});
  out.pair_coeffs.push_back(
      {fluid + " " + fluid, style,
       lammps_number(s.rest_density) + " " + lammps_number(s.sound_speed) + " " + lammps_number(viscosity) + " " + h});
  out.group_lines.push_back("group fluid type " + fluid);
  out.group_lines.emplace_back("fix fluid_sph fluid sph");
  out.carried.emplace_back(morris ? "SPH fluid (sph/rhosum quadric density, sph/taitwater/morris Lucy forces, "
                                    "Morris viscosity)"
                                  : "SPH fluid (sph/rhosum quadric density, sph/taitwater Lucy forces)");
  if (s.density_kernel != SphKernel::Quadric)
    out.dropped.push_back(std::string("the ") + (s.density_kernel == SphKernel::Lucy ? "Lucy" : "Wendland C2") +
                          " density sum: LAMMPS's sph/rhosum sums with the quadric kernel, so the exported fluid "
                          "does not start at rest density; set fluid.density_kernel=quadric for the same start");
  if (morris) {
    out.dropped.push_back("the guard fluid.viscosity_b h^2 = " + lammps_number(s.viscosity_b) +
                          " h^2 of Morris's viscosity: sph/taitwater/morris has none (r . grad W / r^2)");
    return;
  }
  // sph/taitwater's artificial viscosity has the guard 0.01 h^2 written in.
  if (s.viscosity_b != 0.01)
    out.dropped.push_back("fluid.viscosity_b = " + lammps_number(s.viscosity_b) +
                          ": sph/taitwater's artificial viscosity has b = 0.01");
}

double FluidForceTerm::limit_measure(int id, const ParticleSystem& p, const std::vector<double>&,
                                     std::uint32_t i) const {
  if (id == kViscous) return p.velocity[i].norm();
  if (p.kind[i] != Kind::Fluid) return -1.0;
  return sound_speed_at(sph_.params(), p.density[i]) + p.velocity[i].norm();
}

}  // namespace capsim
