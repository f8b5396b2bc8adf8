#pragma once
// How a set of directions spreads over the sphere. The histogram's bins are
// equal in area: uniform in cos(theta) (Archimedes: a band's area is
// proportional to its height) times uniform in azimuth. Two indices in [0, 1]:
//   uniformity_index = 1 - R, R = |mean of the unit vectors| (the resultant
//     length): 0 when all directions coincide, 1 - (1 + cos a) / 2 for a
//     uniform cap of half-angle a (0.5 for a hemisphere), and 1 - O(n^-1/2)
//     for n isotropic directions (E[R^2] = 1/n). It measures one-sidedness:
//     two opposite jets also give R = 0.
//   entropy_index = H / ln(B), H = -sum p_k ln p_k over the B bins: 1 when
//     every bin holds the same count, 0 when one bin holds all; n isotropic
//     samples read below 1 by about (B - 1) / (2 n ln B).
// With no directions every index is NaN (undefined, not 0 or 1).
#include <cstdint>
#include <vector>

#include "common/vec3.hpp"

namespace capsim {

struct SphereBins {
  int cos_theta = 6;  // bins in cos(theta) over [-1, 1]
  int azimuth = 12;   // bins in azimuth over [-pi, pi)
  int count() const { return cos_theta * azimuth; }
};

struct DirectionDistribution {
  SphereBins bins;
  std::vector<std::int64_t> counts;  // [cos_theta][azimuth], row-major
  std::size_t samples = 0;
  Vec3 mean_direction = Vec3::Zero();  // unit vector of the resultant (zero when R = 0 or no sample)
  double resultant_length = 0;         // R in [0, 1]
  double uniformity_index = 0;         // 1 - R
  double entropy_index = 0;            // H / ln(B)
};

// Bin of a non-zero direction: row = cos(theta) bin, column = azimuth bin.
int sphere_bin(const Vec3& d, const SphereBins& bins);

// Zero vectors are skipped (they have no direction).
DirectionDistribution direction_distribution(const std::vector<Vec3>& directions, const SphereBins& bins);

}  // namespace capsim
