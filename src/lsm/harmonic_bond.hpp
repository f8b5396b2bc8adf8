#pragma once
// Lattice-spring bond, paper Eq. 8 (LAMMPS bond_style harmonic convention):
//   U(r) = kb (r - r0)^2                       [J]
//   F_i  = -dU/dr * (x_i - x_j)/r = -2 kb (r - r0) (x_i - x_j)/r,  F_j = -F_i
// A stretched bond (r > r0) pulls i towards j. Stiffness d2U/dr2 = 2 kb.
// Optional dashpot along the bond (not in the paper; default off):
//   F_i += -gamma ((v_i - v_j) . e) e,  e = (x_i - x_j)/r,
//   gamma = damping_ratio * 2 sqrt(2 kb * m/2)  (critical damping of one bond).
// It removes the shell's ringing without touching the static force curve.
#include <cmath>

#include "common/vec3.hpp"

namespace capsim {

struct HarmonicBond {
  double kb;     // N/m
  double gamma;  // N s/m, dashpot coefficient (0: undamped)

  double energy(double r, double r0) const { return kb * (r - r0) * (r - r0); }
  // Scalar s with F_i = s * (x_i - x_j).
  double force_over_r(double r, double r0) const { return -2.0 * kb * (r - r0) / r; }
  double stiffness() const { return 2.0 * kb; }
  // Scalar s with F_i = s * (x_i - x_j), for relative velocity v_ij.
  double damping_over_r(const Vec3& d, const Vec3& v_ij, double r) const { return -gamma * v_ij.dot(d) / (r * r); }
  static double gamma_for(double damping_ratio, double kb, double mass) {
    return damping_ratio * 2.0 * std::sqrt(2.0 * kb * 0.5 * mass);
  }
};

}  // namespace capsim
