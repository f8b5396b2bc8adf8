#include "particles/particle_system.hpp"

#include "common/error.hpp"

namespace capsim {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Fluid:
      return "fluid";
    case Kind::Shell:
      return "shell";
    case Kind::LowerPlate:
      return "lower_plate";
    case Kind::UpperPlate:
      return "upper_plate";
  }
  return "?";
}

std::string kind_legend() {
  std::string legend;
  for (Kind k : kKinds)
    legend += (legend.empty() ? "" : ", ") + std::to_string(static_cast<int>(k)) + " " + kind_name(k);
  return legend;
}

std::uint32_t ParticleSystem::add(Kind k, const Vec3& x, double m) {
  if (!kind.empty() && static_cast<int>(k) < static_cast<int>(kind.back()))
    throw Error("internal: particles must be added in kind order");
  const auto i = static_cast<std::uint32_t>(position.size());
  position.push_back(x);
  mass.push_back(m);
  kind.push_back(k);
  IndexRange* r = k == Kind::Fluid        ? &fluid
                  : k == Kind::Shell      ? &shell
                  : k == Kind::LowerPlate ? &lower_plate
                                          : &upper_plate;
  if (r->size() == 0) r->begin = i;
  r->end = i + 1;
  return i;
}

void ParticleSystem::reserve(std::size_t n) {
  position.reserve(n);
  mass.reserve(n);
  kind.reserve(n);
}

void ParticleSystem::finish() {
  const std::size_t n = position.size();
  // Empty kinds sit at the end of the kinds before them, so ranges stay ordered.
  std::uint32_t cursor = 0;
  for (IndexRange* r : {&fluid, &shell, &lower_plate, &upper_plate}) {
    if (r->size() == 0) r->begin = r->end = cursor;
    cursor = r->end;
  }
  velocity.assign(n, Vec3::Zero());
  force.assign(n, Vec3::Zero());
  density.assign(n, 0.0);
  pressure.assign(n, 0.0);
  active.assign(n, 1);
}

}  // namespace capsim
