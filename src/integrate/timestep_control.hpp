#pragma once
// Stability limits of the active terms, and the adaptive step built from them:
//   acoustic   h / (c + v_max), c = c0 max(1, (rho_max/rho0)^3)   (fluid present; c is the
//              Tait sound speed at the densest fluid particle, c0 (rho/rho0)^3, never below c0)
//   viscous    h^2 / (8 nu), nu = alpha h c0 / 8   (fluid present, alpha > 0: the artificial viscosity's)
//   stiffness  2 / omega_max, omega_max^2 <= max_i 2 S_i / m_i   (Gershgorin bound;
//              S_i = sum of pair/bond stiffnesses on particle i; bonds, repulsion, walls)
//   force      sqrt(h / a_max)
// dt = safety * min(limits), at most dt_max, growing by at most 10 % per step.
#include <string>

namespace capsim {

struct StabilityLimits {
  double acoustic = 1e300, viscous = 1e300, stiffness = 1e300, force = 1e300;  // s
  double tightest() const;
  std::string limiting_term() const;
};

class TimestepController {
 public:
  TimestepController(double safety, double dt_max, double dt_min) : safety_(safety), dt_max_(dt_max), dt_min_(dt_min) {}
  // Next step from the limits; throws capsim::Error below dt_min.
  double next(const StabilityLimits& limits, double previous_dt) const;

 private:
  double safety_, dt_max_, dt_min_;
};

}  // namespace capsim
