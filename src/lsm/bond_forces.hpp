#pragma once
// Forces of the intact shell bonds (lsm/harmonic_bond.hpp gives the formula).
// One evaluation per bond, in parallel over contiguous blocks of the bond
// list, each thread adding to both ends in its own buffer (reduced in thread
// order, so a fixed thread count gives identical sums).
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "lsm/harmonic_bond.hpp"

namespace capsim {

void add_bond_forces(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc);

}  // namespace capsim
