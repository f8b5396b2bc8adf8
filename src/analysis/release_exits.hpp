#pragma once
// Where the fluid left the shell. At each observation, fluid that
// classify_release() counts as released and has no exit record gets one:
// the time and its position relative to the shell centroid then. Fluid that
// counts as inside again loses its record (and gets a new one if it leaves
// again), so the record always covers exactly the fluid released now: at the
// end of a run, the fluid_released_fraction of summary.json.
// The exit point, not the current position, is the release direction: once
// out, fluid is pushed sideways by the plates and would read as released at
// the equator wherever it left.
#include <cstdint>
#include <vector>

#include "particles/particle_system.hpp"

namespace capsim {

struct FluidExits {
  std::vector<std::int64_t> step;  // per particle: observation step of the first release, -1 never
  std::vector<double> time;        // s, -1 never
  std::vector<Vec3> offset;        // m, position - shell centroid at that observation
  std::size_t count() const;
  std::vector<Vec3> offsets_of_exited() const;
};

class FluidExitTracker {
 public:
  explicit FluidExitTracker(std::size_t n_particles);
  // Continues from a stored record (e.g. run.h5 /fluid_exit).
  explicit FluidExitTracker(FluidExits stored);
  void update(const ParticleSystem& p, double spacing, std::int64_t step, double time);
  const FluidExits& exits() const { return exits_; }
  // |mean unit exit direction| of the fluid released now; NaN when none is.
  double resultant_length() const;

 private:
  void sum_directions();

  FluidExits exits_;
  Vec3 direction_sum_ = Vec3::Zero();
  std::size_t exited_ = 0;  // records with a direction (non-zero offset)
};

}  // namespace capsim
