#pragma once
// The 2-D parts of an image, drawn after the 3-D scene: the title line at the
// top, and on the right the colour bar (ticks in the field's unit) or, for
// `type`, a legend of the species shown. The layout decides where the scene goes.
#include <string>

#include "field_scale.hpp"
#include "image.hpp"
#include "render_options.hpp"
#include "text.hpp"

namespace capsim::render {

struct Layout {
  Rect scene, title, panel;
  int font_px = 12;
};

Layout make_layout(Font& font, int width, int height, const std::string& title, const FieldScale& scale,
                   const Visibility& show);
void draw_overlay(Image& img, Font& font, const Layout& layout, const std::string& title, const FieldScale& scale,
                  const Visibility& show);

}  // namespace capsim::render
