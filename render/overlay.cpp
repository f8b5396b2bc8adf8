#include "overlay.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "colormap.hpp"
#include "sphere_list.hpp"
#include "ticks.hpp"

namespace capsim::render {
namespace {

struct LegendEntry {
  std::string label;
  Rgb8 colour;
};

std::vector<LegendEntry> legend(const Visibility& show, Field field) {
  std::vector<LegendEntry> e;
  if (show.fluid) e.push_back({"fluid", species_colour(Species::Fluid, field)});
  if (show.shell) e.push_back({"shell", species_colour(Species::Shell, field)});
  if (show.plates) e.push_back({"plates", species_colour(Species::LowerPlate, field)});
  return e;
}

// Spacing unit of the panel: a fraction of the font size.
int margin(int font_px) { return std::max(3, font_px * 2 / 3); }
int bar_width(int font_px) { return std::max(6, font_px); }

std::vector<std::pair<double, std::string>> tick_labels(const FieldScale& scale) {
  const Ticks t = nice_ticks(scale.range.lo, scale.range.hi, 5);
  std::vector<std::pair<double, std::string>> out;
  for (double v : t.values) out.emplace_back(v, tick_label(v, t.step));
  return out;
}

int panel_width(Font& font, const FieldScale& scale, const Visibility& show) {
  const int m = margin(font.pixel_size());
  int inner = 0;
  if (scale.has_bar()) {
    inner = font.width(scale.title);
    for (const auto& [v, label] : tick_labels(scale))
      inner = std::max(inner, bar_width(font.pixel_size()) + m + font.width(label));
  } else {
    for (const LegendEntry& e : legend(show, scale.field))
      inner = std::max(inner, font.pixel_size() + m / 2 + font.width(e.label));
  }
  return inner ? inner + 2 * m : 0;
}

// Fits one line into max_width by shrinking the font; returns the size used.
int fitting_size(Font& font, const std::string& text, int px, int max_width) {
  for (; px > 7; --px) {
    font.set_pixel_size(px);
    if (font.width(text) <= max_width) break;
  }
  font.set_pixel_size(px);
  return px;
}

void draw_title(Image& img, Font& font, const Layout& l, const std::string& title) {
  const int m = margin(l.font_px);
  fitting_size(font, title, l.font_px, l.title.w - 2 * m);
  font.draw(img, l.title.x + m, l.title.y + (l.title.h + font.ascent() - font.descent()) / 2, title, palette::kText);
  font.set_pixel_size(l.font_px);
}

void draw_colour_bar(Image& img, Font& font, const Layout& l, const FieldScale& scale) {
  const int m = margin(l.font_px), bw = bar_width(l.font_px);
  const int x = l.panel.x + m;
  font.draw(img, x, l.panel.y + m + font.ascent(), scale.title, palette::kText);
  const int top = l.panel.y + 2 * m + font.ascent() + font.descent() + l.font_px / 2;
  const int height = std::max(8, std::min(l.panel.h * 3 / 5, l.panel.y + l.panel.h - m - l.font_px / 2 - top));
  const int bottom = top + height - 1;
  for (int y = top; y <= bottom; ++y)
    fill_rect(img, {x, y, bw, 1}, sample(scale.map, double(bottom - y) / (height - 1)));
  stroke_rect(img, {x - 1, top - 1, bw + 2, height + 2}, palette::kText);
  for (const auto& [v, label] : tick_labels(scale)) {
    const int y = bottom - int(std::lround((v - scale.range.lo) / (scale.range.hi - scale.range.lo) * (height - 1)));
    fill_rect(img, {x + bw - bw / 3, y, bw / 3 + 2, 1}, palette::kText);
    font.draw(img, x + bw + m / 2 + 1, y + (font.ascent() - font.descent()) / 2, label, palette::kText);
  }
}

void draw_legend(Image& img, Font& font, const Layout& l, const Visibility& show, Field field) {
  const int m = margin(l.font_px), box = l.font_px;
  int y = l.panel.y + m;
  for (const LegendEntry& e : legend(show, field)) {
    fill_rect(img, {l.panel.x + m, y, box, box}, e.colour);
    stroke_rect(img, {l.panel.x + m, y, box, box}, palette::kText);
    font.draw(img, l.panel.x + m + box + m / 2, y + (box + font.ascent() - font.descent()) / 2, e.label,
              palette::kText);
    y += box + m;
  }
}

}  // namespace

Layout make_layout(Font& font, int width, int height, const std::string& title, const FieldScale& scale,
                   const Visibility& show) {
  Layout l;
  l.font_px = std::clamp(int(std::lround(std::min(width, height) * 0.024)), 9, 64);
  font.set_pixel_size(l.font_px);
  const int title_h = title.empty() ? 0 : l.font_px * 9 / 5;
  const int panel_w = std::min(panel_width(font, scale, show), width / 3);
  l.title = {0, 0, width, title_h};
  l.panel = {width - panel_w, title_h, panel_w, height - title_h};
  l.scene = {0, title_h, width - panel_w, height - title_h};
  return l;
}

void draw_overlay(Image& img, Font& font, const Layout& l, const std::string& title, const FieldScale& scale,
                  const Visibility& show) {
  font.set_pixel_size(l.font_px);
  if (!title.empty()) draw_title(img, font, l, title);
  if (l.panel.w == 0) return;
  if (scale.has_bar())
    draw_colour_bar(img, font, l, scale);
  else
    draw_legend(img, font, l, show, scale.field);
}

}  // namespace capsim::render
