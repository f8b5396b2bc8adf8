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

// When and how bonds break in the step's force pass.
struct BondBreakRule {
  double ratio;       // 1, r_max / r0 (shell.break_ratio)
  std::int64_t step;  // recorded as the break step
  double time;        // s, recorded as the break time
};

// Breakage fused into the force pass: a bond longer than ratio * r0 at the
// current positions breaks now and exerts no force; the others add their
// forces as above. Same result as BondNetwork::break_overstretched followed by
// add_bond_forces, in one sweep over the bonds. Returns the number that broke.
std::size_t break_and_add_bond_forces(const ForceContext& ctx, BondNetwork& bonds, const BondBreakRule& rule,
                                      const HarmonicBond& bond, ForceAccumulator& acc);

}  // namespace capsim
