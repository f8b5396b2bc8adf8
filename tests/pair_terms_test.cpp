// Each pair and bond term alone: F = -dU/dr by central differences, and
// Newton's third law (the forces of a term on a closed set sum to zero).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/fluid_solid_coupling.hpp"
#include "lsm/bilinear_bond.hpp"
#include "lsm/harmonic_bond.hpp"
#include "repulsion/repulsive_pair.hpp"
#include "repulsion/repulsive_wall.hpp"
#include "repulsion/shell_plate_repulsion.hpp"
#include "sph/fluid_force_term.hpp"
#include "sph/sph_fluid.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

double central(const std::function<double(double)>& u, double r, double e) { return (u(r + e) - u(r - e)) / (2 * e); }

}  // namespace

TEST(HarmonicBond, ForceIsMinusEnergyGradient) {
  const HarmonicBond bond{4.67};
  const double r0 = 1.07e-6;
  for (double r : {0.8 * r0, 0.99 * r0, 1.1 * r0, 1.3 * r0}) {
    const double fd = -central([&](double x) { return bond.energy(x, r0); }, r, 1e-12);
    EXPECT_NEAR(bond.force_over_r(r, r0) * r, fd, 1e-6 * std::abs(fd) + 1e-15);
  }
  EXPECT_DOUBLE_EQ(bond.energy(2 * r0, r0), 4.67 * r0 * r0);  // U = kb (r - r0)^2, no 1/2
}

// lsm/bilinear_bond.hpp: force = -dU/dr on every branch, harmonic below r_s,
// continuous force at r_s and r_b (no jump when the bond breaks), and the
// work to break kb x_s (x_s + L), the area under the force curve.
TEST(BilinearBond, ForceIsMinusEnergyGradientAndContinuous) {
  const double kb = 4.67, r0 = 1.07e-6;
  const BilinearBond bond{kb, 1.1, 1.3};
  const HarmonicBond harmonic{kb};
  const double rs = 1.1 * r0, rb = 1.3 * r0, xs = rs - r0, l = rb - rs;
  for (double r : {0.8 * r0, 0.99 * r0, 1.05 * r0, 1.15 * r0, 1.2 * r0, 1.29 * r0}) {
    const double fd = -central([&](double x) { return bond.energy(x, r0); }, r, 1e-13);
    EXPECT_NEAR(bond.force_over_r(r, r0) * r, fd, 1e-6 * std::abs(fd)) << "r/r0 = " << r / r0;
  }
  for (double r : {0.9 * r0, 1.05 * r0}) {
    EXPECT_EQ(bond.force_over_r(r, r0), harmonic.force_over_r(r, r0));
    EXPECT_EQ(bond.energy(r, r0), harmonic.energy(r, r0));
    EXPECT_EQ(bond.stiffness(r, r0), 2 * kb);
  }
  const double peak = -2 * kb * xs;  // force (negative: pulling) at r_s
  EXPECT_NEAR(bond.force_over_r(rs * (1 + 1e-12), r0) * rs, peak, 1e-9 * std::abs(peak));
  EXPECT_NEAR(bond.force_over_r(rb * (1 - 1e-9), r0) * rb, 0.0, 1e-7 * std::abs(peak));
  EXPECT_EQ(bond.force_over_r(rb * 1.01, r0), 0.0);
  EXPECT_NEAR(bond.energy(rb, r0), kb * xs * (xs + l), 1e-12 * kb * xs * xs);
  // Area under the tension curve from r0 to r_b (trapezoids; exact for piecewise-linear forces).
  double work = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double a = r0 + (rb - r0) * k / n, b = r0 + (rb - r0) * (k + 1) / n;
    work -= 0.5 * (bond.force_over_r(a, r0) * a + bond.force_over_r(b, r0) * b) * (b - a);
  }
  EXPECT_NEAR(work, bond.energy(rb, r0), 1e-6 * work);
  EXPECT_NEAR(bond.stiffness(1.2 * r0, r0), 2 * kb * xs / l, 1e-12 * kb);
}

TEST(RepulsivePair, ForceIsMinusEnergyGradientForEachExponentPair) {
  const double sigma = 1.177e-6;
  for (auto [a, b] : {std::pair{12.0, 6.0}, std::pair{4.0, 2.0}, std::pair{1.0, 0.0}, std::pair{7.5, 3.2}}) {
    const RepulsivePair rep(5e-15, sigma, a, b);
    for (double s : {0.6, 0.8, 0.95, 0.999}) {
      const double r = s * sigma;
      const double fd = -central([&](double x) { return rep.energy(x); }, r, 1e-6 * r);
      EXPECT_NEAR(rep.force(r), fd, 1e-6 * std::abs(fd)) << a << "/" << b << " at " << s;
      EXPECT_GT(rep.force(r), 0.0);  // repulsive everywhere inside sigma
      const double fd2 = central([&](double x) { return -rep.force(x); }, r, 1e-6 * r);
      EXPECT_NEAR(rep.stiffness(r), fd2, 1e-5 * std::abs(fd2));
    }
    EXPECT_EQ(rep.force(sigma), 0.0);
    EXPECT_EQ(rep.energy(1.01 * sigma), 0.0);
  }
}

