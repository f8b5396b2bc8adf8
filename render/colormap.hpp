#pragma once
// Colour maps for scalar fields and the fixed colours of particle species.
#include "image.hpp"

namespace capsim::render {

enum class Colormap {
  Viridis,  // pressure: perceptually uniform, dark = low
  Plasma,   // speed
  Damage,   // broken-bond fraction: light grey (intact) -> yellow -> red -> dark red
};

// t in [0, 1] (clamped); NaN maps to the low end.
Rgb8 sample(Colormap map, double t);

// Colours of particles that are not coloured by the field.
namespace palette {
inline constexpr Rgb8 kBackground{255, 255, 255};
inline constexpr Rgb8 kText{20, 20, 20};
inline constexpr Rgb8 kFluid{70, 130, 215};
inline constexpr Rgb8 kShell{235, 150, 60};          // `type` view
inline constexpr Rgb8 kShellNeutral{185, 185, 185};  // other fields
inline constexpr Rgb8 kLowerPlate{125, 125, 135};
inline constexpr Rgb8 kUpperPlate{105, 105, 118};
}  // namespace palette

}  // namespace capsim::render
