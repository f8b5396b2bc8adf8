#pragma once
// Forces of the intact shell bonds (lsm/harmonic_bond.hpp gives the formula).
// Loops over compressed rows: each particle sums its own bonds, so there is
// no scatter and the result does not depend on the thread count.
#include "forces/force_accumulator.hpp"
#include "forces/force_context.hpp"
#include "lsm/harmonic_bond.hpp"

namespace capsim {

void add_bond_forces(const ForceContext& ctx, const HarmonicBond& bond, ForceAccumulator& acc);

}  // namespace capsim
