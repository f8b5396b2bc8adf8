// The fluid-solid coupling derives from an energy (coupling/fluid_solid_coupling.hpp).
// A sealed, unbreakable filled capsule with a stiff fluid (c0 = 1100 m/s), no
// viscosity (alpha = 0, so the virtual particles' no-slip term is zero too),
// under a plate at constant speed: every force is conservative, so
//   D(t) = [KE + PE + U](t) - [KE + PE + U](0) - W(t)
// (PE: springs and Eq. 12; U = sum m u(rho), the fluid's Tait internal energy
// with the density that includes the virtual particles; W: the plate's work,
// the trapezoid rule per step) is velocity Verlet's energy error alone.
//
// Tolerance: Verlet's error is O(dt^2). Measured on this scene (dL = 2 um,
// 2 m/s, 0-10 % of H0) with the energy-consistent term: max |D| / W(end) =
// 4.0e-4, 9.7e-5 and 2.3e-5 at dt = 4e-10, 2e-10 and 1e-10 s (4.1x and 4.2x
// per halving: the dt^2 scaling, so D is the integrator's error); the same
// run with the former term (2 P_i / rho_i^2 on the virtual particles) gives
// max |D| / W = 0.65 at 2e-10 s, energy made from nothing. The bound, 1e-3 of
// W(end) at 2e-10 s, is 10x the measured error and 1/650 of the former
// term's; the test also asks that halving dt cut D by at least 3x (dt^2
// gives 4x).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "energy_support.hpp"
#include "scene/scene.hpp"
#include "simulation/simulation.hpp"
#include "sph/tait_eos.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

double total_energy(Simulation& sim) {
  return sim.kinetic_energy() + sim.potential_energy() + test::fluid_internal_energy(sim);
}

struct Drift {
  double worst = 0;  // J, max |D(t)| over the samples
  double work = 0;   // J, W at the end
};

Drift energy_drift(const std::string& dt) {
  Simulation sim(
      test::config_with({"lattice.spacing=2e-6", "output.frame_interval=1e-5", "output.observable_interval=1e-6",
                         "fluid.sound_speed=1100", "fluid.alpha=0", "shell.break_ratio=10", "plates.speed=2",
                         "run.end_displacement=0.1", "integrator.timestep=fixed", "integrator.dt=" + dt}),
      test::kThreads);
  Drift d;
  const double e0 = total_energy(sim);
  std::int64_t steps = 0;
  while (sim.stop_reason().empty()) {
    const double z0 = sim.upper_plate().z(), f0 = sim.loads().upper;
    sim.step();
    d.work -= 0.5 * (f0 + sim.loads().upper) * (sim.upper_plate().z() - z0);
    if (++steps % 500 == 0) d.worst = std::max(d.worst, std::abs(total_energy(sim) - e0 - d.work));
  }
  d.worst = std::max(d.worst, std::abs(total_energy(sim) - e0 - d.work));
  EXPECT_EQ(sim.bonds().broken_count(), 0u) << "the shell must stay sealed";
  return d;
}

}  // namespace

TEST(CouplingEnergy, SealedStiffCapsuleConservesEnergyWithThePlatesWork) {
  const Drift fine = energy_drift("2e-10"), coarse = energy_drift("4e-10");
  ASSERT_GT(fine.work, 0.0);
  EXPECT_LE(fine.worst, 1e-3 * fine.work) << "max |D| " << fine.worst << " J against W " << fine.work << " J";
  EXPECT_GE(coarse.worst, 3.0 * fine.worst) << "D does not fall as dt^2: it is not the integrator's error";
}
