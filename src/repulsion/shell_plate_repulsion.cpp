#include "repulsion/shell_plate_repulsion.hpp"

#include <algorithm>

namespace capsim {

void ShellPlateRepulsion::plan_neighbors(NeighborPlan& plan) const {
  plan.shell_plate = true;
  plan.cutoff_sp = std::max(plan.cutoff_sp, law_.cutoff());
}

void ShellPlateRepulsion::add_forces(const ForceContext& ctx, ForceAccumulator& acc, TermReport&) {
  const ParticleSystem& p = ctx.particles;
  const PairList& sp = ctx.neighbors.shell_plate();
  if (!sp.enabled || !law_.active()) return;
  add_pair_forces(p, sp, p.shell, RepulsionPair{law_}, acc);
}

}  // namespace capsim
