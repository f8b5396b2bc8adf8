#pragma once
// Fluid-solid interface (one loop over the fluid_solid list, two effects):
// 1. Virtual particles (the paper's no-slip device): a solid particle j within
//    h of fluid particle i stands for a fluid particle with i's density and
//    pressure and j's velocity:
//      F_i = -m_f^2 (2 P_i/rho_i^2 + Pi_ij) grad_i W(r_ij),   F_j = -F_i
//    Pi_ij (artificial viscosity with v_j = solid velocity) is the no-slip part
//    and is dropped when coupling.no_slip = false (free slip).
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
