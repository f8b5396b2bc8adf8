#include "design/response_fit.hpp"

#include <cmath>

namespace capsim::design {

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> u, v;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(y[i] > 0)) continue;
    u.push_back(x[i]);
    v.push_back(std::log(y[i]));
  }
  PowerLawFit f;
  f.points = int(u.size());
  f.max_residual = NAN;
  if (f.points < 2) return f;
  double mu = 0, mv = 0;
  for (int i = 0; i < f.points; ++i) {
    mu += u[i] / f.points;
    mv += v[i] / f.points;
  }
  double suu = 0, suv = 0;
  for (int i = 0; i < f.points; ++i) {
    suu += (u[i] - mu) * (u[i] - mu);
    suv += (u[i] - mu) * (v[i] - mv);
  }
  if (!(suu > 0)) return f;
  f.slope = suv / suu;
  if (f.points < 3) return f;  // two points fit exactly: no residual to speak of
  f.max_residual = 0;
  for (int i = 0; i < f.points; ++i)
    f.max_residual = std::max(f.max_residual, std::abs(v[i] - (mv + f.slope * (u[i] - mu))));
  return f;
}

}  // namespace capsim::design
