#include "neighbor/neighbor_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "particles/block_loops.hpp"

namespace capsim {

void NeighborLists::configure(const NeighborPlan& plan, const ParticleSystem& p, int threads) {
  plan_ = plan;
  threads_ = threads;
  ff_ = PairList{};
  fs_ = PairList{};
  sp_ = PairList{};
  ff_.enabled = plan.fluid_fluid && p.fluid.size() > 0;
  fs_.enabled = plan.fluid_solid && p.fluid.size() > 0;
  sp_.enabled = plan.shell_plate && p.lower_plate.size() + p.upper_plate.size() > 0;
  ff_.owners = fs_.owners = p.fluid;
  sp_.owners = p.shell;
  scratch_.resize(static_cast<std::size_t>(threads));
}

// The grid spans the active particles' bounding box, not the whole domain:
// its cost then follows the particle count, not the (mostly empty) domain.
void NeighborLists::configure_grid(const ParticleSystem& p) {
  const double cutoff = std::max({plan_.cutoff_ff, plan_.cutoff_fs, plan_.cutoff_sp}) + plan_.skin;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(min : lo[:3]) reduction(max : hi[:3])
  for (std::int64_t i = 0; i < n; ++i) {
    if (!p.active[i]) continue;
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p.position[i][d]);
      hi[d] = std::max(hi[d], p.position[i][d]);
    }
  }
  Vec3 box_lo, box_hi;
  for (int d = 0; d < 3; ++d) {
    box_lo[d] = std::max(plan_.domain_lo[d], lo[d] - cutoff);
    box_hi[d] = std::min(plan_.domain_hi[d], hi[d] + cutoff);
    if (!(box_hi[d] > box_lo[d])) {  // no active particle: any small box will do
      box_lo[d] = plan_.domain_lo[d];
      box_hi[d] = plan_.domain_lo[d] + cutoff;
    }
  }
  grid_.configure(box_lo, box_hi, cutoff);
}

void NeighborLists::build(const ParticleSystem& p) {
  configure_grid(p);
  grid_.fill(p);
  auto sq = [&](double c) { return (c + plan_.skin) * (c + plan_.skin); };
  const IndexRange solids{p.shell.begin, p.upper_plate.end};
  const IndexRange plates{p.lower_plate.begin, p.upper_plate.end};
  Sweep fluid;
  if (ff_.enabled) fluid.lists[0] = &ff_;
  if (fs_.enabled) fluid.lists[1] = &fs_;
  fluid.candidates = {p.fluid, solids};
  fluid.cutoff_sq = {sq(plan_.cutoff_ff), sq(plan_.cutoff_fs)};
  fluid.half = {true, false};
  if (ff_.enabled || fs_.enabled) sweep(p, fluid);
  if (sp_.enabled) {
    Sweep shell;
    shell.lists[0] = &sp_;
    shell.candidates[0] = plates;
    shell.cutoff_sq[0] = sq(plan_.cutoff_sp);
    // Only shell particles near a plate can have plate neighbours: the plates
    // are flat, so the rest of the shell skips the cell sweep.
    double lower_top = -1e300, upper_bottom = 1e300;
    for (auto i = p.lower_plate.begin; i < p.lower_plate.end; ++i) lower_top = std::max(lower_top, p.position[i].z());
    for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i)
      upper_bottom = std::min(upper_bottom, p.position[i].z());
    const double reach = plan_.cutoff_sp + plan_.skin;
    shell.no_candidates_z_lo = lower_top + reach;
    shell.no_candidates_z_hi = upper_bottom - reach;
    sweep(p, shell);
  }
  reference_ = p.position;
  ++builds_;
}

bool NeighborLists::needs_rebuild(const ParticleSystem& p) const {
  return needs_rebuild(p, {p.fluid, p.shell, p.lower_plate, p.upper_plate});
}

