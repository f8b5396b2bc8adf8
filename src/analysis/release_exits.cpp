#include "analysis/release_exits.hpp"

#include <limits>

#include "common/error.hpp"
#include "simulation/release.hpp"

namespace capsim {

std::size_t FluidExits::count() const {
  std::size_t n = 0;
  for (const auto s : step) n += s >= 0;
  return n;
}

std::vector<Vec3> FluidExits::offsets_of_exited() const {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < step.size(); ++i)
    if (step[i] >= 0) out.push_back(offset[i]);
  return out;
}

FluidExitTracker::FluidExitTracker(std::size_t n) {
  exits_.step.assign(n, -1);
  exits_.time.assign(n, -1.0);
  exits_.offset.assign(n, Vec3::Zero());
}

FluidExitTracker::FluidExitTracker(FluidExits stored) : exits_(std::move(stored)) {
  const std::size_t n = exits_.step.size();
  if (exits_.time.size() != n || exits_.offset.size() != n)
    throw Error("fluid exit record: step, time and offset arrays differ in length");
  sum_directions();
}

void FluidExitTracker::sum_directions() {
  direction_sum_ = Vec3::Zero();
  exited_ = 0;
  for (std::size_t i = 0; i < exits_.step.size(); ++i)
    if (exits_.step[i] >= 0 && exits_.offset[i].norm() > 0) {
      direction_sum_ += exits_.offset[i].normalized();
      ++exited_;
    }
}

void FluidExitTracker::update(const ParticleSystem& p, double spacing, std::int64_t step, double time) {
  if (p.size() != exits_.step.size()) throw Error("fluid exit record: particle count changed during the run");
  if (p.fluid.size() == 0) return;
  const ReleaseState r = classify_release(p, spacing);
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) {
    if (!r.released[i]) {
      exits_.step[i] = -1;
      exits_.time[i] = -1;
      exits_.offset[i] = Vec3::Zero();
    } else if (exits_.step[i] < 0) {
      exits_.step[i] = step;
      exits_.time[i] = time;
      exits_.offset[i] = p.position[i] - r.shell_centroid;
    }
  }
  sum_directions();
}

double FluidExitTracker::resultant_length() const {
  return exited_ ? direction_sum_.norm() / double(exited_) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace capsim
