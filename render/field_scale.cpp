#include "field_scale.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace capsim::render {

FrameNeeds needs_for(Field f) {
  FrameNeeds n;
  n.pressure = f == Field::Pressure;
  n.velocity = f == Field::Speed;
  n.intact_bonds = f == Field::Bonds;
  return n;
}

bool coloured_by_field(Field f, Species s) {
  switch (f) {
    case Field::Pressure:
      return s == Species::Fluid;
    case Field::Bonds:
      return s == Species::Shell;
    case Field::Speed:
      return s == Species::Fluid || s == Species::Shell;
    case Field::Type:
      return false;
  }
  return false;
}

double field_value(const Frame& frame, Field f, std::size_t i) {
  switch (f) {
    case Field::Pressure:
      return frame.pressure[i];
    case Field::Bonds:
      return frame.broken_fraction[i];
    case Field::Speed:
      return frame.speed[i];
    case Field::Type:
      return 0.0;
  }
  return 0.0;
}

std::optional<ValueRange> percentile_range(const Frame& frame, Field f) {
  std::vector<double> v;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame.active[i] && coloured_by_field(f, frame.kind(i))) v.push_back(field_value(frame, f, i));
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t last = v.size() - 1;
  return ValueRange{v[last / 100], v[last - last / 100]};
}

ValueRange merge(const std::optional<ValueRange>& a, const std::optional<ValueRange>& b) {
  if (!a) return b.value_or(ValueRange{0, 0});
  if (!b) return *a;
  return {std::min(a->lo, b->lo), std::max(a->hi, b->hi)};
}

FieldScale make_scale(Field f, const std::optional<ValueRange>& fixed, const std::optional<ValueRange>& automatic) {
  FieldScale s;
  s.field = f;
  if (f == Field::Pressure) {
    s.map = Colormap::Viridis;
    s.title = "pressure (Pa)";
  } else if (f == Field::Speed) {
    s.map = Colormap::Plasma;
    s.title = "speed (m/s)";
  } else if (f == Field::Bonds) {
    s.map = Colormap::Damage;
    s.title = "broken bonds";
  }
  s.has_values = fixed || automatic || f == Field::Bonds;
  if (fixed) {
    s.range = *fixed;
  } else if (f == Field::Bonds) {
    s.range = {0, 1};  // a fraction: the same scale for every run
  } else {
    s.range = automatic.value_or(ValueRange{0, 0});
    if (!(s.range.hi > s.range.lo)) {  // a uniform field (e.g. frame 0): widen the bar around its value
      const double pad = std::max(1.0, std::abs(s.range.lo) * 0.05) * (f == Field::Speed ? 1e-3 : 1.0);
      s.range = {s.range.lo - pad, s.range.hi + pad};
    }
  }
  return s;
}

}  // namespace capsim::render
