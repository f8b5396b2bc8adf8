#pragma once
// Eq. 12 repulsion between shell particles and plate particles (see
// repulsion/repulsive_pair.hpp for the energy, force and sign convention).
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "repulsion/repulsive_pair.hpp"

namespace capsim {

void add_shell_plate_repulsion(const ForceContext& ctx, const RepulsivePair& repulsion, ForceAccumulator& acc);

}  // namespace capsim
