#pragma once
// Fluid-solid interface (one loop over the fluid_solid list, two effects):
// 1. Virtual particles (the paper's no-slip device): a solid particle j within
//    h of fluid particle i counts in i's density sum with the fluid mass m_f
//    (sph/sph_fluid.cpp), and acts with j's velocity:
//      F_i = -m_f^2 (P_i/rho_i^2 + Pi_ij) grad_i W(r_ij),   F_j = -F_i
//    The pressure part is minus the gradient of the fluid's internal energy
//    sum m_f u(rho_i) (sph/tait_eos.hpp) with respect to x_i and x_j, since
//    rho_i depends on x_j through m_f W(r_ij): energy-consistent
//    (tests/coupling_energy_test.cpp; paper/DEVIATIONS.md D8). The former
//    2 P_i/rho_i^2 (a mirror particle with P_j = P_i) made energy from nothing.
//    Pi_ij (artificial viscosity with v_j = solid velocity) is the no-slip,
//    dissipative part, dropped with coupling.no_slip = false (free slip).
//    coupling.virtual_particles = false drops the virtual particles from the
//    density and from here: Eq. 12 alone, as LAMMPS runs an exported scene.
// 2. Repulsion, Eq. 12 (see repulsion/repulsive_pair.hpp), for r < sigma.
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "repulsion/repulsive_pair.hpp"
#include "sph/sph_fluid.hpp"

namespace capsim {

class FluidSolidCoupling {
 public:
  FluidSolidCoupling(const SphFluid& sph, const RepulsivePair& repulsion, bool no_slip)
      : sph_(sph), repulsion_(repulsion), no_slip_(no_slip) {}
  void add_forces(const ForceContext& ctx, ForceAccumulator& acc) const;

 private:
  const SphFluid& sph_;
  RepulsivePair repulsion_;
  bool no_slip_;
};

}  // namespace capsim
