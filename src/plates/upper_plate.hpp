#pragma once
// Motion of the rigid upper plate (the lower plate is fixed).
// Displacement drive: z(t) = z0 - speed * (t - t_start) for t > t_start, exactly.
// Force drive: a rigid body of mass M under the capsule's load L(t) (N, +z) and
// an applied downward force F(t) = min(force_rate * (t - t_start), max_force):
//   M dv/dt = L - F(t) - M v / tau        (tau = damping_time; no damping term when 0)
// integrated with the same velocity-Verlet kicks as the particles.
// The force-driven plate bounds the adaptive dt as a rigid body on the contact
// stiffness K of the terms that push it: omega^2 = 2 K / M, fast class
// (forces/dt_limits.hpp).
#include "config/scene_config.hpp"
#include "forces/dt_limits.hpp"

namespace capsim {

class UpperPlate {
 public:
  UpperPlate(const PlateParams& params, double z0, double start_time)
      : params_(params), z0_(z0), z_(z0), start_(start_time) {}

  double z() const { return z_; }
  double velocity() const { return v_; }  // m/s, +z up
  double applied_force(double t) const;   // N, downward push of the drive (force drive)
  // Moves the plate from t to t + dt (drift).
  void drift(double t, double dt);
  // Half kick of the force-driven plate under its current load.
  void kick(double half_dt, double load, double t);
  // The slow half kick of multiple time stepping: v += half_dt x load / M (force drive; the
  // applied force and the damping act in the fast kicks).
  void impulse(double half_dt, double load) {
    if (force_driven()) v_ += half_dt * load / params_.mass;
  }
  bool force_driven() const { return params_.drive == PlateDrive::Force; }
  // Force drive: the plate's frequency 2 K / M (K = scan.upper_plate_stiffness); nothing at constant speed.
  void add_dt_limits(const LimitScan& scan, DtLimits& limits) const {
    if (force_driven())
      limits.add_frequency(TimeClass::Fast, 2.0 * scan.upper_plate_stiffness / params_.mass, "upper plate");
  }
  // Puts the plate back where a checkpoint found it.
  void restore(double z, double velocity) {
    z_ = z;
    v_ = velocity;
  }

 private:
  PlateParams params_;
  double z0_, z_, v_ = 0.0, start_;
};

}  // namespace capsim
