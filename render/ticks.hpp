#pragma once
// Colour-bar ticks: round values ("nice numbers") inside a range, and their labels.
#include <string>
#include <vector>

namespace capsim::render {

struct Ticks {
  std::vector<double> values;  // ascending, inside [lo, hi]
  double step = 1;
};

// Multiples of 1, 2 or 5 x 10^k: the finest such step with at most `target` intervals in the range.
Ticks nice_ticks(double lo, double hi, int target);
// A label with as many decimals as the step needs; U+2212 for minus; exponent form beyond 1e5 / below 1e-3.
std::string tick_label(double value, double step);

}  // namespace capsim::render
