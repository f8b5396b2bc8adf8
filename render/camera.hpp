#pragma once
// Camera framing: the view direction of each view, and matrices that fit the
// capsule into the image (or follow the --center/--extent/--zoom overrides).
// Works in micrometres, like the sphere list.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "render_options.hpp"
#include "run_frame.hpp"

namespace capsim::render {

struct Sphere;

struct Camera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  bool orthographic = true;
  // View-space depth span of the framed capsule: the shader darkens what lies
  // deeper, so that the curved shell still reads as curved in a view along a lattice axis.
  float cue_near = 0, cue_far = -1;
};

using Box = Eigen::AlignedBox3d;

// Bounds (um) of what the camera frames: the active shell particles, else the
// active fluid, else every active particle; grown by the particle radius (um).
Box capsule_box(const Frame& frame, double radius_um);
// Bounds (um) of all spheres drawn, for the depth range.
Box sphere_box(const std::vector<Sphere>& spheres);
// Centroid (m) of the active shell particles (else of all active ones): the cutaway plane passes through it.
Eigen::Vector3d capsule_centre(const Frame& frame);

// Unit vector from the target towards the camera.
Eigen::Vector3d eye_direction(View view, const CameraOptions& o);

// `framed` is fitted into an image of the given aspect (width / height);
// `drawn` bounds everything that must not be clipped in depth.
Camera frame_camera(View view, const CameraOptions& o, const Box& framed, const Box& drawn, double aspect);

}  // namespace capsim::render
