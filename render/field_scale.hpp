#pragma once
// The colour field: which particles it colours, their values, and the value
// range the colour map spans (automatic or fixed, shared across a sequence).
#include <optional>
#include <string>

#include "colormap.hpp"
#include "render_options.hpp"
#include "run_frame.hpp"

namespace capsim::render {

struct FieldScale {
  Field field = Field::Type;
  ValueRange range;
  Colormap map = Colormap::Viridis;
  std::string title;       // colour-bar heading, e.g. "pressure (Pa)"
  bool has_values = true;  // false when no particle drawn carries the field (e.g. pressure, no fluid)
  bool has_bar() const { return field != Field::Type && has_values; }
};

FrameNeeds needs_for(Field f);
bool coloured_by_field(Field f, Species s);
double field_value(const Frame& frame, Field f, std::size_t i);  // for particles coloured_by_field

// The automatic range of one frame: 1st to 99th percentile of the active
// particles the field colours (a few SPH outliers at the plates would
// otherwise squeeze everything else into one colour). nullopt if none.
std::optional<ValueRange> percentile_range(const Frame& frame, Field f);
ValueRange merge(const std::optional<ValueRange>& a, const std::optional<ValueRange>& b_or_none);
// The scale to draw with: `fixed` if given, else `automatic` widened to a non-empty range.
FieldScale make_scale(Field f, const std::optional<ValueRange>& fixed, const std::optional<ValueRange>& automatic);

}  // namespace capsim::render
