#pragma once
// The adaptive step, built from the bounds the scene's force terms state
// themselves (ForceTerm::add_dt_limits, forces/dt_limits.hpp: the SPH fluid's
// acoustic and viscous bounds, the Gershgorin frequency of the stiff terms, the
// force-driven plate's), and the integrator's own bound
//   force  sqrt(L / a_max)   (L = h with fluid, else dL; Simulation adds it)
// dt = safety * min(every bound), at most dt_max, growing by at most 10 % per step.
// Over both time classes; under integrator.respa = K a slow bound enters divided by K
// (DtLimits::set_respa: it bounds the outer step K dt).
#include <string>

#include "forces/dt_limits.hpp"

namespace capsim {

class TimestepController {
 public:
  TimestepController(double safety, double dt_max, double dt_min) : safety_(safety), dt_max_(dt_max), dt_min_(dt_min) {}
  // Next step from the limits; throws capsim::Error below dt_min.
  double next(const DtLimits& limits, double previous_dt) const;

 private:
  double safety_, dt_max_, dt_min_;
};

}  // namespace capsim
