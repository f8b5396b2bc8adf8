#pragma once
// Integral of a 3D kernel over space (radial midpoint rule over [0, h]); 1 when normalised.
#include <cmath>

namespace capsim::test {

template <typename Kernel>
double kernel_integral(const Kernel& w, double h, int n = 20000) {
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * h / n;
    sum += 4 * M_PI * r * r * w.value(r) * h / n;
  }
  return sum;
}

}  // namespace capsim::test
