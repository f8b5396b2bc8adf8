#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace capsim {

void CellGrid::configure(const Vec3& lo, const Vec3& hi, double min_cell_size) {
  lo_ = lo;
  for (int d = 0; d < 3; ++d) {
    const double extent = hi[d] - lo[d];
    dims_[d] = std::max(1, static_cast<int>(std::floor(extent / min_cell_size)));
    inv_size_[d] = dims_[d] / extent;
  }
  const double cells = double(dims_[0]) * dims_[1] * dims_[2];
  if (cells > 2e8)
    throw Error("neighbour grid: domain too large for the cell size (" + std::to_string(cells) + " cells)");
  start_.resize(static_cast<std::size_t>(cells) + 1);  // fill() zeroes it
}

std::array<int, 3> CellGrid::cell_of(const Vec3& x) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>(std::floor((x[d] - lo_[d]) * inv_size_[d])), 0, dims_[d] - 1);
  return c;
}

void CellGrid::fill(const ParticleSystem& p) {
  const std::size_t n = p.size();
  cell_id_.resize(n);
  std::fill(start_.begin(), start_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    if (!p.active[i]) continue;
    const auto c = cell_of(p.position[i]);
    cell_id_[i] = static_cast<std::uint32_t>(index(c[0], c[1], c[2]));
    ++start_[cell_id_[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_.resize(start_.back());
  cursor_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (p.active[i]) sorted_[cursor_[cell_id_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace capsim
