#pragma once
// Analytic plates: every fluid and shell particle feels the wall law
// (repulsion/repulsive_wall.hpp) from each plate layer within sigma.
// Returns the z force the particles exert on each plate (N, +z up).
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "repulsion/repulsive_wall.hpp"

namespace capsim {

struct WallLoads {
  double on_upper = 0;         // N, z force on the upper plate (positive = pushed up)
  double on_lower = 0;         // N, z force on the lower plate (negative = pushed down)
  double stiffness_upper = 0;  // N/m, summed contact stiffness on the upper plate
};

WallLoads add_wall_repulsion(const ForceContext& ctx, const RepulsiveWall& wall, int layers, double layer_spacing,
                             ForceAccumulator& acc);

}  // namespace capsim
