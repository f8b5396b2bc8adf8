#pragma once
// Up-front size of a scene, from its configuration alone: lattice sites,
// particles, bonds and bytes, before any loop over lattice sites and before
// anything is allocated. `require_scene_fits` refuses a scene that cannot be
// built on this machine with one clear message (capsim::Error, exit 2).
#include <cstdint>
#include <optional>
#include <string>

#include "config/scene_config.hpp"

namespace capsim {

struct SceneSizeEstimate {
  double lattice_sites = 0;                // sites the builder visits (the cube around the capsule or box)
  double lattice_half_extent = 0;          // sites from the centre to the cube's face
  double fluid = 0, shell = 0, plate = 0;  // particles (upper bounds; the builder leaves a clearance)
  double particles = 0;
  double bonds = 0;           // upper bound: every shell site with all its bond partners
  double neighbor_pairs = 0;  // Verlet-list pairs beyond those the per-particle figure includes
  double bytes = 0;           // peak memory of a run
};

// Measured peak RSS per particle is 216 B (1 thread) and 279 B (2 threads)
// plus a fixed ~64 MB (docs/performance.md); the estimate is conservative.
constexpr double kBytesPerParticle = 400;
constexpr double kBytesPerBond = 64;
constexpr double kFixedBytes = 64.0 * 1024 * 1024;
// The per-particle figure was measured at the paper's cut-off (h, sigma = 1.1 dL, skin 0.3 dL);
// a longer cut-off adds this much per extra neighbour pair (index and distance).
constexpr double kBytesPerExtraPair = 16;
// The builder keys lattice sites by 20 bits per axis and indexes particles by 32 bits.
constexpr double kMaxLatticeHalfExtent = 500000;
constexpr double kMaxParticles = 4.0e9;

SceneSizeEstimate estimate_scene_size(const SceneConfig& c);

// Memory this process may still use, in bytes: /proc/meminfo MemAvailable,
// else sysconf; nullopt when neither is known.
std::optional<double> available_memory_bytes();

// Throws capsim::Error when the scene exceeds the builder's limits or the
// estimate exceeds the available memory; the message gives both figures.
void require_scene_fits(const SceneConfig& c);

// "12.3 MB", "4.5 GB": bytes for a message.
std::string format_bytes(double bytes);

}  // namespace capsim
