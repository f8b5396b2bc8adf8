// The adaptive timestep (integrate/timestep_control.hpp): the controller's rule,
// and each stability limit of a real scene against a hand-computed value
// (a spring network, the sound speed of a fluid at and above rho0, the viscosity),
// or against the oracle where a hand value would be the code again (the force limit).
#include "integrate/timestep_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "oracle/reference_forces.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

TEST(TimestepController, SafetyTimesTheTightestLimitCappedAndGrowingAtMostTenPercent) {
  const TimestepController c(0.5, 1e-8, 1e-14);
  StabilityLimits l;
  l.acoustic = 4e-9;
  l.viscous = 3e-9;
  l.stiffness = 6e-9;
  l.force = 5e-9;
  EXPECT_DOUBLE_EQ(c.next(l, 0.0), 1.5e-9);   // 0.5 x viscous
  EXPECT_DOUBLE_EQ(c.next(l, 1e-9), 1.1e-9);  // growth limited to 10 %
  EXPECT_DOUBLE_EQ(c.next(l, 1e-8), 1.5e-9);  // shrinking is not limited
  EXPECT_EQ(l.limiting_term(), "viscous diffusion");
  l.viscous = 1e300;
  EXPECT_EQ(l.limiting_term(), "acoustic CFL");
  l.stiffness = 1e-9;
  EXPECT_DOUBLE_EQ(c.next(l, 0.0), 5e-10);
  EXPECT_EQ(l.limiting_term(), "stiffness (bonds/repulsion)");
  StabilityLimits loose;  // nothing limits: dt_max
  EXPECT_DOUBLE_EQ(c.next(loose, 0.0), 1e-8);
  l.force = 1e-14;  // 0.5e-14 < dt_min
  EXPECT_THROW(c.next(l, 0.0), Error);
  EXPECT_EQ(l.limiting_term(), "force/acceleration");
}

