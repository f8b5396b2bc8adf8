#include "repulsion/wall_repulsion.hpp"

#include <cstdio>
#include <string>

#include "forces/particle_fault.hpp"

namespace capsim {
namespace {

// Exceptions must not leave an OpenMP region: the lowest offending index is
// recorded inside and reported after it.
void note_crossing(std::int64_t& first, std::int64_t i) {
#pragma omp critical(capsim_wall_crossing)
  if (first < 0 || i < first) first = i;
}

}  // namespace

WallLoads add_wall_repulsion(const ForceContext& ctx, const RepulsiveWall& wall, int layers, double layer_spacing,
                             ForceAccumulator& acc) {
  const ParticleSystem& p = ctx.particles;
  const double cutoff = wall.cutoff();
  const IndexRange movers{p.fluid.begin, p.shell.end};
  OrderedSum up, low, k_up, energy;
  std::int64_t crossing = -1;
#pragma omp parallel num_threads(acc.threads())
  {
    const int t = ForceAccumulator::thread();
    std::vector<Vec3>& buf = acc.force.of(t);
    std::vector<double>& stiff = acc.stiffness.of(t);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < std::int64_t(movers.size()); ++k) {
      const auto i = movers.begin + static_cast<std::uint32_t>(k);
      if (!p.active[i]) continue;
      const double z = p.position[i].z();
      const double d_low = z - ctx.lower_plate_z, d_up = ctx.upper_plate_z - z;
      if (d_low <= 0 || d_up <= 0) {
        note_crossing(crossing, i);
        continue;
      }
      for (int layer = 0; layer < layers; ++layer) {
        const double dl = d_low + layer * layer_spacing, du = d_up + layer * layer_spacing;
        if (dl < cutoff) {
          const double f = wall.force(dl);
          buf[i].z() += f;
          low.local() -= f;
          if (acc.track_stiffness) stiff[i] += wall.stiffness(dl);
          if (acc.track_energy) energy.local() += wall.energy(dl);
        }
        if (du < cutoff) {
          const double f = wall.force(du);
          buf[i].z() -= f;
          up.local() += f;
          if (acc.track_stiffness) {
            stiff[i] += wall.stiffness(du);
            k_up.local() += wall.stiffness(du);
          }
          if (acc.track_energy) energy.local() += wall.energy(du);
        }
      }
    }
  }
  if (crossing >= 0) {
    const auto i = static_cast<std::uint32_t>(crossing);
    const double z = p.position[i].z();
    const bool lower = z <= ctx.lower_plate_z;
    char cause[200];
    std::snprintf(cause, sizeof cause, "crossed the %s plate (z = %.4g m, the plate at %.4g m; term: wall repulsion)",
                  lower ? "lower" : "upper", z, lower ? ctx.lower_plate_z : ctx.upper_plate_z);
    throw ParticleFault(crossing, std::string(kind_name(p.kind[i])) + " particle " + std::to_string(i) + " " + cause,
                        cause);
  }
  acc.potential_energy += energy.total();
  return {up.total(), low.total(), k_up.total()};
}

}  // namespace capsim
