#pragma once
// Tait equation of state, as in LAMMPS sph/taitwater (the paper's Eq. 3 with
// its missing square restored, see paper/DEVIATIONS.md):
//   P(rho) = B [ (rho/rho0)^7 - 1 ],  B = c0^2 rho0 / 7          [Pa]
// P > 0 when compressed; P'(rho0) = c0^2.
// Internal energy per unit mass, u(rho) = integral of P / rho^2 from rho0:
//   u = (B / rho0) [ (x^6 - 1) / 6 + 1 / x - 1 ],  x = rho / rho0   [J/kg]
// (u >= 0, zero at rho0), so the SPH force -sum m_i du/drho_i grad rho_i
// conserves sum m (u + v^2 / 2) with the plates' work.
#include <cmath>

namespace capsim {

class TaitEOS {
 public:
  TaitEOS(double rest_density, double sound_speed)
      : rho0_(rest_density), c0_(sound_speed), b_(sound_speed * sound_speed * rest_density / 7.0) {}

  double pressure(double rho) const {
    const double x = rho / rho0_;
    const double x3 = x * x * x;
    return b_ * (x3 * x3 * x - 1.0);
  }
  double specific_internal_energy(double rho) const {
    const double x = rho / rho0_;
    return b_ / rho0_ * ((std::pow(x, 6) - 1.0) / 6.0 + 1.0 / x - 1.0);
  }
  double sound_speed() const { return c0_; }
  double rest_density() const { return rho0_; }
  double B() const { return b_; }

 private:
  double rho0_, c0_, b_;
};

}  // namespace capsim
