// The upper plate's drives (plates/upper_plate.hpp) against their analytical motion:
// displacement drive, the position z0 - v (t - t0) exactly at every step (also across the
// end of settling and with uneven steps); force drive, the rigid body under a constant
// load (velocity Verlet is exact for a constant force), with its dashpot (the exponential
// approach to the terminal speed; first order in dt, a finding), under the force ramp (the velocity
// exact, the position off by the scheme's known b sum(dt^3)/6), the ramp's cap; and the
// force-driven plate of a whole Simulation far from the capsule.
#include <gtest/gtest.h>

#include <cmath>

#include "plates/upper_plate.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

PlateParams force_drive(double mass, double rate, double damping_time) {
  PlateParams p;
  p.drive = PlateDrive::Force;
  p.mass = mass;
  p.force_rate = rate;
  p.damping_time = damping_time;
  return p;
}

// One step as Simulation::step moves the plate: half kick, drift, (forces), half kick.
void verlet_step(UpperPlate& plate, double& t, double dt, double load) {
  plate.kick(0.5 * dt, load, t);
  plate.drift(t, dt);
  t += dt;
  plate.kick(0.5 * dt, load, t);
}

}  // namespace

TEST(PlateDrive, DisplacementDriveIsExactAtEveryStepAcrossTheStart) {
  PlateParams params;
  params.speed = 0.37;
  const double z0 = 20e-6, start = 1e-7;
  UpperPlate plate(params, z0, start);
  double t = 0;
  for (int n = 0; n < 500; ++n) {
    const double dt = 1e-9 * (1.0 + 0.5 * std::sin(0.1 * n));  // uneven steps, as the adaptive dt
    plate.drift(t, dt);
    t += dt;
    if (t <= start) {
      ASSERT_EQ(plate.z(), z0) << "step " << n << ": moved while settling";
      ASSERT_EQ(plate.velocity(), 0.0);
    } else {
      ASSERT_DOUBLE_EQ(plate.z(), z0 - 0.37 * (t - start)) << "step " << n;
      ASSERT_EQ(plate.velocity(), -0.37);
    }
    plate.kick(0.5 * dt, 1.0, t);  // a load does not move a displacement-driven plate
  }
  EXPECT_GT(t, start);
}

TEST(PlateDrive, ConstantLoadWithoutDampingIsExact) {
  // M dv/dt = L: z = z0 + L t^2 / (2 M), v = L t / M; velocity Verlet integrates it exactly.
  const double m = 1e-12, load = 3e-6, z0 = 20e-6, dt = 1e-9;
  UpperPlate plate(force_drive(m, 0.0, 0.0), z0, 0.0);
  double t = 0;
  for (int n = 0; n < 1000; ++n) verlet_step(plate, t, dt, load);
  const double a = load / m;
  EXPECT_NEAR(plate.velocity(), a * t, 1e-12 * a * t);
  EXPECT_NEAR(plate.z() - z0, 0.5 * a * t * t, 1e-9 * 0.5 * a * t * t);
}

// M dv/dt = L - M v / tau:  v = a tau (1 - e^(-t/tau)),  z = z0 + a tau t - a tau^2 (1 - e^(-t/tau)).
// Finding of the oracle tests: the plate's dashpot is first order in dt, not second. Both half
// kicks damp with the velocity they start from, so the closing kick uses v(t + dt/2) where the
// trapezoid needs v(t + dt); the velocity gains (dt^2 / 4 tau) dv/dt a step, i.e. the numerical plate
// runs on a clock fast by eps = dt / (4 tau):  z_num(t) - z(t) = eps (t v(t) - (z(t) - z0)) + O(dt^2).
// The test asserts that leading error (so it fails if the scheme changes, either way) and the
// convergence to the analytical motion. A trapezoidal (implicit) closing kick,
// v = (v_half + dt/2 (L - F) / M) / (1 + dt / (2 tau)), would make it second order.
TEST(PlateDrive, DashpotFollowsTheAnalyticalApproachToFirstOrder) {
  const double m = 1e-12, load = 3e-6, tau = 2e-7, z0 = 20e-6, t_end = 1e-6, a = load / m;
  double error[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = (k == 0 ? 1e-9 : 0.5e-9);
    UpperPlate plate(force_drive(m, 0.0, tau), z0, 0.0);
    double t = 0;
    while (t < t_end - 0.5 * dt) verlet_step(plate, t, dt, load);
    const double v = a * tau * (1 - std::exp(-t / tau));
    const double dz = a * tau * t - a * tau * tau * (1 - std::exp(-t / tau));
    EXPECT_NEAR(plate.velocity(), v, 1e-2 * a * tau) << "dt " << dt;
    error[k] = plate.z() - (z0 + dz);
    const double leading = dt / (4 * tau) * (t * v - dz);  // 1.44e-10 m at dt = 1 ns
    EXPECT_NEAR(error[k], leading, 0.02 * leading) << "dt " << dt;
  }
  EXPECT_NEAR(error[0] / error[1], 2.0, 0.05);  // first order
}

