#pragma once
// Where a crack lies on the capsule. Each broken bond is placed at its
// midpoint in the reference configuration (the as-built lattice of the first
// frame, t = 0) about the capsule centre (the reference shell centroid).
// Reference rather than final positions: at the end of a run the shell is
// flattened and its fragments have moved, so final positions would put most
// cracks near the equatorial plane; the reference places a crack on the
// undeformed capsule, where "pole" and "equator" mean what they say.
#include <vector>

#include "analysis/crack_clusters.hpp"
#include "common/vec3.hpp"

namespace capsim {

struct CrackGeometry {
  double polar = 0;            // rad, polar angle of the midpoints' centroid from +z
  double azimuth = 0;          // rad, azimuth of that centroid
  double polar_min = 0;        // rad, smallest polar angle of a midpoint
  double polar_max = 0;        // rad, largest
  double azimuth_extent = 0;   // rad, shortest arc holding every midpoint's azimuth
  double centroid_offset = 0;  // -, |centroid| / mean |midpoint|: near 1 for a compact crack, near 0 for a ring
  const char* band = "";       // latitude_band(polar)
};

CrackGeometry crack_geometry(const std::vector<std::uint32_t>& bonds, const BondBreaks& record,
                             const std::vector<Vec3>& reference, const Vec3& centre);

}  // namespace capsim
