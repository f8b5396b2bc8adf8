#include "sphere_list.hpp"

namespace capsim::render {
Rgb8 species_colour(Species s, Field field) {
  switch (s) {
    case Species::Fluid:
      return palette::kFluid;
    case Species::Shell:
      return field == Field::Type ? palette::kShell : palette::kShellNeutral;
    case Species::LowerPlate:
      return palette::kLowerPlate;
    case Species::UpperPlate:
      return palette::kUpperPlate;
  }
  return palette::kText;
}

namespace {

bool shown(Species s, const Visibility& v) {
  switch (s) {
    case Species::Fluid:
      return v.fluid;
    case Species::Shell:
      return v.shell;
    case Species::LowerPlate:
    case Species::UpperPlate:
      return v.plates;
  }
  return false;  // an unknown species code
}

}  // namespace

Rgb8 particle_colour(const Frame& frame, std::size_t i, const FieldScale& scale) {
  if (!coloured_by_field(scale.field, frame.kind(i))) return species_colour(frame.kind(i), scale.field);
  const double v = field_value(frame, scale.field, i);
  return sample(scale.map, (v - scale.range.lo) / (scale.range.hi - scale.range.lo));
}

std::vector<Sphere> build_spheres(const Frame& frame, const SphereStyle& style) {
  std::vector<Sphere> out;
  out.reserve(frame.size());
  const float r = float(style.radius / kMicrometre);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.active[i] || !shown(frame.kind(i), style.show)) continue;
    const Eigen::Vector3d p(frame.position[3 * i], frame.position[3 * i + 1], frame.position[3 * i + 2]);
    if (style.clip && (p - style.clip->point).dot(style.clip->normal) > 0) continue;
    const Rgb8 c = particle_colour(frame, i, style.scale);
    const Eigen::Vector3d um = p / kMicrometre;
    out.push_back({float(um.x()), float(um.y()), float(um.z()), r, {c.r, c.g, c.b, 255}});
  }
  return out;
}

}  // namespace capsim::render
