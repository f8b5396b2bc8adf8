// The adaptive timestep (integrate/timestep_control.hpp): the controller's rule,
// the bounds each term states (forces/dt_limits.hpp) in a real scene against a
// hand-computed value (a spring network, the sound speed of a fluid at and above
// rho0, the viscosity, a force-driven plate), or against the oracle where a hand
// value would be the code again (the force limit), and each term's time class.
#include "integrate/timestep_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "oracle/reference_forces.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

// A term that states the bounds it is given: the controller's rule without a scene.
struct FixedBoundsTerm final : ForceTerm {
  double acoustic = kNoDtLimit, viscous = kNoDtLimit, omega_sq = 0;
  const char* name() const override { return "test term"; }
  TermBit bit() const override { return kTermGravity; }
  Stage stage() const override { return Stage::Repulsion; }
  void add_forces(const ForceContext&, ForceAccumulator&, TermReport&) override {}
  TimeClass time_class() const override { return TimeClass::Slow; }
  void add_dt_limits(const LimitScan&, DtLimits& limits) const override {
    if (acoustic < kNoDtLimit) limits.add(TimeClass::Slow, acoustic, "acoustic CFL", *this);
    if (viscous < kNoDtLimit) limits.add(TimeClass::Slow, viscous, "viscous diffusion", *this);
    limits.add_frequency(TimeClass::Fast, omega_sq, "test contact");
  }
};

DtLimits limits_of(const FixedBoundsTerm& t, double force = kNoDtLimit) {
  DtLimits l;
  t.add_dt_limits({}, l);
  if (force < kNoDtLimit) l.add_integrator(force, "force/acceleration");
  return l;
}

}  // namespace

TEST(TimestepController, SafetyTimesTheTightestLimitCappedAndGrowingAtMostTenPercent) {
  const TimestepController c(0.5, 1e-8, 1e-14);
  FixedBoundsTerm t;
  t.acoustic = 4e-9;
  t.viscous = 3e-9;
  t.omega_sq = 4.0 / (6e-9 * 6e-9);  // 2 / omega = 6e-9 s
  DtLimits l = limits_of(t, 5e-9);
  EXPECT_DOUBLE_EQ(c.next(l, 0.0), 1.5e-9);   // 0.5 x viscous
  EXPECT_DOUBLE_EQ(c.next(l, 1e-9), 1.1e-9);  // growth limited to 10 %
  EXPECT_DOUBLE_EQ(c.next(l, 1e-8), 1.5e-9);  // shrinking is not limited
  EXPECT_EQ(l.limiting_term(), "viscous diffusion (test term, slow)");
  EXPECT_DOUBLE_EQ(l.tightest(TimeClass::Slow), 3e-9);
  EXPECT_DOUBLE_EQ(l.tightest(TimeClass::Fast), 6e-9);  // the integrator's 5e-9 is in neither class
  t.viscous = kNoDtLimit;
  EXPECT_EQ(limits_of(t, 5e-9).limiting_term(), "acoustic CFL (test term, slow)");
  t.omega_sq = 4.0 / (1e-9 * 1e-9);
  l = limits_of(t, 5e-9);
  EXPECT_DOUBLE_EQ(c.next(l, 0.0), 5e-10);
  EXPECT_EQ(l.limiting_term(), "stiffness (test contact, fast)");
  EXPECT_DOUBLE_EQ(c.next(DtLimits{}, 0.0), 1e-8);  // nothing limits: dt_max
  l = limits_of(t, 1e-14);                          // 0.5e-14 < dt_min
  EXPECT_THROW(c.next(l, 0.0), Error);
  EXPECT_EQ(l.limiting_term(), "force/acceleration (integrator)");
}