// Eq. 12 as printed drops its force from eps (a - b) / sigma to 0 at sigma; the
// opt-in shifted form (repulsion.shift_force) subtracts that force, so force and
// energy are continuous there, and stays a conservative, repulsive, >= 0 law.
TEST(RepulsivePair, ShiftedForceRemovesTheJumpAtSigma) {
  const double sigma = 1.177e-6, eps = 5e-15;
  for (auto [a, b] : {std::pair{12.0, 6.0}, std::pair{4.0, 2.0}, std::pair{1.0, 0.0}, std::pair{7.5, 3.2}}) {
    const RepulsivePair paper(eps, sigma, a, b), shifted(eps, sigma, a, b, true);
    const double jump = eps * (a - b) / sigma, inside = sigma * (1 - 1e-9);
    EXPECT_NEAR(paper.force(inside), jump, 1e-7 * jump) << a << "/" << b;  // the printed form's jump
    EXPECT_DOUBLE_EQ(paper.force_jump(), jump);
    EXPECT_LT(std::abs(shifted.force(inside)), 1e-7 * jump) << a << "/" << b;
    EXPECT_LT(std::abs(shifted.energy(inside)), 1e-15 * jump * sigma);
    EXPECT_EQ(shifted.force_jump(), 0.0);
    EXPECT_EQ(shifted.force(sigma), 0.0);
    EXPECT_EQ(shifted.energy(sigma), 0.0);
    for (double s : {0.6, 0.8, 0.95, 0.999}) {
      const double r = s * sigma;
      EXPECT_NEAR(shifted.force(r), paper.force(r) - jump, 1e-9 * paper.force(r));
      const double fd = -central([&](double x) { return shifted.energy(x); }, r, 1e-6 * r);
      EXPECT_NEAR(shifted.force(r), fd, 1e-6 * std::abs(fd)) << a << "/" << b << " at " << s;
      EXPECT_GT(shifted.force(r), 0.0);
      EXPECT_GT(shifted.energy(r), 0.0);
      EXPECT_DOUBLE_EQ(shifted.stiffness(r), paper.stiffness(r));
    }
  }
  // The default scene keeps the printed form.
  EXPECT_FALSE(test::config_with({}).repulsion.shift_force);
  EXPECT_TRUE(test::config_with({"repulsion.shift_force=true"}).repulsion.shift_force);
}

TEST(RepulsiveWall, IsThePairLawAtTheNormalDistance) {
  const double sigma = 1.177e-6;
  const RepulsivePair pair(5e-15, sigma, 12, 6);
  const RepulsiveWall wall(pair);
  for (double s : {0.5, 0.7, 0.9, 0.99}) {
    const double d = s * sigma;
    const double fd = -central([&](double x) { return wall.energy(x); }, d, 1e-6 * d);
    EXPECT_NEAR(wall.force(d), fd, 1e-5 * std::abs(fd));
    EXPECT_EQ(wall.force(d), pair.force(d));
  }
  EXPECT_EQ(wall.force(sigma), 0.0);
}

namespace {

// Fluid cluster with a few solid particles: for the SPH and coupling tests.
test::ManualSystem cluster(unsigned seed, double dl, int n_fluid, int n_shell) {
  test::ManualSystem s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double m = 1e-15;
  for (int k = 0; k < n_fluid; ++k) s.p.add(Kind::Fluid, Vec3(u(rng), u(rng), u(rng)) * 1.5 * dl, m);
  for (int k = 0; k < n_shell; ++k) s.p.add(Kind::Shell, Vec3(u(rng), u(rng), u(rng)) * 1.5 * dl, m);
  return s;
}

// Internal energy of the weakly compressible fluid, sum m e(rho) with
// de/drho = P/rho^2, e = B (rho^6 / (6 rho0^7) + 1/rho).
double fluid_energy(test::ManualSystem& s, SphFluid& sph) {
  ForceContext ctx{s.p, s.vest, s.lists, s.no_bonds, 0, 0};
  sph.compute_density(ctx);
  const double b = sph.eos().B(), rho0 = sph.eos().rest_density();
  double e = 0;
  for (auto i = s.p.fluid.begin; i < s.p.fluid.end; ++i) {
    const double rho = s.p.density[i];
    e += sph.fluid_mass() * b * (std::pow(rho, 6) / (6 * std::pow(rho0, 7)) + 1.0 / rho);
  }
  return e;
}

}  // namespace

