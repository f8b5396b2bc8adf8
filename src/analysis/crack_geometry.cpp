#include "analysis/crack_geometry.hpp"

#include <algorithm>

#include "analysis/spherical_angles.hpp"

namespace capsim {

CrackGeometry crack_geometry(const std::vector<std::uint32_t>& bonds, const BondBreaks& record,
                             const std::vector<Vec3>& reference, const Vec3& centre) {
  CrackGeometry g;
  if (bonds.empty()) return g;
  Vec3 sum = Vec3::Zero();
  double radius_sum = 0;
  std::vector<double> azimuths;
  g.polar_min = M_PI;
  for (const std::uint32_t b : bonds) {
    const Vec3 m = 0.5 * (reference[record.i[b]] + reference[record.j[b]]) - centre;
    sum += m;
    radius_sum += m.norm();
    const double polar = polar_angle(m);
    g.polar_min = std::min(g.polar_min, polar);
    g.polar_max = std::max(g.polar_max, polar);
    azimuths.push_back(azimuth(m));
  }
  const Vec3 c = sum / double(bonds.size());
  g.polar = polar_angle(c);
  g.azimuth = azimuth(c);
  g.azimuth_extent = azimuthal_extent(std::move(azimuths));
  g.centroid_offset = radius_sum > 0 ? c.norm() / (radius_sum / double(bonds.size())) : 0.0;
  g.band = latitude_band(g.polar);
  return g;
}

}  // namespace capsim
