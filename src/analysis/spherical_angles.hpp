#pragma once
// Angles of a direction about the compression axis (z, from the lower to the
// upper plate), in radians: the polar angle from +z in [0, pi], the azimuth
// in (-pi, pi], and the azimuthal extent of a set of azimuths (the shortest
// arc that holds them all, so a set across the -pi/pi cut is one short arc).
#include <vector>

#include "common/vec3.hpp"

namespace capsim {

double polar_angle(const Vec3& d);  // rad, 0 = +z (upper plate), pi = -z; 0 for the zero vector
double azimuth(const Vec3& d);      // rad, atan2(y, x)

// rad in [0, 2 pi): 2 pi minus the largest gap between consecutive azimuths
// on the circle; 0 for fewer than two azimuths.
double azimuthal_extent(std::vector<double> azimuths);

// Where a polar angle lies on the capsule: folded onto [0, pi/2] from the
// nearer pole, "pole" below 30 deg, "equator" above 60 deg, "mid-latitude"
// between (three bands of 30 deg).
const char* latitude_band(double polar);

}  // namespace capsim
