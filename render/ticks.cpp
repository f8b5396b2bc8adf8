#include "ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace capsim::render {

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  const double span = hi - lo;
  if (!(span > 0) || target < 1) return t;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0, 10.0}) {  // the finest step giving at most `target` intervals
    t.step = f * mag;
    if (span / t.step <= target + 1e-9) break;
  }
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (double v = first; v <= hi + 1e-9 * t.step; v += t.step)
    t.values.push_back(std::abs(v) < 1e-12 * t.step ? 0.0 : v);
  return t;
}

std::string tick_label(double value, double step) {
  char buf[48];
  const double big = std::max(std::abs(value), step);
  if (big >= 1e5 || step < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.3g", std::abs(value));
  } else {
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(value));
  }
  const bool negative = value < 0 && std::string(buf).find_first_not_of("0.") != std::string::npos;
  return (negative ? "\u2212" : "") + std::string(buf);
}

}  // namespace capsim::render
