#pragma once
// A straight line through log(response) against the search coordinate
// (log E, log kb or log(r_max - 1)): a power law. Its slope is the
// sensitivity of the response to the parameter over the runs; the largest
// residual is how far single runs stray from it, which bounds how closely
// a target can be met and a parameter recovered. Over a wide range the
// residuals include the response's curvature, so they are an upper estimate
// of the run-to-run scatter.
#include <vector>

namespace capsim::design {

struct PowerLawFit {
  int points = 0;
  double slope = 0;         // d log(response) / d coordinate
  double max_residual = 0;  // largest |log(response) - fit|, NaN with fewer than three points
};

// Least squares over (x, y) with y > 0; points with y <= 0 are skipped.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace capsim::design
