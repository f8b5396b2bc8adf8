#pragma once
// All particles of a scene as structure-of-arrays. Particles are stored in
// contiguous blocks by kind (fluid, shell, lower plate, upper plate), so an
// interaction between two kinds is a loop over two index ranges.
#include <cstdint>
#include <string>
#include <vector>

#include "common/vec3.hpp"

namespace capsim {

enum class Kind : std::uint8_t { Fluid = 0, Shell = 1, LowerPlate = 2, UpperPlate = 3 };
inline constexpr Kind kKinds[] = {Kind::Fluid, Kind::Shell, Kind::LowerPlate, Kind::UpperPlate};
// The one spelling of each kind ("fluid", "shell", "lower_plate", "upper_plate").
const char* kind_name(Kind k);
// "0 fluid, 1 shell, 2 lower_plate, 3 upper_plate": the species codes of run.h5.
std::string kind_legend();

struct IndexRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::uint32_t size() const { return end - begin; }
  bool contains(std::uint32_t i) const { return i >= begin && i < end; }
};

struct ParticleSystem {
  std::vector<Vec3> position;    // m
  std::vector<Vec3> velocity;    // m/s
  std::vector<Vec3> force;       // N
  std::vector<double> mass;      // kg
  std::vector<double> density;   // kg/m^3 (fluid; rest density elsewhere)
  std::vector<double> pressure;  // Pa (fluid; 0 elsewhere)
  std::vector<Kind> kind;
  std::vector<std::uint8_t> active;  // 0 once a particle has left the domain

  IndexRange fluid, shell, lower_plate, upper_plate;

  std::size_t size() const { return position.size(); }
  // Appends n particles of one kind; kinds must be added in enum order.
  std::uint32_t add(Kind k, const Vec3& x, double m);
  void reserve(std::size_t n);  // room for n particles: no regrowth while adding
  void finish();                // sizes the derived arrays once all particles are added
};

}  // namespace capsim
