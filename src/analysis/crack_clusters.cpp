#include "analysis/crack_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "common/error.hpp"

namespace capsim {
namespace {

// Union-find over particles; each root carries its cluster's broken-bond
// count, the crack it holds (-1 none) and its bonds not yet given a crack.
class Clusters {
 public:
  explicit Clusters(std::size_t n) : parent_(n), bonds_(n, 0), crack_(n, -1), pending_(n) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t find(std::uint32_t a) {
    std::uint32_t root = a;
    while (parent_[root] != root) root = parent_[root];
    while (parent_[a] != root) a = std::exchange(parent_[a], root);
    return root;
  }
  // Joins the clusters of a and b; returns the root. `joined` receives the
  // crack id that stops being a root's crack when two cracks meet (-1 none).
  std::uint32_t unite(std::uint32_t a, std::uint32_t b, int& joined) {
    a = find(a), b = find(b);
    joined = -1;
    if (a == b) return a;
    if (pending_[a].size() < pending_[b].size()) std::swap(a, b);  // keep the longer pending list in place
    parent_[b] = a;
    bonds_[a] += bonds_[b];
    pending_[a].insert(pending_[a].end(), pending_[b].begin(), pending_[b].end());
    pending_[b].clear();
    const int ca = crack_[a], cb = crack_[b];
    if (ca >= 0 && cb >= 0) {
      crack_[a] = std::min(ca, cb);
      joined = std::max(ca, cb);
    } else {
      crack_[a] = std::max(ca, cb);
    }
    return a;
  }
  std::size_t& bonds(std::uint32_t root) { return bonds_[root]; }
  int& crack(std::uint32_t root) { return crack_[root]; }
  std::vector<std::uint32_t>& pending(std::uint32_t root) { return pending_[root]; }
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::size_t> bonds_;
  std::vector<int> crack_;
  std::vector<std::vector<std::uint32_t>> pending_;
};

std::vector<std::uint32_t> broken_in_break_order(const BondBreaks& r) {
  std::vector<std::uint32_t> order;
  for (std::size_t b = 0; b < r.size(); ++b)
    if (r.step[b] >= 0) order.push_back(std::uint32_t(b));
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return r.step[a] < r.step[b]; });
  return order;
}

void check_record(const BondBreaks& r, std::size_t n_particles) {
  if (r.j.size() != r.size() || r.step.size() != r.size() || r.time.size() != r.size())
    throw Error("bond break record: bond, step and time arrays differ in length");
  for (std::size_t b = 0; b < r.size(); ++b)
    if (r.i[b] >= n_particles || r.j[b] >= n_particles)
      throw Error("bond break record: bond " + std::to_string(b) + " names a particle beyond the " +
                  std::to_string(n_particles) + " of the run");
}

}  // namespace

std::size_t CrackRule::min_bonds() const {
  if (!(area_per_bond > 0) || !(min_area >= 0)) throw Error("crack rule: area per bond must be > 0, minimum area >= 0");
  // The small tolerance keeps an exact multiple (e.g. 10 bonds of 0.1 um^2 for 1 um^2) at that multiple.
  return std::max<std::size_t>(1, std::size_t(std::ceil(min_area / area_per_bond * (1 - 1e-12))));
}

CrackSet find_cracks(const BondBreaks& record, std::size_t n_particles, const CrackRule& rule) {
  check_record(record, n_particles);
  const std::size_t min_bonds = rule.min_bonds();
  CrackSet out;
  out.bond_crack.assign(record.size(), -1);
  Clusters cl(n_particles);
  const std::vector<std::uint32_t> order = broken_in_break_order(record);
  out.broken = order.size();
  std::vector<std::uint32_t> touched;
  for (std::size_t k = 0; k < order.size();) {
    const std::int64_t step = record.step[order[k]];
    const double time = record.time[order[k]];
    touched.clear();
    for (; k < order.size() && record.step[order[k]] == step; ++k) {
      const std::uint32_t b = order[k];
      int joined = -1;
      const std::uint32_t root = cl.unite(record.i[b], record.j[b], joined);
      if (joined >= 0) {
        out.cracks[joined].merged_into = cl.crack(root);
        out.cracks[joined].merged_step = step;
        out.cracks[joined].merged_time = time;
      }
      ++cl.bonds(root);
      cl.pending(root).push_back(b);
      touched.push_back(root);
    }
    // After the whole step: clusters that reached the minimum become cracks, and
    // the bonds of every cluster that holds a crack are given its id.
    for (const std::uint32_t t : touched) {
      const std::uint32_t root = cl.find(t);
      if (cl.crack(root) < 0 && cl.bonds(root) >= min_bonds) {
        Crack c;
        c.id = int(out.cracks.size());
        c.born_step = step;
        c.born_time = time;
        out.cracks.push_back(c);
        cl.crack(root) = c.id;
      }
      if (cl.crack(root) < 0) continue;
      Crack& c = out.cracks[cl.crack(root)];
      for (const std::uint32_t b : cl.pending(root)) {
        out.bond_crack[b] = c.id;
        c.bonds.push_back(b);
      }
      cl.pending(root).clear();
    }
  }
  for (Crack& c : out.cracks) {
    std::sort(c.bonds.begin(), c.bonds.end());
    for (const std::uint32_t b : c.bonds)
      if (c.open_step < 0 || record.step[b] < c.open_step) {
        c.open_step = record.step[b];
        c.open_time = record.time[b];
      }
  }
  for (std::uint32_t p = 0; p < cl.size(); ++p)
    if (cl.find(p) == p && cl.bonds(p) >= min_bonds) ++out.regions_final;
  return out;
}

}  // namespace capsim
