#include "terms/term_registry.hpp"

#include "coupling/fluid_solid_coupling.hpp"
#include "gravity/gravity_term.hpp"
#include "lsm/bilinear_bond.hpp"
#include "lsm/bond_term.hpp"
#include "lsm/harmonic_bond.hpp"
#include "repulsion/shell_plate_repulsion.hpp"
#include "repulsion/wall_repulsion.hpp"
#include "sph/fluid_force_term.hpp"

namespace capsim {
namespace {

SphParams sph_params(const SceneConfig& c, double fluid_mass) {
  SphParams s{c.support_radius(), c.fluid.rest_density, c.fluid.sound_speed,
              c.alpha(),          c.fluid.viscosity_b,  fluid_mass};
  s.kernel = c.fluid.kernel;
  s.density_kernel = c.fluid.density_kernel;
  s.virtual_particles = c.coupling.virtual_particles;
  s.viscosity_law = c.fluid.viscosity_law;
  s.dynamic_viscosity = c.fluid.dynamic_viscosity;
  return s;
}

// shell.bond_law: one factory per word.
std::unique_ptr<ForceTerm> make_bond_term(const ShellParams& s) {
  const BondDashpot dashpot{BondDashpot::gamma_for(s.damping_ratio, s.kb(), s.particle_mass)};
  switch (s.bond_law) {
    case BondLaw::Bilinear:
      return std::make_unique<BondTerm<BilinearBond>>(BilinearBond{s.kb(), *s.soften_ratio, s.break_ratio}, dashpot);
    case BondLaw::Harmonic:
      break;
  }
  return std::make_unique<BondTerm<HarmonicBond>>(HarmonicBond{s.kb()}, dashpot);
}

RepulsivePair repulsion(const SceneConfig& c) {
  const auto& r = c.repulsion;
  return RepulsivePair(r.epsilon, c.sigma(), r.exponent_a, r.exponent_b, r.shift_force);
}

}  // namespace

SceneTerms build_terms(const SceneConfig& c, const Scene& scene, int threads) {
  SceneTerms out;
  const RepulsivePair eq12 = repulsion(c);
  const bool fluid = scene.particles.fluid.size() > 0;
  if (fluid) {
    out.sph = std::make_unique<SphFluid>(sph_params(c, scene.fluid_particle_mass), threads);
    out.terms.push_back(std::make_unique<FluidForceTerm>(*out.sph));
  }
  out.terms.push_back(make_bond_term(c.shell));
  if (fluid) out.terms.push_back(std::make_unique<FluidSolidCoupling>(*out.sph, eq12, c.coupling.no_slip));
  if (c.plates.model == PlateModel::Particles && eq12.active())
    out.terms.push_back(std::make_unique<ShellPlateRepulsion>(eq12));
  if (c.plates.model == PlateModel::Wall && eq12.active())
    out.terms.push_back(std::make_unique<WallRepulsion>(eq12, c.plates.layers, c.lattice.spacing));
  if (c.settle.gravity > 0) out.terms.push_back(std::make_unique<GravityTerm>(c.settle.gravity));
  return out;
}

}  // namespace capsim