bool NeighborLists::needs_rebuild(const ParticleSystem& p, std::initializer_list<IndexRange> blocks) const {
  const double limit_sq = rebuild_limit_sq();
  int moved = 0;
  // Raw arrays captured by value: through p, GCC reloads the pointers in every iteration.
  const Vec3 *const x = p.position.data(), *const x_ref = reference_.data();
  const std::uint8_t* const active = p.active.data();
#pragma omp parallel num_threads(threads_) reduction(| : moved)
  for_each_in_blocks(blocks, [=, &moved](std::uint32_t i) {
    if (active[i] && (x[i] - x_ref[i]).squaredNorm() > limit_sq) moved = 1;
  });
  return moved != 0;
}

// Each thread sweeps a contiguous block of owners into its own scratch rows;
// the blocks are then concatenated in thread order, so rows come out in owner
// order whatever the thread count.
void NeighborLists::sweep(const ParticleSystem& p, const Sweep& s) {
  const IndexRange owners = (s.lists[0] ? s.lists[0] : s.lists[1])->owners;
  const auto n_owners = static_cast<std::int64_t>(owners.size());
  for (PairList* list : s.lists)
    if (list) list->offset.assign(owners.size() + 1, 0);
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::int64_t k0 = n_owners * t / nt, k1 = n_owners * (t + 1) / nt;
    auto& local = scratch_[static_cast<std::size_t>(t)];
    for (auto& v : local) v.clear();
    // Everything the candidate loop reads, as locals: through references GCC reloads each
    // field after every push_back.
    const Vec3* const x = p.position.data();
    const std::uint8_t* const active = p.active.data();
    const std::uint32_t *const start = grid_.starts(), *const sorted = grid_.particles();
    const std::array<int, 3> dims = grid_.dims();
    const double z_lo = s.no_candidates_z_lo, z_hi = s.no_candidates_z_hi;
    struct Target {
      bool on, half;
      std::uint32_t begin, end;  // candidate range
      double cutoff_sq;          // m^2
      std::uint32_t* count;      // the list's offset array, row counts for now
    };
    Target target[2];
    for (int l = 0; l < 2; ++l) {
      const PairList* list = s.lists[l];
      target[l] = {list != nullptr,     s.half[l],      s.candidates[l].begin,
                   s.candidates[l].end, s.cutoff_sq[l], list ? s.lists[l]->offset.data() : nullptr};
    }
    for (std::int64_t k = k0; k < k1; ++k) {
      const std::uint32_t i = owners.begin + static_cast<std::uint32_t>(k);
      if (!active[i]) continue;
      const Vec3 xi = x[i];
      if (xi.z() > z_lo && xi.z() < z_hi) continue;
      const auto c = grid_.cell_of(xi);
      // The three cells along x of each (y, z) row are contiguous in the grid.
      const int x0 = std::max(0, c[0] - 1), x1 = std::min(dims[0] - 1, c[0] + 1);
      for (int z = std::max(0, c[2] - 1); z <= std::min(dims[2] - 1, c[2] + 1); ++z)
        for (int y = std::max(0, c[1] - 1); y <= std::min(dims[1] - 1, c[1] + 1); ++y) {
          const int row = (z * dims[1] + y) * dims[0];
          const std::uint32_t q_end = start[row + x1 + 1];
          for (std::uint32_t q = start[row + x0]; q < q_end; ++q) {
            const std::uint32_t j = sorted[q];
            const double r_sq = (x[j] - xi).squaredNorm();
            for (int l = 0; l < 2; ++l) {
              const Target& g = target[l];
              if (!g.on || j < g.begin || j >= g.end || (g.half && j <= i)) continue;
              if (r_sq < g.cutoff_sq) {
                local[l].push_back(j);
                ++g.count[k + 1];
              }
            }
          }
        }
    }
  }
  for (int l = 0; l < 2; ++l) {
    PairList* list = s.lists[l];
    if (!list) continue;
    for (std::int64_t k = 0; k < n_owners; ++k) list->offset[k + 1] += list->offset[k];
    list->neighbor.resize(list->offset.back());
    std::size_t at = 0;
    for (const auto& local : scratch_) {
      // memcpy from an empty vector's null data() is undefined even for 0 bytes (UBSan).
      if (local[l].empty()) continue;
      std::memcpy(list->neighbor.data() + at, local[l].data(), local[l].size() * sizeof(std::uint32_t));
      at += local[l].size();
    }
  }
}

}  // namespace capsim
