#pragma once
// The design's monotonicity assumption, checked on the runs it made: the
// response (breaking force, rupture displacement) rises with the free
// parameter. Neighbouring runs (sorted by the parameter) that fall by more
// than their combined uncertainty (run-to-run noise plus row resolution)
// are violations; the search is not told, the report says so.
#include <vector>

namespace capsim::design {

struct MonotonePoint {
  double x;            // the free parameter (any monotone coordinate)
  double y;            // the measured response
  double uncertainty;  // absolute, same unit as y
  int run;             // run index, for the report
};

struct Violation {
  int lower_run, upper_run;  // the lower-x run has the larger response
  double drop;               // y(lower) - y(upper) * direction, > the combined uncertainty
};

struct MonotonicityCheck {
  int points = 0;
  int expected_direction = 1;  // +1 rising, -1 falling
  int observed_direction = 0;  // sign of y(last) - y(first); 0 with fewer than two points
  std::vector<Violation> violations;
  bool holds() const { return violations.empty() && observed_direction * expected_direction >= 0; }
};

MonotonicityCheck check_monotone(std::vector<MonotonePoint> points, int expected_direction);

}  // namespace capsim::design
