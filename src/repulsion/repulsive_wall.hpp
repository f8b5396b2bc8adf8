#pragma once
// Analytic plate: the pair repulsion of Eq. 12 summed over one plate layer,
// smeared to a uniform areal density n_s = 1/dL^2 (the particle plate's).
// For a particle at distance d from the plane (d < sigma):
//   U(d) = 2 pi n_s * integral_d^sigma E(r) r dr                  [J]
//   F(d) = -dU/dd = 2 pi n_s d E(d)                   (pushes away from the plane)
// Several layers at spacing dL add one such term per layer.
#include <cmath>

#include "repulsion/repulsive_pair.hpp"

namespace capsim {

class RepulsiveWall {
 public:
  RepulsiveWall(double epsilon, double sigma, double a, double b, double areal_density)
      : pair_(epsilon, sigma, a, b), eps_(epsilon), ns_(areal_density), a_(a), b_(b) {}

  double cutoff() const { return pair_.cutoff(); }
  double force(double d) const { return 2.0 * M_PI * ns_ * d * pair_.energy(d); }
  double energy(double d) const {
    const double s = pair_.cutoff();
    if (d >= s) return 0.0;
    return 2.0 * M_PI * ns_ * eps_ * (primitive(s, a_, s) - primitive(d, a_, s) - primitive(s, b_, s) + primitive(d, b_, s));
  }
  // d(-F)/dd: stiffness for the timestep limit.
  double stiffness(double d) const {
    if (d >= pair_.cutoff()) return 0.0;
    return std::abs(2.0 * M_PI * ns_ * (pair_.energy(d) - d * pair_.force(d)));
  }

 private:
  // Antiderivative of sigma^p r^(1-p).
  static double primitive(double r, double p, double sigma) {
    if (std::abs(p - 2.0) < 1e-12) return sigma * sigma * std::log(r);
    return std::pow(sigma, p) * std::pow(r, 2.0 - p) / (2.0 - p);
  }
  RepulsivePair pair_;
  double eps_, ns_, a_, b_;
};

}  // namespace capsim
