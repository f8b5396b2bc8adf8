// Plate drives (plates/upper_plate.hpp) and the two plate models.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

TEST(DisplacementDrive, PlateMovesAtExactlyTheSetSpeed) {
  Simulation sim(test::config_with(test::coarse({"fluid.enabled=false", "plates.speed=0.37"})), test::kThreads);
  const double z0 = sim.upper_plate().z();
  for (int k = 0; k < 300; ++k) {
    sim.step();
    const double expected = z0 - 0.37 * sim.time();
    ASSERT_NEAR(sim.upper_plate().z(), expected, 1e-15 * std::abs(z0)) << "step " << k;
    ASSERT_DOUBLE_EQ(sim.upper_plate().velocity(), -0.37);
  }
}

TEST(DisplacementDrive, PlateParticlesMoveRigidlyWithThePlate) {
  Simulation sim(test::config_with(test::coarse({"fluid.enabled=false", "plates.layers=2"})), test::kThreads);
  const ParticleSystem& p = sim.particles();
  const std::vector<Vec3> start(p.position.begin(), p.position.end());
  for (int k = 0; k < 50; ++k) sim.step();
  const double shift = sim.upper_plate().z() - start[p.upper_plate.begin].z();
  EXPECT_LT(shift, 0.0);
  for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i) {
    EXPECT_NEAR(p.position[i].z() - start[i].z(), shift, 1e-18);
    EXPECT_EQ(p.position[i].x(), start[i].x());
  }
  for (auto i = p.lower_plate.begin; i < p.lower_plate.end; ++i) EXPECT_EQ(p.position[i], start[i]);
}

TEST(ForceDrive, PlateReachesForceBalanceWithTheCapsule) {
  // Empty coarse shell, analytic walls; the applied force ramps to 20 uN and
  // holds. The damped plate must come to rest where the capsule's load
  // balances it: mean load over the last 10 us within 2 % of 20 uN.
  const double target = 2e-5;
  Simulation sim(test::config_with(test::coarse({"fluid.enabled=false", "plates.model=wall", "plates.drive=force",
                                                 "plates.force_rate=2", "plates.max_force=2e-5", "plates.mass=1e-12",
                                                 "plates.damping_time=2e-6"})),
                 test::kThreads);
  double sum = 0;
  int n = 0;
  while (sim.time() < 8e-5) {
    sim.step();
    if (sim.time() > 7e-5) {
      sum += sim.loads().upper;
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, target, 0.02 * target);
  EXPECT_GT(sim.displacement(), 0.0);
}

namespace {

constexpr double kSample = 0.0025;  // displacement between samples (fraction of H0)

// Force at fixed displacements of a coarse empty-shell compression to 30 %.
std::vector<double> curve(const std::string& model) {
  Simulation sim(test::config_with(test::coarse(
                     {"fluid.enabled=false", "plates.model=" + model, "plates.speed=0.1", "run.end_displacement=0.3"})),
                 test::kThreads);
  std::vector<double> f;
  while (sim.stop_reason().empty()) {
    sim.step();
    if (sim.displacement() >= kSample * double(f.size() + 1)) f.push_back(sim.loads().upper);
  }
  return f;
}

std::vector<double> moving_average(const std::vector<double>& f, std::size_t window) {
  std::vector<double> out;
  for (std::size_t k = 0; k + window <= f.size(); ++k) {
    double s = 0;
    for (std::size_t j = 0; j < window; ++j) s += f[k + j];
    out.push_back(s / double(window));
  }
  return out;
}

}  // namespace

// The particle plate is corrugated (sigma = 1.1 dL) and gives the shell
// stick-slip jumps that the frictionless analytic wall does not; with the
// undamped shell both curves are noisy, and the noise is chaotic (it changes
// with the summation order). So the curves are compared as energy and as a
// smoothed force. Measured over plate speeds 0.08, 0.1 and 0.12 m/s on this
// case: work ratio 0.86 to 1.04, smoothed difference 15 % to 26 % of the
// peak. Tolerances: the work done up to 30 % displacement within 15 %, the
// force averaged over 4 % displacement windows within 30 % of the peak.
TEST(PlateModels, ParticlePlatesAndAnalyticWallsGiveTheSameCurve) {
  const std::vector<double> particles = curve("particles"), walls = curve("wall");
  const std::size_t n = std::min(particles.size(), walls.size());
  ASSERT_GE(n, 115u);
  double work_p = 0, work_w = 0, peak = 0;
  for (std::size_t k = 1; k < n; ++k) {
    work_p += 0.5 * (particles[k] + particles[k - 1]) * kSample;
    work_w += 0.5 * (walls[k] + walls[k - 1]) * kSample;
    peak = std::max(peak, particles[k]);
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_NEAR(work_p / work_w, 1.0, 0.15);
  const auto sp = moving_average({particles.begin(), particles.begin() + n}, 16);
  const auto sw = moving_average({walls.begin(), walls.begin() + n}, 16);
  double worst = 0;
  for (std::size_t k = 0; k < sp.size(); ++k) worst = std::max(worst, std::abs(sp[k] - sw[k]));
  EXPECT_LT(worst, 0.30 * peak) << "peak " << peak << " N";
}

TEST(Settling, GravityActsAndThePlateWaitsUntilTheStageEnds) {
  // A strong gravity (1e6 m/s^2) so that 5 us of settling moves the fluid visibly.
  Simulation sim(test::config_with(test::coarse({"settle.gravity=1e6", "settle.duration=5e-6", "plates.speed=1"})),
                 test::kThreads);
  const ParticleSystem& p = sim.particles();
  auto fluid_z = [&] {
    double z = 0;
    for (auto i = p.fluid.begin; i < p.fluid.end; ++i) z += p.position[i].z();
    return z / double(p.fluid.size());
  };
  const double z_plate = sim.upper_plate().z(), z0 = fluid_z();
  while (true) {
    sim.step();
    if (sim.time() > 5e-6) break;  // this step crossed the end of the stage
    ASSERT_EQ(sim.upper_plate().z(), z_plate);
    ASSERT_EQ(sim.displacement(), 0.0);
  }
  // Free fall would move it 0.5 g t^2 = 12.5 um; the shell holds it back, but it must sink.
  EXPECT_LT(fluid_z(), z0 - 0.05e-6);
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_LT(sim.upper_plate().z(), z_plate);
  EXPECT_NEAR(sim.upper_plate().velocity(), -1.0, 1e-12);
}
