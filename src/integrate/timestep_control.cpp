#include "integrate/timestep_control.hpp"

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"

namespace capsim {

double StabilityLimits::tightest() const { return std::min({acoustic, viscous, stiffness, force}); }

std::string StabilityLimits::limiting_term() const {
  const double t = tightest();
  if (t == stiffness) return "stiffness (bonds/repulsion)";
  if (t == acoustic) return "acoustic CFL";
  if (t == viscous) return "viscous diffusion";
  return "force/acceleration";
}

double TimestepController::next(const StabilityLimits& limits, double previous_dt) const {
  double dt = std::min(safety_ * limits.tightest(), dt_max_);
  if (previous_dt > 0) dt = std::min(dt, 1.1 * previous_dt);
  if (!(dt >= dt_min_)) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "blow-up: adaptive dt %.3g s fell below integrator.dt_min = %.3g s; limited by %s",
                  dt, dt_min_, limits.limiting_term().c_str());
    throw Error(msg);
  }
  return dt;
}

}  // namespace capsim
