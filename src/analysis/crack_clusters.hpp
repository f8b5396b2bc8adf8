#pragma once
// Cracks from a run's broken-bond record, in the order the bonds broke.
//
// Connectivity: two broken bonds belong to one cluster when they share a
// particle (a crack through the shell cuts every bond that crosses it, and
// on the simple-cubic lattice with next-nearest bonds those bonds share
// particles all along the crack). A cluster becomes a crack when its broken
// bonds reach CrackRule::min_bonds(); smaller clusters are noise.
//
// Origins: the bonds are replayed step by step. A cluster that reaches the
// minimum size while it holds no crack is a new crack. When clusters join,
// the crack they hold keeps its id (the older id when two cracks join; the
// younger one is marked merged_into). Every broken bond belongs to the crack
// its cluster held when the bond broke (or, for bonds that broke in a cluster
// still below the minimum, the crack that cluster first became or joined);
// bonds of clusters that never reached the minimum belong to no crack.
// So cracks that opened in separate places and later met still count as
// separate cracks: the number of cracks is the number of places where the
// shell started to fail, which is what "a single gash" and "several places
// at once" distinguish.
#include <cstdint>
#include <vector>

namespace capsim {

// The break record of every bond of a run (docs/file-format.md /connectivity).
struct BondBreaks {
  std::vector<std::uint32_t> i, j;  // particle indices of each bond
  std::vector<std::int64_t> step;   // break step, -1 intact
  std::vector<double> time;         // s, -1 intact
  std::size_t size() const { return i.size(); }
};

struct CrackRule {
  double min_area = 0;            // m^2, a cluster is a crack from this fracture area on
  double area_per_bond = 0;       // m^2 of fracture surface one broken bond stands for
  std::size_t min_bonds() const;  // ceil(min_area / area_per_bond), at least 1
};

struct Crack {
  int id = 0;
  std::vector<std::uint32_t> bonds;  // bond indices that belong to this crack
  std::int64_t open_step = -1;       // its first broken bond
  double open_time = -1;             // s
  std::int64_t born_step = -1;       // when its cluster reached the minimum size
  double born_time = -1;             // s
  int merged_into = -1;              // id of the crack it joined, -1 if it never did
  std::int64_t merged_step = -1;
  double merged_time = -1;  // s
};

struct CrackSet {
  std::vector<Crack> cracks;             // in order of birth
  std::vector<std::int32_t> bond_crack;  // per bond: crack id, -1 intact or in no crack
  std::size_t broken = 0;                // broken bonds
  std::size_t regions_final = 0;         // connected clusters at the end with >= min_bonds
};

// n_particles bounds the particle indices of the record.
CrackSet find_cracks(const BondBreaks& record, std::size_t n_particles, const CrackRule& rule);

}  // namespace capsim
