// The no-slip part of the fluid-solid coupling alone (coupling/fluid_solid_coupling.hpp):
// the artificial viscosity of a fluid particle with a virtual particle that carries the
// solid's velocity, F_f = -m_f^2 Pi_fs grad_f W, against the hand-evaluated formula; zero
// for separating or co-moving pairs and with coupling.no_slip = false; the only difference
// between no-slip and free slip; and the plates' particles carrying the plate velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/fluid_solid_coupling.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

constexpr double kH = 1.1e-6, kRho0 = 900, kC0 = 1.1, kAlpha = 2.5, kB = 0.01, kMf = 9e-16;

// One fluid particle at the origin, one shell particle near it; density and pressure set by hand.
struct Interface {
  test::ManualSystem s;
  Interface() {
    s.p.add(Kind::Fluid, Vec3::Zero(), kMf);
    s.p.add(Kind::Shell, Vec3(0.6e-6, 0.2e-6, -0.1e-6), 2.7e-15);
    s.finish(kH);
  }
  // Fluid force of the coupling term (Eq. 12 off: epsilon = 0).
  Vec3 force(bool no_slip, double rho, double pressure) {
    SphFluid sph({kH, kRho0, kC0, kAlpha, kB, kMf}, test::kThreads);
    const RepulsivePair off(0.0, 1.1e-6, 12, 6);
    FluidSolidCoupling coupling(sph, off, no_slip);
    s.p.density[0] = rho;
    s.p.pressure[0] = pressure;
    s.zero();
    s.add(coupling);
    s.acc.reduce(s.p);
    EXPECT_LT((s.p.force[0] + s.p.force[1]).norm(), 1e-15 * s.p.force[0].norm() + 1e-300);  // action = reaction
    return s.p.force[0];
  }
};

// Hand evaluation: d = x_f - x_s, mu = h (v . d) / (r^2 + b h^2), Pi = -alpha (2 c0) mu / (2 rho)
// (the virtual particle takes rho_f), dW/dr = -315 / (4 pi h^4) q (1 - q)^2,
// F_f = -m_f^2 Pi dW/dr d / r.
Vec3 hand(const Vec3& d, const Vec3& v_rel, double rho) {
  const double r = d.norm(), q = r / kH, vd = v_rel.dot(d);
  if (vd >= 0) return Vec3::Zero();
  const double mu = kH * vd / (r * r + kB * kH * kH);
  const double pi = -kAlpha * 2 * kC0 * mu / (2 * rho);
  const double dw = -315.0 / (4 * M_PI * std::pow(kH, 4)) * q * (1 - q) * (1 - q);
  return -kMf * kMf * pi * dw / r * d;
}

}  // namespace

TEST(NoSlip, ViscousForceOfAnApproachingSolidMatchesTheFormula) {
  Interface x;
  x.s.vest[0] = Vec3(0.05, 0, 0);
  x.s.vest[1] = Vec3(-0.02, 0.01, 0);
  const Vec3 d = x.s.p.position[0] - x.s.p.position[1], v_rel = x.s.vest[0] - x.s.vest[1];
  ASSERT_LT(v_rel.dot(d), 0.0);  // approaching
  const Vec3 expected = hand(d, v_rel, 950.0);
  const Vec3 f = x.force(true, 950.0, 0.0);  // P = 0: the viscous part alone
  EXPECT_GT(expected.norm(), 0.0);
  EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm()) << f.transpose() << " vs " << expected.transpose();
  EXPECT_LT(f.dot(v_rel), 0.0);  // it removes relative velocity
  // Free slip: nothing.
  EXPECT_EQ(x.force(false, 950.0, 0.0), Vec3::Zero());
}

TEST(NoSlip, NoViscousForceWhenSeparatingOrMovingTogether) {
  Interface x;
  x.s.vest[0] = Vec3(-0.05, 0, 0);  // moving away from the solid
  x.s.vest[1] = Vec3(0.02, -0.01, 0);
  ASSERT_GT((x.s.vest[0] - x.s.vest[1]).dot(x.s.p.position[0] - x.s.p.position[1]), 0.0);
  EXPECT_EQ(x.force(true, 950.0, 0.0), Vec3::Zero());
  // Fluid and solid in the same motion: Galilean invariance, no drag.
  x.s.vest[0] = x.s.vest[1] = Vec3(0.3, -0.7, 0.2);
  EXPECT_EQ(x.force(true, 950.0, 0.0), Vec3::Zero());
}

TEST(NoSlip, IsTheOnlyDifferenceFromFreeSlip) {
  Interface x;
  x.s.vest[0] = Vec3(0.02, 0.03, -0.01);
  x.s.vest[1] = Vec3(-0.04, 0.0, 0.02);
  const double rho = 912.0, pressure = 250.0;
  const Vec3 d = x.s.p.position[0] - x.s.p.position[1];
  const Vec3 viscous = hand(d, x.s.vest[0] - x.s.vest[1], rho);
  ASSERT_GT(viscous.norm(), 0.0);
  const Vec3 no_slip = x.force(true, rho, pressure), free_slip = x.force(false, rho, pressure);
  // The pressure part is -m_f^2 P / rho^2 grad W, common to both.
  const double r = d.norm(), q = r / kH;
  const Vec3 press =
      -kMf * kMf * pressure / (rho * rho) * (-315.0 / (4 * M_PI * std::pow(kH, 4)) * q * (1 - q) * (1 - q)) / r * d;
  EXPECT_LT((free_slip - press).norm(), 1e-12 * press.norm());
  EXPECT_LT((no_slip - free_slip - viscous).norm(), 1e-12 * (press.norm() + viscous.norm()));
}

// The virtual particles of the plates move with them: the upper plate's particles carry its
// velocity into the viscous terms, the lower plate's are at rest.
TEST(NoSlip, PlateParticlesCarryThePlateVelocity) {
  Simulation sim(test::config_with({"lattice.spacing=1e-6", "capsule.outer_diameter=12e-6",
                                    "capsule.inner_diameter=8e-6", "plates.width=16e-6", "plates.speed=0.25",
                                    "output.frame_interval=1e-5", "output.observable_interval=1e-6"}),
                 test::kThreads);
  sim.step();
  const ParticleSystem& p = sim.particles();
  for (auto i = p.upper_plate.begin; i < p.upper_plate.end; ++i)
    ASSERT_EQ(sim.velocity_estimate()[i], Vec3(0, 0, -0.25)) << "upper plate particle " << i;
  for (auto i = p.lower_plate.begin; i < p.lower_plate.end; ++i)
    ASSERT_EQ(sim.velocity_estimate()[i], Vec3::Zero()) << "lower plate particle " << i;
}
