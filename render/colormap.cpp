#include "colormap.hpp"

#include <algorithm>
#include <cmath>

namespace capsim::render {
namespace {

// Nine evenly spaced stops; linear interpolation between them.
constexpr Rgb8 kViridis[9] = {{68, 1, 84},    {71, 45, 123}, {59, 82, 139},  {44, 114, 142}, {33, 145, 140},
                              {40, 174, 128}, {94, 201, 98}, {173, 220, 48}, {253, 231, 37}};
constexpr Rgb8 kPlasma[9] = {{13, 8, 135},   {76, 2, 161},   {126, 3, 168},  {169, 35, 149}, {204, 71, 120},
                             {229, 107, 93}, {248, 148, 65}, {253, 195, 40}, {240, 249, 33}};
constexpr Rgb8 kDamage[9] = {{200, 200, 200}, {232, 212, 140}, {250, 200, 70}, {250, 160, 40}, {240, 110, 30},
                             {220, 60, 30},   {190, 25, 30},   {150, 10, 25},  {100, 0, 20}};

const Rgb8* stops(Colormap map) {
  switch (map) {
    case Colormap::Viridis:
      return kViridis;
    case Colormap::Plasma:
      return kPlasma;
    case Colormap::Damage:
      return kDamage;
  }
  return kViridis;
}

std::uint8_t mix(std::uint8_t a, std::uint8_t b, double f) { return std::uint8_t(std::lround(a + (b - a) * f)); }

}  // namespace

Rgb8 sample(Colormap map, double t) {
  if (!(t > 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const Rgb8* s = stops(map);
  const double x = t * 8.0;
  const int i = std::min(int(x), 7);
  const double f = x - i;
  return {mix(s[i].r, s[i + 1].r, f), mix(s[i].g, s[i + 1].g, f), mix(s[i].b, s[i + 1].b, f)};
}

}  // namespace capsim::render
