#pragma once
// Wendland C2 kernel in 3D, with h the support radius (W = 0 for r >= h):
//   W(r)  = 21 / (2 pi h^3) (1 - q)^4 (1 + 4 q),  q = r/h < 1           [1/m^3]
//   dW/dr = -210 / (pi h^4) q (1 - q)^3                                  [1/m^4]
// Normalised: integral of W over space = 1 (tests/kernel_test.cpp). Positive
// Fourier transform, so a particle pair cannot pair-collapse, unlike the Lucy
// kernel at large neighbour counts: the kernel to widen the support with
// (fluid.support_ratio) when 6 neighbours at h = 1.1 dL are too few.
#include <cmath>

namespace capsim {

class WendlandC2Kernel {
 public:
  explicit WendlandC2Kernel(double h)
      : h_(h), inv_h_(1.0 / h), w_norm_(21.0 / (2.0 * M_PI * h * h * h)), grad_norm_(-210.0 / (M_PI * h * h * h * h)) {}

  double support() const { return h_; }
  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 1.0) return 0.0;
    const double u = 1.0 - q;
    return w_norm_ * u * u * u * u * (1.0 + 4.0 * q);
  }
  // dW/dr divided by r, so that grad_i W = (x_i - x_j) * gradient_over_r(r).
  double gradient_over_r(double r) const {
    const double q = r * inv_h_;
    if (q >= 1.0) return 0.0;
    const double u = 1.0 - q;
    return grad_norm_ * inv_h_ * u * u * u;
  }
  double derivative(double r) const { return gradient_over_r(r) * r; }

 private:
  double h_, inv_h_, w_norm_, grad_norm_;
};

}  // namespace capsim