TEST(SphFluid, PressureForceIsMinusGradientOfInternalEnergy) {
  const double dl = 1e-6, h = 1.6 * dl;
  test::ManualSystem s = cluster(7, dl, 12, 0);
  s.finish(h);
  SphFluid sph({h, 900.0, 5.0, 0.0, 0.01, 1e-15}, test::kThreads);
  ForceContext ctx{s.p, s.vest, s.lists, s.no_bonds, 0, 0};
  s.zero();
  sph.compute_density(ctx);
  FluidForceTerm term(sph);
  s.add(term);
  s.acc.reduce(s.p);
  const std::vector<Vec3> force = s.p.force;
  Vec3 total = Vec3::Zero();
  for (const auto& f : force) total += f;
  for (std::uint32_t i = 0; i < 4; ++i)
    for (int d = 0; d < 3; ++d) {
      const double e = 1e-5 * dl, x0 = s.p.position[i][d];
      s.p.position[i][d] = x0 + e;
      const double up = fluid_energy(s, sph);
      s.p.position[i][d] = x0 - e;
      const double down = fluid_energy(s, sph);
      s.p.position[i][d] = x0;
      const double fd = -(up - down) / (2 * e);
      EXPECT_NEAR(force[i][d], fd, 1e-5 * force[i].norm() + 1e-30) << "particle " << i << " axis " << d;
    }
  EXPECT_LT(total.norm(), 1e-12 * force[0].norm() + 1e-30);  // Newton's third law
}

TEST(SphFluid, ViscosityConservesMomentumAndDamps) {
  const double dl = 1e-6, h = 1.6 * dl;
  test::ManualSystem s = cluster(3, dl, 20, 0);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 0.1);
  s.finish(h);
  for (auto& v : s.vest) v = Vec3(g(rng), g(rng), g(rng));
  ForceContext ctx{s.p, s.vest, s.lists, s.no_bonds, 0, 0};
  // The viscous part alone: the forces with alpha = 7 minus those with alpha = 0 (same
  // pressures; the force pass reads the density pass's P / rho^2, so the pressure cannot
  // be edited in between).
  auto forces = [&](double alpha) {
    SphFluid sph({h, 900.0, 1.0, alpha, 0.01, 1e-15}, test::kThreads);
    s.zero();
    sph.compute_density(ctx);
    FluidForceTerm term(sph);
    s.add(term);
    s.acc.reduce(s.p);
    return s.p.force;
  };
  const std::vector<Vec3> pressure_only = forces(0.0), with_viscosity = forces(7.0);
  Vec3 total = Vec3::Zero();
  double power = 0, scale = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const Vec3 f = with_viscosity[i] - pressure_only[i];
    total += f;
    power += f.dot(s.vest[i]);
    scale += f.norm();
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-12 * scale);
  EXPECT_LT(power, 0.0);  // dissipative: removes kinetic energy
}

TEST(FluidSolidCoupling, NewtonsThirdLawAcrossTheInterface) {
  const double dl = 1e-6, h = 1.6 * dl;
  test::ManualSystem s = cluster(11, dl, 15, 15);
  s.finish(h);
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 0.1);
  for (auto& v : s.vest) v = Vec3(g(rng), g(rng), g(rng));
  SphFluid sph({h, 900.0, 5.0, 3.0, 0.01, 1e-15}, test::kThreads);
  const RepulsivePair rep(5e-15, 1.1 * dl, 12, 6);
  FluidSolidCoupling coupling(sph, rep, true);
  ForceContext ctx{s.p, s.vest, s.lists, s.no_bonds, 0, 0};
  s.zero();
  sph.compute_density(ctx);
  s.add(coupling);
  s.acc.reduce(s.p);
  Vec3 total = Vec3::Zero();
  double scale = 0;
  for (const auto& f : s.p.force) {
    total += f;
    scale += f.norm();
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-12 * scale);
}

TEST(ShellPlateRepulsion, ForceIsMinusEnergyGradient) {
  const double dl = 1e-6, sigma = 1.1 * dl;
  test::ManualSystem s;
  s.p.add(Kind::Shell, Vec3(0.1 * dl, -0.2 * dl, 0.9 * dl), 1e-15);
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) s.p.add(Kind::LowerPlate, Vec3(i * dl, j * dl, 0), 1e-15);
  s.finish(sigma);
  s.acc.track_energy = true;
  const RepulsivePair rep(5e-15, sigma, 12, 6);
  auto energy = [&]() {
    s.zero();
    s.lists.build(s.p);
    ShellPlateRepulsion term(rep);
    s.add(term);
    s.acc.reduce(s.p);
    return s.acc.potential_energy;
  };
  energy();
  const Vec3 f = s.p.force[0];
  Vec3 total = Vec3::Zero();
  for (const auto& fi : s.p.force) total += fi;
  for (int d = 0; d < 3; ++d) {
    const double e = 1e-6 * dl, x0 = s.p.position[0][d];
    s.p.position[0][d] = x0 + e;
    const double up = energy();
    s.p.position[0][d] = x0 - e;
    const double down = energy();
    s.p.position[0][d] = x0;
    EXPECT_NEAR(f[d], -(up - down) / (2 * e), 1e-5 * f.norm()) << "axis " << d;
  }
  EXPECT_GT(f.z(), 0.0);
  EXPECT_LT(total.norm(), 1e-12 * f.norm());
}
