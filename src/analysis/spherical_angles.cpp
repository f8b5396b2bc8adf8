#include "analysis/spherical_angles.hpp"

#include <algorithm>
#include <cmath>

namespace capsim {
namespace {
constexpr double kPoleBand = M_PI / 6, kEquatorBand = M_PI / 3;  // rad, 30 and 60 deg from the nearer pole
}

double polar_angle(const Vec3& d) {
  const double r = d.norm();
  return r > 0 ? std::acos(std::clamp(d.z() / r, -1.0, 1.0)) : 0.0;
}

double azimuth(const Vec3& d) { return std::atan2(d.y(), d.x()); }

double azimuthal_extent(std::vector<double> a) {
  if (a.size() < 2) return 0.0;
  std::sort(a.begin(), a.end());
  double largest_gap = a.front() + 2 * M_PI - a.back();  // the gap across the -pi/pi cut
  for (std::size_t k = 1; k < a.size(); ++k) largest_gap = std::max(largest_gap, a[k] - a[k - 1]);
  return 2 * M_PI - largest_gap;
}

const char* latitude_band(double polar) {
  const double from_pole = std::min(polar, M_PI - polar);
  if (from_pole < kPoleBand) return "pole";
  if (from_pole > kEquatorBand) return "equator";
  return "mid-latitude";
}

}  // namespace capsim
