#include "analysis/direction_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capsim {

int sphere_bin(const Vec3& d, const SphereBins& bins) {
  const double cos_t = std::clamp(d.z() / d.norm(), -1.0, 1.0);
  const int row = std::min(bins.cos_theta - 1, static_cast<int>((cos_t + 1.0) * 0.5 * bins.cos_theta));
  const double phi = std::atan2(d.y(), d.x()) + M_PI;  // [0, 2 pi]
  const int col = std::min(bins.azimuth - 1, static_cast<int>(phi / (2 * M_PI) * bins.azimuth));
  return row * bins.azimuth + col;
}

DirectionDistribution direction_distribution(const std::vector<Vec3>& directions, const SphereBins& bins) {
  DirectionDistribution out;
  out.bins = bins;
  out.counts.assign(bins.count(), 0);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& d : directions) {
    const double r = d.norm();
    if (!(r > 0)) continue;
    sum += d / r;
    ++out.counts[sphere_bin(d, bins)];
    ++out.samples;
  }
  if (out.samples == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.resultant_length = out.uniformity_index = out.entropy_index = nan;
    return out;
  }
  const double n = double(out.samples);
  out.resultant_length = sum.norm() / n;
  out.uniformity_index = 1.0 - out.resultant_length;
  if (sum.norm() > 0) out.mean_direction = sum / sum.norm();
  double h = 0;
  for (const auto c : out.counts)
    if (c > 0) h -= double(c) / n * std::log(double(c) / n);
  out.entropy_index = bins.count() > 1 ? h / std::log(double(bins.count())) : 0.0;
  return out;
}

}  // namespace capsim