// A class's stiffness bound is 2 / omega of the largest omega^2 its terms report, whatever their order.
TEST(DtLimits, StiffnessBoundOfAClassIsTheLargestFrequencyReported) {
  DtLimits l;
  l.add_frequency(TimeClass::Fast, 4e18, "shell bonds");
  l.add_frequency(TimeClass::Fast, 16e18, "upper plate");
  l.add_frequency(TimeClass::Fast, 4e18, "shell bonds");
  l.add_frequency(TimeClass::Slow, 0.0, "none");  // no stiffness: no bound
  EXPECT_EQ(l.tightest(TimeClass::Fast), 2.0 / 4e9);
  EXPECT_EQ(l.tightest(TimeClass::Slow), kNoDtLimit);
  ASSERT_EQ(l.bounds().size(), 1u);
  EXPECT_EQ(l.bounds()[0].source, "shell bonds, upper plate");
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
  Simulation sim(test::config_with(small_shell({"repulsion.epsilon=1e-30", "shell.spring_constant=2.0",
                                                "shell.particle_mass=1.5e-15", "integrator.dt_max=1"})),
                 test::kThreads);
  const std::vector<std::int32_t> bonds = sim.bonds().intact_per_particle(sim.particles().size());
  ASSERT_EQ(*std::max_element(bonds.begin(), bonds.end()), 18);    // some particle is fully bonded
  const double expected = 2.0 / std::sqrt(2.0 * 18 * 2 * kb / m);  // 4.564e-9 s
  const DtLimits l = sim.stability_limits();
  EXPECT_NEAR(l.of("stiffness"), expected, 1e-14 * expected);
  EXPECT_NEAR(l.tightest(TimeClass::Fast), expected, 1e-14 * expected);
  EXPECT_EQ(l.of("acoustic CFL"), kNoDtLimit);  // no fluid
  EXPECT_EQ(l.of("viscous diffusion"), kNoDtLimit);
  EXPECT_EQ(l.tightest(TimeClass::Slow), kNoDtLimit);
  EXPECT_GT(l.of("force/acceleration"), 1e3 * expected);  // every bond at its rest length: no force to speak of
  // The bonds state the bound (and the plates' Eq. 12, whose stiffness is in the same sums).
  EXPECT_NE(l.limiting_term().find("shell bonds"), std::string::npos) << l.limiting_term();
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
  Simulation sim(test::config_with(small_shell({"repulsion.epsilon=1e-30"})), test::kThreads);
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
  EXPECT_NEAR(sim.stability_limits().of("force/acceleration"), expected, 1e-12 * expected);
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
  Simulation sim(test::config_with(fluid_cube({})), test::kThreads);
  DtLimits l = sim.stability_limits();
  EXPECT_NEAR(l.of("acoustic CFL"), h / c0, 1e-12 * h / c0);  // bulk at rho0: c = c0, at rest
  // alpha = 8 nu / (h c0) (Eq. 5) stands for nu = mu / rho0: h^2 / (8 nu) = 1.361e-7 s.
  const double viscous = h * h / (8 * mu / rho0);
  EXPECT_NEAR(l.of("viscous diffusion"), viscous, 1e-12 * viscous);
  // Both are the SPH term's, in the slow class.
  for (const DtBound& b : l.bounds())
    if (std::string(b.what) == "acoustic CFL" || std::string(b.what) == "viscous diffusion") {
      EXPECT_EQ(b.source, "SPH fluid-fluid");
      EXPECT_EQ(b.time_class, TimeClass::Slow);
    }
  EXPECT_NEAR(l.tightest(TimeClass::Slow), std::min(h / c0, viscous), 1e-12 * viscous);  // the viscous one
  // A particle moving at 0.4 m/s: h / (c0 + 0.4).
  sim.particles().velocity[sim.particles().fluid.begin + 10] = Vec3(0, 0.4, 0);
  l = sim.stability_limits();
  EXPECT_NEAR(l.of("acoustic CFL"), h / (c0 + 0.4), 1e-12 * h / c0);
}

TEST(StabilityLimits, AcousticLimitUsesTheSoundSpeedOfTheDensestFluid) {
  // 10 % heavier particles: the bulk density is 1.1 rho0, its sound speed c0 x 1.1^3 (Tait, gamma = 7).
  const double h = 1.1e-6, c0 = 1.1, rho0 = 900;
  const double m = 1.1 * rho0 / (lucy_w(0, h) + 6 * lucy_w(1e-6, h));
  char mass[64];
  std::snprintf(mass, sizeof mass, "fluid.particle_mass=%.17g", m);
  Simulation sim(test::config_with(fluid_cube({mass, "fluid.alpha=2"})), test::kThreads);
  const DtLimits l = sim.stability_limits();
  EXPECT_NEAR(l.of("acoustic CFL"), h / (c0 * std::pow(1.1, 3)), 1e-12 * h / c0);
  // An explicit alpha: nu = alpha h c0 / 8, so h^2 / (8 nu) = h / (alpha c0).
  EXPECT_NEAR(l.of("viscous diffusion"), h / (2 * c0), 1e-12 * h / c0);
}

