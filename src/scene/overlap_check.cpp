#include "scene/overlap_check.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "neighbor/cell_grid.hpp"

namespace capsim {
namespace {

std::string describe(const ParticleSystem& p, std::uint32_t i) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s particle %u at (%.4g, %.4g, %.4g) m", kind_name(p.kind[i]), i, p.position[i].x(),
                p.position[i].y(), p.position[i].z());
  return buf;
}

}  // namespace

void check_initial_separation(const ParticleSystem& p, double spacing) {
  if (p.size() < 2) return;
  const double d_min = kMinSeparationRatio * spacing;
  Vec3 lo = p.position[0], hi = p.position[0];
  for (const Vec3& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  CellGrid grid;
  grid.configure(lo - Vec3::Constant(d_min), hi + Vec3::Constant(d_min), d_min);
  grid.fill(p);
  const auto& dims = grid.dims();
  std::size_t pairs = 0;
  double closest = d_min;
  std::uint32_t a = 0, b = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const auto c = grid.cell_of(p.position[i]);
    for (int z = std::max(0, c[2] - 1); z <= std::min(dims[2] - 1, c[2] + 1); ++z)
      for (int y = std::max(0, c[1] - 1); y <= std::min(dims[1] - 1, c[1] + 1); ++y)
        for (int x = std::max(0, c[0] - 1); x <= std::min(dims[0] - 1, c[0] + 1); ++x) {
          const int cell = grid.index(x, y, z);
          for (std::uint32_t q = grid.start(cell); q < grid.start(cell + 1); ++q) {
            const std::uint32_t j = grid.particle(q);
            if (j <= i) continue;
            const double r = (p.position[i] - p.position[j]).norm();
            if (r >= d_min) continue;
            ++pairs;
            if (r < closest) {
              closest = r;
              a = i;
              b = j;
            }
          }
        }
  }
  if (pairs == 0) return;
  char tail[256];
  std::snprintf(tail, sizeof tail,
                " are %.4g m apart%s; expected every pair at least %.3g x lattice.spacing = %.4g m apart "
                "(%zu pairs are closer)",
                closest, closest == 0 ? " (coincident)" : "", kMinSeparationRatio, d_min, pairs);
  const bool plate_contact = p.shell.contains(a) && !p.shell.contains(b) && !p.fluid.contains(b);
  char hint[200] = "";
  if (plate_contact)
    std::snprintf(hint, sizeof hint,
                  ". The plates start sigma = repulsion.sigma_ratio x lattice.spacing from the "
                  "shell: repulsion.sigma_ratio must be at least %.3g",
                  kMinSeparationRatio);
  throw Error("scene: overlapping initial particles: " + describe(p, a) + " and " + describe(p, b) + tail + hint);
}

}  // namespace capsim
