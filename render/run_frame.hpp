#pragma once
// One frame of a run file as the renderer needs it, and what is known about
// the run as a whole. Positions stay in metres (double) here; the sphere list
// converts them for the GPU.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "particles/particle_system.hpp"

namespace capsim::render {

// Values of /particles/capsule/species: the solver's particle kinds.
using Species = capsim::Kind;

struct RunInfo {
  std::string path;
  std::string name;  // the scene file's stem, else the run directory's name
  std::size_t particles = 0;
  std::size_t frames = 0;
  double lattice_spacing = 0;  // m
  double capsule_height = 0;   // m (H0), 0 if the file does not say
};

// Which optional per-particle datasets a frame needs.
struct FrameNeeds {
  bool pressure = false, velocity = false, intact_bonds = false;
};

struct Frame {
  std::size_t index = 0;
  std::int64_t step = 0;
  double time = 0;                     // s
  double displacement = std::nan("");  // fraction of H0, NaN if the run has no such observable
  std::vector<double> position;        // 3 per particle, m
  std::vector<std::int8_t> species;
  std::vector<std::uint8_t> active;
  std::vector<double> pressure;         // Pa (if needed)
  std::vector<double> speed;            // m/s (if needed)
  std::vector<double> broken_fraction;  // 0..1 for shell particles (if needed)

  std::size_t size() const { return species.size(); }
  Species kind(std::size_t i) const { return Species(species[i]); }
};

}  // namespace capsim::render
