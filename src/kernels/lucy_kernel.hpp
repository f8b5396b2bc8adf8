#pragma once
// Lucy kernel in 3D with LAMMPS semantics: h is the support radius.
//   W(r)     = 105 / (16 pi h^3) (1 + 3q) (1 - q)^3,  q = r/h < 1, else 0   [1/m^3]
//   dW/dr    = -315 / (4 pi h^4) q (1 - q)^2                                [1/m^4]
// Normalised: integral of W over space = 1.
#include <cmath>

namespace capsim {

class LucyKernel {
 public:
  explicit LucyKernel(double h)
      : h_(h),
        inv_h_(1.0 / h),
        w_norm_(105.0 / (16.0 * M_PI * h * h * h)),
        grad_norm_(-315.0 / (4.0 * M_PI * h * h * h * h)) {}

  double support() const { return h_; }
  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 1.0) return 0.0;
    const double u = 1.0 - q;
    return w_norm_ * (1.0 + 3.0 * q) * u * u * u;
  }
  // dW/dr divided by r, so that grad_i W = (x_i - x_j) * gradient_over_r(r).
  double gradient_over_r(double r) const {
    const double q = r * inv_h_;
    if (q >= 1.0) return 0.0;
    const double u = 1.0 - q;
    return grad_norm_ * inv_h_ * u * u;
  }
  double derivative(double r) const { return gradient_over_r(r) * r; }

 private:
  double h_, inv_h_, w_norm_, grad_norm_;
};

}  // namespace capsim
