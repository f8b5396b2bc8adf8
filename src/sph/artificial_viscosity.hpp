#pragma once
// Monaghan artificial viscosity as LAMMPS sph/taitwater applies it (paper Eq. 4
// with c0 replaced by c_i + c_j = 2 c0, see paper/DEVIATIONS.md):
//   only for approaching pairs, v_ij . r_ij < 0 with v_ij = v_i - v_j, r_ij = x_i - x_j:
//   mu_ij  = h (v_ij . r_ij) / (r_ij^2 + b h^2)
//   Pi_ij  = -alpha (c_i + c_j) mu_ij / (rho_i + rho_j)         [m^5 / (kg s^2)] (same as P/rho^2)
// Pi_ij >= 0: it adds to the pair's repulsion and removes relative velocity.
// alpha = 8 nu / (h c0) (Eq. 5) makes the dissipated shear match kinematic viscosity nu.
#include "common/vec3.hpp"

namespace capsim {

struct ArtificialViscosity {
  static constexpr bool kNonCentral = false;  // central: a part of the pair scalar s (sph/viscosity_law.hpp)
  double alpha;                               // -
  double h;                                   // m, kernel support
  double b;                                   // -, singularity guard

  double pi(double v_dot_r, double r_sq, double c_sum, double rho_sum) const {
    if (v_dot_r >= 0.0) return 0.0;
    const double mu = h * v_dot_r / (r_sq + b * h * h);
    return -alpha * c_sum * mu / rho_sum;
  }
};

}  // namespace capsim
