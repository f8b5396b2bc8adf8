#pragma once
// One 3-vector type for positions, velocities and forces (SI units).
#include <Eigen/Core>

namespace capsim {
using Vec3 = Eigen::Vector3d;
}
