#pragma once
// Drops spheres hidden exactly behind an identical one. In an orthographic
// view along a coordinate axis, particles of a lattice that share the two
// other coordinates (plate particles always, the capsule's at frame 0) draw
// the same disc, and only the nearest can show. llvmpipe shades every
// fragment of the impostor shader, hidden or not, so the plates seen edge-on
// in the side view would otherwise cost about a quarter of the frame. The
// image is the same bytes with or without this.
#include <Eigen/Core>
#include <vector>

#include "sphere_list.hpp"

namespace capsim::render {

// `eye_dir`: unit vector from the scene towards the camera. Keeps the order of the spheres kept.
void drop_hidden_columns(std::vector<Sphere>& spheres, const Eigen::Vector3d& eye_dir, bool orthographic);

}  // namespace capsim::render
