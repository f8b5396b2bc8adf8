// Scene building (scene/capsule_builder.cpp): counts, bonds, rest state.
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

TEST(Scene, PaperPresetIsCloseToThePapersParticleCounts) {
  const SceneConfig c = test::config_with({});
  const Scene s = build_scene(c);
  // Paper Table 1: 5604 shell and 5731 fluid particles. Tolerance 6 %: the
  // lattice cannot match both (paper/DEVIATIONS.md).
  EXPECT_NEAR(double(s.particles.shell.size()) / 5604.0, 1.0, 0.06);
  EXPECT_NEAR(double(s.particles.fluid.size()) / 5731.0, 1.0, 0.06);
}

TEST(Scene, ShellSitesLieInTheShellAndBondsAreNearestAndNextNearest) {
  const SceneConfig c = test::config_with(test::coarse());
  const Scene s = build_scene(c);
  const double dl = c.lattice.spacing, r_in = 0.5 * c.capsule.inner_diameter, r_out = 0.5 * c.capsule.outer_diameter;
  for (auto i = s.particles.shell.begin; i < s.particles.shell.end; ++i) {
    const double r = s.particles.position[i].norm();
    EXPECT_GE(r, r_in - 1e-12);
    EXPECT_LE(r, r_out + 1e-12);
  }
  std::size_t nearest = 0, diagonal = 0;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const double r0 = s.bonds.r0(b);
    if (std::abs(r0 - dl) < 1e-12)
      ++nearest;
    else if (std::abs(r0 - std::sqrt(2.0) * dl) < 1e-12)
      ++diagonal;
    else
      ADD_FAILURE() << "bond " << b << " has r0 = " << r0;
  }
  EXPECT_GT(nearest, 0u);
  EXPECT_GT(diagonal, nearest);  // 12 diagonal vs 6 nearest neighbours per interior site
}

TEST(Scene, FluidStartsForceFreeAtRestDensity) {
  Simulation sim(test::config_with(test::coarse()), test::kThreads);
  const ParticleSystem& p = sim.particles();
  double f_max = 0, dev_max = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) {
    f_max = std::max(f_max, p.force[i].norm());
    dev_max = std::max(dev_max, std::abs(p.density[i] / 900.0 - 1));
  }
  // Boundary particles miss kernel neighbours: a deficit below 2 % (P ~ -B/7*0.14),
  // and no repulsion at all at t = 0.
  EXPECT_LT(dev_max, 0.02);
  const double spring_scale = 2 * 4.67 * 0.01 * 1.6e-6;  // a bond stretched by 1 %
  EXPECT_LT(f_max, 1e-3 * spring_scale);
  for (auto i = p.shell.begin; i < p.shell.end; ++i) EXPECT_LT(p.force[i].norm(), 1e-3 * spring_scale);
}

TEST(Scene, EmptyShellHasNoSphWork) {
  Simulation sim(test::config_with(test::coarse({"fluid.enabled=false"})), test::kThreads);
  EXPECT_EQ(sim.particles().fluid.size(), 0u);
  EXPECT_FALSE(sim.neighbors().fluid_fluid().enabled);
  EXPECT_FALSE(sim.neighbors().fluid_solid().enabled);
  EXPECT_FALSE(sim.has_fluid_solver());
  EXPECT_TRUE(Simulation(test::config_with(test::coarse()), test::kThreads).has_fluid_solver());
}

TEST(Scene, AnalyticWallsBuildNoPlateParticlesOrPairs) {
  Simulation sim(test::config_with(test::coarse({"plates.model=wall"})), test::kThreads);
  EXPECT_EQ(sim.particles().lower_plate.size() + sim.particles().upper_plate.size(), 0u);
  EXPECT_FALSE(sim.neighbors().shell_plate().enabled);
}

TEST(Scene, FluidBoxIsAFullCubeOfFluidBetweenThePlates) {
  // 11 sites per edge: side = 10 dL; no shell, no bonds; plates at sigma from the faces.
  const SceneConfig c = test::config_with(
      {"scene.geometry=fluid_box", "lattice.spacing=1e-6", "fluid_box.side=1e-5", "plates.width=2e-5"});
  const Scene s = build_scene(c);
  EXPECT_EQ(s.particles.fluid.size(), 11u * 11u * 11u);
  EXPECT_EQ(s.particles.shell.size(), 0u);
  EXPECT_EQ(s.bonds.size(), 0u);
  EXPECT_DOUBLE_EQ(s.plates.lower_z, -5e-6 - c.sigma());
  EXPECT_DOUBLE_EQ(s.plates.upper_z, 5e-6 + c.sigma());
  EXPECT_DOUBLE_EQ(s.capsule_height, 1e-5);
  // The centre particle has a full lattice neighbourhood: it starts at rho0.
  Simulation sim(c, test::kThreads);
  const auto centre = s.particles.fluid.begin + (11u * 11u * 11u) / 2;
  EXPECT_NEAR(sim.particles().density[centre] / c.fluid.rest_density, 1.0, 1e-12);
}

TEST(Scene, FluidBoxWithoutFluidIsRejected) {
  EXPECT_THROW(test::config_with({"scene.geometry=fluid_box", "fluid.enabled=false"}), Error);
}
