#include "integrate/velocity_verlet.hpp"

namespace capsim {

void half_kick(ParticleSystem& p, double half_dt) {
  const auto end = static_cast<std::int64_t>(p.shell.end);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = p.fluid.begin; i < end; ++i)
    if (p.active[i]) p.velocity[i] += (half_dt / p.mass[i]) * p.force[i];
}

void drift(ParticleSystem& p, double dt) {
  const auto end = static_cast<std::int64_t>(p.shell.end);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = p.fluid.begin; i < end; ++i)
    if (p.active[i]) p.position[i] += dt * p.velocity[i];
}

void estimate_velocity(const ParticleSystem& p, double half_dt, double upper_plate_velocity, std::vector<Vec3>& out) {
  const auto end = static_cast<std::int64_t>(p.shell.end);
  out.resize(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = p.fluid.begin; i < end; ++i) out[i] = p.velocity[i] + (half_dt / p.mass[i]) * p.force[i];
  for (std::uint32_t i = p.lower_plate.begin; i < p.lower_plate.end; ++i) out[i] = Vec3::Zero();
  for (std::uint32_t i = p.upper_plate.begin; i < p.upper_plate.end; ++i) out[i] = Vec3(0, 0, upper_plate_velocity);
}

}  // namespace capsim
