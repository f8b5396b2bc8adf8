#pragma once
// What one solver run says about one response (a target quantity), as the
// search algorithms see it. A run that never ruptured still says something:
// the capsule held its peak force, so its breaking force is at least that.
#include <cmath>

namespace capsim::design {

struct Outcome {
  enum class Kind {
    Value,    // the response was measured: value
    AtLeast,  // the response exceeds value (e.g. no rupture within the run length)
    None,     // nothing usable (the run failed, or the quantity is undefined for it)
  };
  Kind kind = Kind::None;
  double value = 0;

  static Outcome measured(double v) { return {Kind::Value, v}; }
  static Outcome at_least(double v) { return {Kind::AtLeast, v}; }
  static Outcome none() { return {}; }
  bool is_value() const { return kind == Kind::Value; }
};

// Which side of the target an outcome lies on: +1 above, -1 below, 0 unknown.
// A measured value <= 0 lies below any (positive) target.
inline int side_of(const Outcome& o, double target) {
  if (o.kind == Outcome::Kind::Value) return o.value > target ? 1 : (o.value < target ? -1 : 0);
  if (o.kind == Outcome::Kind::AtLeast && o.value >= target) return 1;
  return 0;
}

// Relative error of a measured value against the target; infinite otherwise.
inline double relative_error(const Outcome& o, double target) {
  return o.is_value() ? o.value / target - 1.0 : INFINITY;
}

}  // namespace capsim::design
