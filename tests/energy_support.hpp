#pragma once
// Energy bookkeeping shared by the tests that check energy budgets.
#include "simulation/simulation.hpp"
#include "sph/tait_eos.hpp"

namespace capsim::test {

// sum m u(rho) of the active fluid (sph/tait_eos.hpp), J.
inline double fluid_internal_energy(const Simulation& sim) {
  const ParticleSystem& p = sim.particles();
  const TaitEOS eos(sim.config().fluid.rest_density, sim.config().fluid.sound_speed);
  double e = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i)
    if (p.active[i]) e += p.mass[i] * eos.specific_internal_energy(p.density[i]);
  return e;
}

}  // namespace capsim::test
