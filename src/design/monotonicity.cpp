#include "design/monotonicity.hpp"

#include <algorithm>

namespace capsim::design {

MonotonicityCheck check_monotone(std::vector<MonotonePoint> points, int expected_direction) {
  MonotonicityCheck c;
  c.expected_direction = expected_direction;
  c.points = int(points.size());
  std::sort(points.begin(), points.end(), [](const MonotonePoint& a, const MonotonePoint& b) { return a.x < b.x; });
  if (points.size() < 2) return c;
  const double span = points.back().y - points.front().y;
  c.observed_direction = span > 0 ? 1 : (span < 0 ? -1 : 0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    const MonotonePoint &lo = points[k - 1], &hi = points[k];
    const double drop = (lo.y - hi.y) * expected_direction;
    if (drop > lo.uncertainty + hi.uncertainty) c.violations.push_back({lo.run, hi.run, drop});
  }
  return c;
}

}  // namespace capsim::design
