#include "neighbor/neighbor_lists.hpp"

#include <algorithm>

namespace capsim {

void NeighborLists::configure(const NeighborPlan& plan, const ParticleSystem& p) {
  plan_ = plan;
  const double cutoff = std::max({plan.cutoff_ff, plan.cutoff_fs, plan.cutoff_sp}) + plan.skin;
  grid_.configure(plan.domain_lo, plan.domain_hi, cutoff);
  ff_ = PairList{};
  fs_ = PairList{};
  sp_ = PairList{};
  ff_.enabled = plan.fluid_fluid && p.fluid.size() > 0;
  fs_.enabled = plan.fluid_solid && p.fluid.size() > 0;
  sp_.enabled = plan.shell_plate && p.lower_plate.size() + p.upper_plate.size() > 0;
  ff_.owners = fs_.owners = p.fluid;
  sp_.owners = p.shell;
}

void NeighborLists::build(const ParticleSystem& p) {
  grid_.fill(p);
  const IndexRange solids{p.shell.begin, p.upper_plate.end};
  const IndexRange plates{p.lower_plate.begin, p.upper_plate.end};
  if (ff_.enabled) build_list(p, ff_, p.fluid, plan_.cutoff_ff + plan_.skin, true);
  if (fs_.enabled) build_list(p, fs_, solids, plan_.cutoff_fs + plan_.skin, false);
  if (sp_.enabled) build_list(p, sp_, plates, plan_.cutoff_sp + plan_.skin, false);
  reference_ = p.position;
  ++builds_;
}

bool NeighborLists::needs_rebuild(const ParticleSystem& p) const {
  const double limit_sq = 0.25 * plan_.skin * plan_.skin;
  const auto n = static_cast<std::int64_t>(p.size());
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
  for (std::int64_t i = 0; i < n; ++i)
    if (p.active[i] && (p.position[i] - reference_[i]).squaredNorm() > limit_sq) moved = 1;
  return moved != 0;
}

// Two passes (count, then fill) so that rows are written in parallel without
// locks and come out in the same order for any thread count.
void NeighborLists::build_list(const ParticleSystem& p, PairList& list, IndexRange candidates, double cutoff,
                               bool half) {
  const double rc_sq = cutoff * cutoff;
  const auto& dims = grid_.dims();
  const IndexRange owners = list.owners;
  list.offset.assign(owners.size() + 1, 0);

  auto visit = [&](std::uint32_t i, auto&& emit) {
    if (!p.active[i]) return;
    const Vec3& xi = p.position[i];
    const auto c = grid_.cell_of(xi);
    for (int z = std::max(0, c[2] - 1); z <= std::min(dims[2] - 1, c[2] + 1); ++z)
      for (int y = std::max(0, c[1] - 1); y <= std::min(dims[1] - 1, c[1] + 1); ++y)
        for (int x = std::max(0, c[0] - 1); x <= std::min(dims[0] - 1, c[0] + 1); ++x) {
          const int cell = grid_.index(x, y, z);
          for (std::uint32_t k = grid_.start(cell); k < grid_.start(cell + 1); ++k) {
            const std::uint32_t j = grid_.particle(k);
            if (!candidates.contains(j) || (half && j <= i)) continue;
            if ((p.position[j] - xi).squaredNorm() < rc_sq) emit(j);
          }
        }
  };

  const auto n_owners = static_cast<std::int64_t>(owners.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n_owners; ++k) {
    std::uint32_t count = 0;
    visit(owners.begin + static_cast<std::uint32_t>(k), [&](std::uint32_t) { ++count; });
    list.offset[k + 1] = count;
  }
  for (std::int64_t k = 0; k < n_owners; ++k) list.offset[k + 1] += list.offset[k];
  list.neighbor.resize(list.offset.back());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n_owners; ++k) {
    std::uint32_t at = list.offset[k];
    visit(owners.begin + static_cast<std::uint32_t>(k), [&](std::uint32_t j) { list.neighbor[at++] = j; });
  }
}

}  // namespace capsim
