#pragma once
// Uniform cell grid over the domain box, filled by a counting sort so that
// particles of one cell are contiguous and in index order (deterministic).
#include <array>
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"
#include "particles/particle_system.hpp"

namespace capsim {

class CellGrid {
 public:
  void configure(const Vec3& lo, const Vec3& hi, double min_cell_size);
  void fill(const ParticleSystem& p);

  std::array<int, 3> cell_of(const Vec3& x) const;
  int index(int cx, int cy, int cz) const { return (cz * dims_[1] + cy) * dims_[0] + cx; }
  const std::array<int, 3>& dims() const { return dims_; }
  // Particles of cell c: sorted_[start_[c] .. start_[c+1]).
  std::uint32_t start(int c) const { return start_[c]; }
  std::uint32_t particle(std::uint32_t k) const { return sorted_[k]; }
  // The same two arrays raw, for a sweep that keeps them in registers.
  const std::uint32_t* starts() const { return start_.data(); }
  const std::uint32_t* particles() const { return sorted_.data(); }

 private:
  Vec3 lo_ = Vec3::Zero();
  Vec3 inv_size_ = Vec3::Ones();
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_, sorted_, cell_id_, cursor_;  // kept between fills: no allocation
};

}  // namespace capsim
