#pragma once
// Verlet lists with a skin, built from the cell grid, one list per
// interacting pair of kinds. Only the lists a scene needs are built:
//   fluid_fluid  (SPH)                 owners fluid,  j fluid with j > i (half list)
//   fluid_solid  (SPH virtual + Eq.12) owners fluid,  j shell or plate particle
//   shell_plate  (Eq. 12)              owners shell,  j plate particle
// One sweep of the 27 neighbouring cells per owner fills all of its lists.
// Rebuilt when some particle has moved more than half the skin.
#include <array>
#include <initializer_list>
#include <vector>

#include "neighbor/cell_grid.hpp"
#include "neighbor/pair_list.hpp"

namespace capsim {

struct NeighborPlan {
  bool fluid_fluid = false, fluid_solid = false, shell_plate = false;
  double cutoff_ff = 0, cutoff_fs = 0, cutoff_sp = 0;  // m, interaction cutoffs
  double skin = 0;                                     // m
  Vec3 domain_lo = Vec3::Zero(), domain_hi = Vec3::Zero();
};

class NeighborLists {
 public:
  // `threads`: the team of every pass over the lists' particles (the owners split among them).
  void configure(const NeighborPlan& plan, const ParticleSystem& p, int threads);
  void build(const ParticleSystem& p);
  bool needs_rebuild(const ParticleSystem& p) const;
  // The same test for the particles of `blocks` only (the others tested elsewhere, as the
  // drift pass of integrate/velocity_verlet.hpp does with rebuild_limit_sq()).
  bool needs_rebuild(const ParticleSystem& p, std::initializer_list<IndexRange> blocks) const;
  double rebuild_limit_sq() const { return 0.25 * plan_.skin * plan_.skin; }  // m^2, (skin / 2)^2

  const PairList& fluid_fluid() const { return ff_; }
  const PairList& fluid_solid() const { return fs_; }
  const PairList& shell_plate() const { return sp_; }
  long builds() const { return builds_; }
  // Positions at the last build (checkpoints), and the build count of a restored run.
  const std::vector<Vec3>& reference() const { return reference_; }
  void set_builds(long builds) { builds_ = builds; }

 private:
  // Up to two lists sharing one owner range and one cell sweep.
  struct Sweep {
    std::array<PairList*, 2> lists{nullptr, nullptr};
    std::array<IndexRange, 2> candidates{};
    std::array<double, 2> cutoff_sq{0, 0};
    std::array<bool, 2> half{false, false};
    // Owners with z strictly inside (z_lo, z_hi) have no candidate in range.
    double no_candidates_z_lo = 0, no_candidates_z_hi = 0;
  };
  void sweep(const ParticleSystem& p, const Sweep& s);
  void configure_grid(const ParticleSystem& p);

  NeighborPlan plan_;
  CellGrid grid_;
  PairList ff_, fs_, sp_;
  std::vector<Vec3> reference_;
  // Per-thread scratch kept between builds (no allocation once warm).
  std::vector<std::array<std::vector<std::uint32_t>, 2>> scratch_;
  long builds_ = 0;
  int threads_ = 1;
};

}  // namespace capsim
