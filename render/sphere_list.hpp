#pragma once
// Turns a frame into the spheres to draw: which particles are visible (species
// shown, active, not cut away), their size and their colour.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "field_scale.hpp"
#include "render_options.hpp"
#include "run_frame.hpp"

namespace capsim::render {

// One sphere as the GPU reads it: centre and radius in micrometres (floats
// keep full precision at that scale), colour as RGBA8.
struct Sphere {
  float x, y, z, radius;
  std::uint8_t rgba[4];
};
static_assert(sizeof(Sphere) == 20, "the vertex layout in sphere_pipeline.cpp assumes 20 bytes");

inline constexpr double kMicrometre = 1e-6;

// The cutaway removes every particle whose centre lies on the normal's side of the plane.
struct ClipPlane {
  Eigen::Vector3d point, normal;  // m; normal of unit length
};

struct SphereStyle {
  FieldScale scale;
  Visibility show;
  std::optional<ClipPlane> clip;
  double radius = 0;  // m
};

std::vector<Sphere> build_spheres(const Frame& frame, const SphereStyle& style);
// The colour of a particle the field does not colour.
Rgb8 species_colour(Species s, Field field);
Rgb8 particle_colour(const Frame& frame, std::size_t i, const FieldScale& scale);

}  // namespace capsim::render
