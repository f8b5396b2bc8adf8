#pragma once
// Bilinear softening bond (shell.bond_law = bilinear; not in the paper): the
// harmonic bond of Eq. 8 up to r_s = soften_ratio r0, then a tension that falls
// linearly to zero at r_b = break_ratio r0, where the bond breaks. With
// x_s = r_s - r0 and L = r_b - r_s:
//   r <= r_s:       U = kb (r - r0)^2,                          F_i = -2 kb (r - r0) e
//   r_s < r < r_b:  U = kb x_s^2 + kb x_s (L^2 - (r_b - r)^2) / L,  F_i = -2 kb x_s (r_b - r) / L e
//   r >= r_b:       U = kb x_s (x_s + L), F = 0
// with e = (x_i - x_j)/r, F_j = -F_i (a stretched bond pulls i towards j).
// The force is continuous, so a bond breaks without a force jump; the work to
// break one bond is kb x_s (x_s + L), more than the harmonic bond's kb x_s^2 at
// the same peak force: a tougher, more ductile shell (cohesive-zone-like).
// Stiffness reported for the adaptive dt: |d2U/dr2| of the branch, 2 kb or 2 kb x_s / L.
#include "common/vec3.hpp"

namespace capsim {

struct BilinearBond {
  double kb;            // N/m
  double soften_ratio;  // -, r_s / r0
  double break_ratio;   // -, r_b / r0

  double energy(double r, double r0) const {
    const double rs = soften_ratio * r0, rb = break_ratio * r0, xs = rs - r0, l = rb - rs;
    if (r <= rs) return kb * (r - r0) * (r - r0);
    if (r >= rb) return kb * xs * (xs + l);
    return kb * xs * xs + kb * xs * (l * l - (rb - r) * (rb - r)) / l;
  }
  // Scalar s with F_i = s * (x_i - x_j).
  double force_over_r(double r, double r0) const {
    const double rs = soften_ratio * r0, rb = break_ratio * r0;
    if (r <= rs) return -2.0 * kb * (r - r0) / r;
    if (r >= rb) return 0.0;
    return -2.0 * kb * (rs - r0) * (rb - r) / ((rb - rs) * r);
  }
  double stiffness(double r, double r0) const {  // N/m
    const double rs = soften_ratio * r0, rb = break_ratio * r0;
    if (r <= rs) return 2.0 * kb;
    if (r >= rb) return 0.0;
    return 2.0 * kb * (rs - r0) / (rb - rs);
  }
};

}  // namespace capsim