// alpha = 0: no viscosity, no viscous bound (the acoustic one stays).
TEST(StabilityLimits, NoViscousBoundWithoutViscosity) {
  Simulation sim(test::config_with(fluid_cube({"fluid.alpha=0"})), test::kThreads);
  const DtLimits l = sim.stability_limits();
  EXPECT_EQ(l.of("viscous diffusion"), kNoDtLimit);
  EXPECT_NEAR(l.of("acoustic CFL"), 1.1e-6 / 1.1, 1e-12);
}

// A force-driven plate pressed onto a shell: the plate, a rigid body of mass M on the contact stiffness K
// summed over what pushes it, bounds dt by 2 / omega with omega^2 = 2 K / M; the fast class's stiffness
// bound is then 2 / sqrt(max(max_i 2 S_i / m_i, 2 K / M)). At constant speed the plate has no bound.
// Particle plates and walls alike.
TEST(StabilityLimits, ForceDrivenPlateBoundsTheFastClassByItsContactFrequency) {
  for (const char* model : {"plates.model=particles", "plates.model=wall"}) {
    Simulation sim(test::config_with(small_shell({"plates.drive=force", "plates.force_rate=1e3", model})),
                   test::kThreads);
    for (int k = 0; k < 2000 && sim.loads().upper_stiffness <= 0; ++k) sim.step();
    const double k_plate = sim.loads().upper_stiffness, m_plate = sim.config().plates.mass;
    ASSERT_GT(k_plate, 0.0) << model;
    // The plate's own bound.
    DtLimits plate_only;
    sim.upper_plate().add_dt_limits(LimitScan{0, 0, 0, k_plate}, plate_only);
    const double plate = 2.0 / std::sqrt(2.0 * k_plate / m_plate);
    EXPECT_NEAR(plate_only.tightest(TimeClass::Fast), plate, 1e-14 * plate) << model;
    EXPECT_EQ(plate_only.limiting_term(), "stiffness (upper plate, fast)");
    // With the particles' Gershgorin bound, from the stiffness sums of the last force pass.
    const ParticleSystem& p = sim.particles();
    double omega_sq = 0;
    for (auto i = p.fluid.begin; i < p.shell.end; ++i)
      if (p.active[i]) omega_sq = std::max(omega_sq, 2.0 * sim.stiffness()[i] / p.mass[i]);
    const double expected = 2.0 / std::sqrt(std::max(omega_sq, 2.0 * k_plate / m_plate));
    const DtLimits l = sim.stability_limits();
    EXPECT_NEAR(l.tightest(TimeClass::Fast), expected, 1e-14 * expected) << model;
    std::string sources;
    for (const DtBound& b : l.bounds())
      if (std::string(b.what) == "stiffness") sources = b.source;
    EXPECT_NE(sources.find("upper plate"), std::string::npos) << model << ": " << sources;
  }
  Simulation at_speed(test::config_with(small_shell({})), test::kThreads);
  for (const DtBound& b : at_speed.stability_limits().bounds())
    EXPECT_EQ(b.source.find("upper plate"), std::string::npos) << b.source;
}

// The time class of each term: the fluid's pressure and viscosity and gravity slow, the springs and
// contacts fast.
TEST(StabilityLimits, EachTermStatesItsTimeClass) {
  const std::map<std::string, TimeClass> expected{
      {"SPH fluid-fluid", TimeClass::Slow},      {"shell bonds", TimeClass::Fast},
      {"fluid-solid coupling", TimeClass::Fast}, {"shell-plate repulsion", TimeClass::Fast},
      {"wall repulsion", TimeClass::Fast},       {"gravity", TimeClass::Slow}};
  std::set<std::string> seen;
  for (const char* plates : {"plates.model=particles", "plates.model=wall"}) {
    Simulation sim(test::config_with(test::coarse({plates, "settle.gravity=9.81"})), test::kThreads);
    for (const auto& term : sim.terms()) {
      ASSERT_TRUE(expected.count(term->name())) << term->name();
      EXPECT_EQ(term->time_class(), expected.at(term->name())) << term->name();
      seen.insert(term->name());
    }
  }
  EXPECT_EQ(seen.size(), expected.size());
}
