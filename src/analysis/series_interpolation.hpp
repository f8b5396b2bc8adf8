#pragma once
// Linear interpolation in a sampled series (x increasing), held at the end
// values outside the sampled range: used to read the displacement at the
// time a bond broke from the observable rows.
#include <algorithm>
#include <vector>

namespace capsim {

inline double interpolate_series(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto k = std::size_t(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

}  // namespace capsim
