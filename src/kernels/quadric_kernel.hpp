#pragma once
// Quadric kernel in 3D, the one LAMMPS's pair_style sph/rhosum sums the
// density with (its forces use Lucy): h is the support radius.
//   W(r) = 2.1541870227086614782 / h^3 (1 - q^2)^4,  q = r/h < 1, else 0   [1/m^3]
// The constant is 1 / (4 pi integral_0^1 q^2 (1 - q^2)^4 dq) = 3465 / (512 pi):
// normalised, integral of W over space = 1. Used for the density only
// (fluid.density_kernel = quadric), so that a scene exported to LAMMPS and
// the same scene in capsim start at the same density.
namespace capsim {

class QuadricKernel {
 public:
  explicit QuadricKernel(double h) : h_(h), inv_h_sq_(1.0 / (h * h)), w_norm_(2.1541870227086614782 / (h * h * h)) {}

  double support() const { return h_; }
  double value(double r) const { return value_sq(r * r); }
  double value_sq(double r_sq) const {
    const double u = 1.0 - r_sq * inv_h_sq_;
    if (u <= 0.0) return 0.0;
    const double u2 = u * u;
    return w_norm_ * u2 * u2;
  }

 private:
  double h_, inv_h_sq_, w_norm_;
};

}  // namespace capsim
