#include "plates/upper_plate.hpp"

#include <algorithm>

namespace capsim {

double UpperPlate::applied_force(double t) const {
  if (!force_driven()) return 0.0;
  const double f = params_.force_rate * std::max(0.0, t - start_);
  return params_.max_force ? std::min(f, *params_.max_force) : f;
}

void UpperPlate::drift(double t, double dt) {
  if (force_driven()) {
    z_ += dt * v_;
    return;
  }
  const double t_new = t + dt;
  z_ = z0_ - params_.speed * std::max(0.0, t_new - start_);
  v_ = t_new > start_ ? -params_.speed : 0.0;
}

void UpperPlate::kick(double half_dt, double load, double t) {
  if (!force_driven()) return;
  double a = (load - applied_force(t)) / params_.mass;
  if (params_.damping_time > 0) a -= v_ / params_.damping_time;
  v_ += half_dt * a;
}

}  // namespace capsim