TEST(PlateDrive, ForceRampVelocityExactPositionWithTheSchemesError) {
  // M dv/dt = -k (t - t0):  v = -b s^2 / 2,  z = z0 - b s^3 / 6,  b = k / M,  s = t - t0.
  // The trapezoidal kicks are exact for a force linear in t; each drift misses -b dt^3 / 6,
  // so z_verlet - z_exact = b sum(dt^3) / 6 exactly.
  const double m = 1e-12, rate = 10.0, z0 = 20e-6, b = rate / m;
  UpperPlate plate(force_drive(m, rate, 0.0), z0, 0.0);
  double t = 0, dt3 = 0;
  for (int n = 0; n < 800; ++n) {
    const double dt = 1e-9 * (1.0 + 0.3 * std::cos(0.07 * n));
    verlet_step(plate, t, dt, 0.0);
    dt3 += dt * dt * dt;
  }
  EXPECT_NEAR(plate.velocity(), -b * t * t / 2, 1e-12 * b * t * t / 2);
  const double z = z0 - b * t * t * t / 6 + b * dt3 / 6;
  EXPECT_NEAR(plate.z(), z, 1e-9 * b * t * t * t / 6);
  EXPECT_GT(b * dt3 / 6, 1e-6 * b * t * t * t / 6);  // the scheme's term is resolved by the tolerance
}

TEST(PlateDrive, RampStartsAfterSettlingAndHoldsAtItsCap) {
  PlateParams params = force_drive(1e-12, 10.0, 0.0);
  params.max_force = 2e-5;
  const UpperPlate plate(params, 20e-6, 1e-6);
  EXPECT_EQ(plate.applied_force(0.5e-6), 0.0);
  EXPECT_DOUBLE_EQ(plate.applied_force(2e-6), 10.0 * 1e-6);
  EXPECT_DOUBLE_EQ(plate.applied_force(3e-6 + 1e-6), 2e-5);  // 10 N/s x 3 us = 3e-5 > cap
  PlateParams uncapped = force_drive(1e-12, 10.0, 0.0);
  EXPECT_DOUBLE_EQ(UpperPlate(uncapped, 0, 0).applied_force(1e-3), 1e-2);
  PlateParams displacement;
  EXPECT_EQ(UpperPlate(displacement, 0, 0).applied_force(1.0), 0.0);
}

// The same ramp in a whole Simulation: the plate 20 um above an empty shell feels no load;
// its trajectory is the analytical one plus the scheme's b sum(dt^3) / 6 over the adaptive steps.
TEST(PlateDrive, ForceDrivenPlateOfASimulationFollowsTheRamp) {
  Simulation sim(
      test::config_with({"lattice.spacing=1e-6", "capsule.outer_diameter=12e-6", "capsule.inner_diameter=8e-6",
                         "plates.width=16e-6", "fluid.enabled=false", "plates.drive=force", "plates.force_rate=10",
                         "plates.mass=1e-12", "plates.damping_time=0", "plates.clearance=20e-6",
                         "output.frame_interval=1e-5", "output.observable_interval=1e-6"}),
      test::kThreads);
  const double z0 = sim.upper_plate().z(), b = 10.0 / 1e-12;
  double dt3 = 0;
  for (int n = 0; n < 300; ++n) {
    const double dt = sim.dt();
    sim.step();
    dt3 += dt * dt * dt;
    ASSERT_EQ(sim.loads().upper, 0.0);
  }
  const double t = sim.time();
  EXPECT_NEAR(sim.upper_plate().velocity(), -b * t * t / 2, 1e-12 * b * t * t / 2);
  EXPECT_NEAR(sim.upper_plate().z(), z0 - b * t * t * t / 6 + b * dt3 / 6, 1e-9 * b * t * t * t / 6);
  // The plate particles move rigidly with it.
  const ParticleSystem& p = sim.particles();
  EXPECT_NEAR(p.position[p.upper_plate.begin].z(), sim.upper_plate().z(), 1e-15);
}
