#include "render_options.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "common/error.hpp"

namespace capsim::render {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.push_back("");
  return parts;
}

// A whole string as a finite double, or nullopt.
std::optional<double> to_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

View parse_view(const std::string& text) {
  if (text == "cutaway") return View::Cutaway;
  if (text == "top") return View::Top;
  if (text == "side") return View::Side;
  if (text == "iso") return View::Iso;
  throw Error("--view " + text + ": unknown view; expected cutaway, top, side or iso");
}

Field parse_field(const std::string& text) {
  if (text == "pressure") return Field::Pressure;
  if (text == "type") return Field::Type;
  if (text == "bonds") return Field::Bonds;
  if (text == "speed") return Field::Speed;
  throw Error("--color " + text + ": unknown colour field; expected pressure, type, bonds or speed");
}

const char* view_name(View v) {
  switch (v) {
    case View::Cutaway:
      return "cutaway";
    case View::Top:
      return "top";
    case View::Side:
      return "side";
    case View::Iso:
      return "iso";
  }
  return "?";
}

const char* field_name(Field f) {
  switch (f) {
    case Field::Pressure:
      return "pressure";
    case Field::Type:
      return "type";
    case Field::Bonds:
      return "bonds";
    case Field::Speed:
      return "speed";
  }
  return "?";
}

Field default_field(View v) {
  if (v == View::Cutaway) return Field::Pressure;
  if (v == View::Top) return Field::Bonds;
  return Field::Type;
}

Visibility default_visibility(View v) {
  if (v == View::Top) return {false, true, false};  // the plate and the fluid would hide the cracks
  return {};
}

Visibility parse_show(const std::string& text) {
  if (text == "all") return {};
  Visibility v{false, false, false};
  for (const std::string& part : split(text, ',')) {
    if (part == "fluid")
      v.fluid = true;
    else if (part == "shell")
      v.shell = true;
    else if (part == "plates")
      v.plates = true;
    else
      throw Error("--show " + text + ": expected 'all' or a comma list of fluid, shell, plates");
  }
  return v;
}

std::optional<ValueRange> parse_range(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::vector<std::string> parts = split(text, ':');
  const auto lo = parts.size() == 2 ? to_double(parts[0]) : std::nullopt;
  const auto hi = parts.size() == 2 ? to_double(parts[1]) : std::nullopt;
  if (!lo || !hi || !(*lo < *hi)) throw Error("--range " + text + ": expected 'auto' or MIN:MAX with MIN < MAX");
  return ValueRange{*lo, *hi};
}

ImageSize parse_size(const std::string& text) {
  const auto x = text.find('x');
  const auto w = x == std::string::npos ? std::nullopt : to_double(text.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : to_double(text.substr(x + 1));
  const auto whole = [](std::optional<double> v) { return v && *v == std::floor(*v) && *v >= 16 && *v <= 8192; };
  if (!whole(w) || !whole(h)) throw Error("--size " + text + ": expected WIDTHxHEIGHT, 16 to 8192 pixels each");
  return {int(*w), int(*h)};
}

Eigen::Vector3d parse_vec3(const std::string& flag, const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const auto c = parts.size() == 3 ? to_double(parts[i]) : std::nullopt;
    if (!c) throw Error(flag + " " + text + ": expected three numbers x,y,z");
    v[i] = *c;
  }
  return v;
}

double parse_displacement(const std::string& text) {
  const bool percent = !text.empty() && text.back() == '%';
  const auto v = to_double(percent ? text.substr(0, text.size() - 1) : text);
  if (!v || *v < 0) throw Error("--displacement " + text + ": expected a fraction of H0 (0.3) or a percentage (30%)");
  return percent ? *v / 100.0 : *v;
}

}  // namespace capsim::render
