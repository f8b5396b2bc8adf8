#pragma once
// Morris et al. (1997) laminar viscosity, the SPH form of mu laplacian(v) (fluid.viscosity_law = morris):
//   F_i = m_i m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad_i W_ij) / (r_ij^2 + b h^2) v_ij,   F_j = -F_i
// with r_ij = x_i - x_j, v_ij = v_i - v_j and grad_i W_ij = r_ij dW/dr / r (dW/dr < 0), so
// r_ij . grad_i W_ij = r dW/dr < 0: F_i is along -v_ij, it slows i relative to j (always dissipative,
// for approaching, separating and sliding pairs alike, unlike the artificial viscosity).
// Non-central: the force is along v_ij, not r_ij; the pair loop adds it as PairExtras::noncentral
// (forces/pair_loop.hpp), on i and minus on j: Newton III holds exactly, angular momentum does not
// (Morris's form does not conserve it; the artificial viscosity, central, does).
// mu is the dynamic viscosity (fluid.dynamic_viscosity, Pa s; kinematic nu = mu / rho), the same
// for every particle, so mu_i + mu_j = 2 mu. b h^2 (b = fluid.viscosity_b, 0.01 as Morris's
// 0.01 h^2, h the kernel support here) keeps coincident pairs finite.
// Its dt bound, the viscous diffusion limit 0.125 h^2 / nu = h^2 rho0 / (8 mu), is the fluid
// term's (sph/fluid_force_term.hpp).
#include "common/vec3.hpp"

namespace capsim {

struct MorrisViscosity {
  static constexpr bool kNonCentral = true;  // a force along v_ij (forces/pair_loop.hpp)
  double mu_sum;                             // Pa s, mu_i + mu_j = 2 mu
  double guard_sq;                           // m^2, b h^2

  // N, the force on i: v_ij = v_i - v_j (m/s), g = dW/dr / r (1/m^5), mm = m_i m_j (kg^2).
  Vec3 force(const Vec3& v_ij, double r_sq, double g, double mm, double rho_i, double rho_j) const {
    return (mm * mu_sum / (rho_i * rho_j) * (r_sq * g) / (r_sq + guard_sq)) * v_ij;
  }
};

}  // namespace capsim