namespace {

std::vector<std::string> small_shell(std::vector<std::string> extra) {
  // A shell three sites thick, so that some sites have all 6 + 12 neighbours.
  std::vector<std::string> o{
      "lattice.spacing=1e-6", "capsule.outer_diameter=12e-6", "capsule.inner_diameter=6e-6",    "plates.width=16e-6",
      "fluid.enabled=false",  "output.frame_interval=1e-5",   "output.observable_interval=1e-6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

}  // namespace

// An empty shell at rest, with Eq. 12 all but off (epsilon = 1e-30 J; 0 is refused; its stiffness
// at the contact, ~1e-16 N/m, is 1e-18 of the springs'): only the springs limit. A particle with all
// 6 + 12 bonds has S = 18 x 2 kb, so omega^2 = 2 S / m and dt = 2 / omega.
TEST(StabilityLimits, SpringNetworkAtRest) {
  const double kb = 2.0, m = 1.5e-15;
  Simulation sim(test::config_with(small_shell(
      {"repulsion.epsilon=1e-30", "shell.spring_constant=2.0", "shell.particle_mass=1.5e-15", "integrator.dt_max=1"})));
  const std::vector<std::int32_t> bonds = sim.bonds().intact_per_particle(sim.particles().size());
  ASSERT_EQ(*std::max_element(bonds.begin(), bonds.end()), 18);    // some particle is fully bonded
  const double expected = 2.0 / std::sqrt(2.0 * 18 * 2 * kb / m);  // 4.564e-9 s
  const StabilityLimits l = sim.stability_limits();
  EXPECT_NEAR(l.stiffness, expected, 1e-14 * expected);
  EXPECT_EQ(l.acoustic, 1e300);  // no fluid
  EXPECT_EQ(l.viscous, 1e300);
  EXPECT_GT(l.force, 1e3 * expected);                       // every bond at its rest length: no force to speak of
  EXPECT_NEAR(sim.dt(), 0.5 * expected, 1e-14 * expected);  // integrator.safety = 0.5
  // Stretched by a step: every later dt is min(safety x tightest, dt_max, 1.1 x previous).
  for (int k = 0; k < 5; ++k) {
    const double previous = sim.dt();
    sim.particles().velocity[sim.particles().shell.begin + 50 + k] = Vec3(0.3, 0, 0);
    sim.step();
    const double tight = sim.stability_limits().tightest();
    EXPECT_DOUBLE_EQ(sim.dt(), std::min({0.5 * tight, 1.0, 1.1 * previous})) << "step " << k;
  }
}

// The force limit sqrt(dL / a_max) of a deformed shell, a_max from the oracle's forces.
TEST(StabilityLimits, ForceLimitFromTheLargestAcceleration) {
  Simulation sim(test::config_with(small_shell({"repulsion.epsilon=1e-30"})));
  ParticleSystem& p = sim.particles();
  const std::uint32_t i = p.shell.begin + 100;
  p.position[i] += Vec3(0.05e-6, -0.02e-6, 0.01e-6);
  sim.compute_forces();
  const oracle::State s{sim.config(), p, sim.velocity_estimate(), sim.bonds(), 0, 0};
  const oracle::Term all = oracle::all_terms(s, {});
  double a_max = 0;
  for (auto k = p.shell.begin; k < p.shell.end; ++k) a_max = std::max(a_max, all.force[k].norm() / p.mass[k]);
  ASSERT_GT(a_max, 0.0);
  const double expected = std::sqrt(1e-6 / a_max);
  EXPECT_NEAR(sim.stability_limits().force, expected, 1e-12 * expected);
}

namespace {

// A 7 x 7 x 7 fluid cube, dL = 1 um, h = 1.1 dL: a bulk site sees itself and its 6 nearest
// neighbours at q = 1/1.1 (Lucy). The bulk density is m (W(0) + 6 W(dL)).
double lucy_w(double r, double h) {
  const double q = r / h;
  return q < 1 ? 105.0 / (16.0 * M_PI * h * h * h) * (1 + 3 * q) * std::pow(1 - q, 3) : 0.0;
}
std::vector<std::string> fluid_cube(std::vector<std::string> extra) {
  std::vector<std::string> o{"scene.geometry=fluid_box",       "fluid_box.side=6e-6",
                             "lattice.spacing=1e-6",           "plates.width=10e-6",
                             "repulsion.epsilon=1e-30",  // the fluid alone "output.frame_interval=1e-5",
                             "output.observable_interval=1e-6"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

}  // namespace

TEST(StabilityLimits, AcousticAndViscousOfAFluidAtRest) {
  const double h = 1.1e-6, c0 = 1.1, rho0 = 900, mu = 1e-3;
  Simulation sim(test::config_with(fluid_cube({})));
  StabilityLimits l = sim.stability_limits();
  EXPECT_NEAR(l.acoustic, h / c0, 1e-12 * h / c0);  // bulk at rho0: c = c0, at rest
  // alpha = 8 nu / (h c0) (Eq. 5) stands for nu = mu / rho0: h^2 / (8 nu) = 1.361e-7 s.
  const double viscous = h * h / (8 * mu / rho0);
  EXPECT_NEAR(l.viscous, viscous, 1e-12 * viscous);
  // A particle moving at 0.4 m/s: h / (c0 + 0.4).
  sim.particles().velocity[sim.particles().fluid.begin + 10] = Vec3(0, 0.4, 0);
  l = sim.stability_limits();
  EXPECT_NEAR(l.acoustic, h / (c0 + 0.4), 1e-12 * h / c0);
}

TEST(StabilityLimits, AcousticLimitUsesTheSoundSpeedOfTheDensestFluid) {
  // 10 % heavier particles: the bulk density is 1.1 rho0, its sound speed c0 x 1.1^3 (Tait, gamma = 7).
  const double h = 1.1e-6, c0 = 1.1, rho0 = 900;
  const double m = 1.1 * rho0 / (lucy_w(0, h) + 6 * lucy_w(1e-6, h));
  char mass[64];
  std::snprintf(mass, sizeof mass, "fluid.particle_mass=%.17g", m);
  Simulation sim(test::config_with(fluid_cube({mass, "fluid.alpha=2"})));
  const StabilityLimits l = sim.stability_limits();
  EXPECT_NEAR(l.acoustic, h / (c0 * std::pow(1.1, 3)), 1e-12 * h / c0);
  // An explicit alpha: nu = alpha h c0 / 8, so h^2 / (8 nu) = h / (alpha c0).
  EXPECT_NEAR(l.viscous, h / (2 * c0), 1e-12 * h / c0);
}
