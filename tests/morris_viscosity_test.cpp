// Morris's laminar viscosity (fluid.viscosity_law = morris, sph/morris_viscosity.hpp) through
// the fluid-fluid term and the no-slip part of the fluid-solid coupling, each term alone:
//   F_i = m_i m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad_i W) / (r_ij^2 + b h^2) v_ij,  F_j = -F_i
// the pair force against the formula, Newton III and momentum, no force for a rigid
// translation, the decay of a periodic shear wave against exp(-nu k^2 t), and the viscous
// dt bound 0.125 h^2 rho0 / mu.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "coupling/fluid_solid_coupling.hpp"
#include "sph/fluid_force_term.hpp"
#include "sph/sph_fluid.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

constexpr double kRho0 = 900.0;  // kg/m^3
constexpr double kMu = 1e-3;     // Pa s, the paper's liquid
constexpr double kB = 0.01;      // -, the guard b of b h^2

// c0 = 0 gives B = 0, no pressure anywhere: the term's force is the viscosity alone.
SphParams morris_params(double h, double m, double c0 = 0.0) {
  SphParams s{h, kRho0, c0, 0.0, kB, m};
  s.viscosity_law = ViscosityLaw::Morris;
  s.dynamic_viscosity = kMu;
  return s;
}

// The force on every particle of `s` from `term` after a density pass.
std::vector<Vec3> forces(test::ManualSystem& s, SphFluid& sph, ForceTerm& term) {
  s.zero();
  sph.compute_density(s.context());
  s.add(term);
  s.acc.reduce(s.p);
  return s.p.force;
}

// The pair force as the header writes it, N on i.
Vec3 morris_force(double m, double h, double r, const Vec3& v_ij, double rho_i, double rho_j) {
  const double g = LucyKernel(h).gradient_over_r(r);
  return m * m * 2 * kMu / (rho_i * rho_j) * (r * r * g) / (r * r + kB * h * h) * v_ij;
}

}  // namespace

// One pair, approaching and sliding at once: the force is the formula, along -v_ij (not along
// r_ij: a pure sliding pair feels it too), and equal and opposite on the two particles.
TEST(MorrisViscosity, PairForceIsTheFormulaAlongTheRelativeVelocity) {
  const double dl = 1.07e-6, h = 1.1 * dl, m = 6.6e-16;
  for (double r : {0.5 * dl, 0.8 * dl, 1.05 * dl}) {
    test::ManualSystem s;
    s.p.add(Kind::Fluid, Vec3(0, 0, 0), m);
    s.p.add(Kind::Fluid, Vec3(r, 0, 0), m);
    s.finish(h);
    SphFluid sph(morris_params(h, m, 1.1), test::kThreads);
    FluidForceTerm term(sph);
    for (const Vec3& v : {Vec3(-0.03, 0.05, -0.02), Vec3(0, 0.04, 0)}) {  // approaching and sliding; sliding only
      s.vest = {Vec3::Zero(), Vec3::Zero()};
      const std::vector<Vec3> at_rest = forces(s, sph, term);
      s.vest = {v, Vec3::Zero()};
      const std::vector<Vec3> moving = forces(s, sph, term);
      EXPECT_EQ(moving[0], -moving[1]) << "Newton III, r = " << r / dl << " dL";
      const Vec3 visc = moving[0] - at_rest[0];
      const Vec3 expected = morris_force(m, h, r, v, s.p.density[0], s.p.density[1]);
      // 1e-9: the pressure parts of the two evaluations cancel exactly (same positions), only rounding remains.
      EXPECT_LT((visc - expected).norm(), 1e-9 * expected.norm()) << "r = " << r / dl << " dL";
      EXPECT_LT(visc.dot(v), 0.0) << "the force must oppose the relative velocity";
      EXPECT_LT(visc.cross(v).norm(), 1e-12 * visc.norm() * v.norm()) << "along v_ij";
    }
  }
}

// A jittered block of fluid with random velocities: the viscous forces sum to zero (momentum), a
// rigid translation feels exactly none, and adding a uniform flow changes no force (Galilean).
TEST(MorrisViscosity, ConservesMomentumAndIgnoresUniformFlow) {
  const double dl = 1e-6, h = 2.0 * dl, m = kRho0 * dl * dl * dl;
  test::ManualSystem s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2 * dl, 0.2 * dl), speed(-0.1, 0.1);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        s.p.add(Kind::Fluid, Vec3(i * dl + jitter(rng), j * dl + jitter(rng), k * dl + jitter(rng)), m);
  s.finish(h);
  SphFluid sph(morris_params(h, m), test::kThreads);
  FluidForceTerm term(sph);
  const std::size_t n = s.p.size();
  std::vector<Vec3> v(n);
  for (auto& x : v) x = Vec3(speed(rng), speed(rng), speed(rng));

  s.vest = v;
  const std::vector<Vec3> f = forces(s, sph, term);
  Vec3 total = Vec3::Zero();
  double scale = 0;
  for (const Vec3& x : f) {
    total += x;
    scale += x.norm();
  }
  ASSERT_GT(scale, 0.0);
  // Each pair adds +f and -f: the sum is zero up to the rounding of ~n additions (1e-16 each).
  EXPECT_LT(total.norm(), 1e-13 * scale) << "momentum";

  const Vec3 u(0.3, -0.2, 0.1);  // m/s
  s.vest.assign(n, u);
  for (const Vec3& x : forces(s, sph, term)) EXPECT_EQ(x, Vec3::Zero()) << "rigid translation";

  for (std::size_t i = 0; i < n; ++i) s.vest[i] = v[i] + u;
  const std::vector<Vec3> shifted = forces(s, sph, term);
  // 1e-12 of the summed |F|: v_i + u - (v_j + u) rounds differently from v_i - v_j (1e-16 relative each).
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_LT((shifted[i] - f[i]).norm(), 1e-12 * scale) << "uniform flow, particle " << i;
}

// The no-slip part of the coupling (paper/DEVIATIONS.md D69): a fluid particle moving past a
// solid particle feels Morris's force with the virtual particle's mass, viscosity and density
// taken as its own; none when both move together, none with free slip; Newton III exactly.
TEST(MorrisViscosity, CouplingNoSlipIsTheMorrisForceAgainstTheSolidsVelocity) {
  const double dl = 1.07e-6, h = 1.1 * dl, m = 6.6e-16, r = 0.9 * dl;
  const RepulsivePair no_repulsion(0.0, dl, 12, 6, false);
  for (bool no_slip : {true, false}) {
    test::ManualSystem s;
    s.p.add(Kind::Fluid, Vec3(0, 0, 0), m);
    s.p.add(Kind::Shell, Vec3(0, r, 0), 2.7e-15);
    s.finish(h);
    SphFluid sph(morris_params(h, m, 1.1), test::kThreads);
    FluidSolidCoupling term(sph, no_repulsion, no_slip);
    const Vec3 v(0.05, -0.01, 0.02), w(-0.01, 0.0, 0.03);  // m/s, fluid and solid
    s.vest = {w, w};
    const std::vector<Vec3> together = forces(s, sph, term);
    s.vest = {v + w, w};
    const std::vector<Vec3> moving = forces(s, sph, term);
    EXPECT_EQ(moving[0], -moving[1]) << "Newton III";
    const Vec3 visc = moving[0] - together[0];
    if (!no_slip) {
      EXPECT_EQ(visc, Vec3::Zero()) << "free slip";
      continue;
    }
    const double rho = s.p.density[0];
    const Vec3 expected = morris_force(m, h, r, (v + w) - w, rho, rho);
    EXPECT_LT((visc - expected).norm(), 1e-9 * expected.norm());
    EXPECT_LT(visc.dot(v), 0.0);
  }
}

namespace {

// A shear wave v_x = A sin(2 pi y / L) in a box periodic in x, y and z, by images: the real
// particles sit on a simple-cubic lattice (nx x ny x nz sites of spacing dl), the images of those
// within `halo` of the box are added as fluid particles of the same mass whose position,
// velocity and density are copied from their originals before each force pass. A real particle
// then sees every neighbour the periodic box gives it; the forces on the images are discarded.
// No pressure (c0 = 0), so the velocity stays along x and the y of every particle stays put.
// Explicit Euler with dt = 0.1 of the viscous bound (its rate error, lambda dt / 2, is 1e-3).
// Returns the measured decay rate of the wave's amplitude over `decay_times` 1 / (nu k^2), 1/s.
double shear_wave_rate(double support_ratio, int ny, double decay_times) {
  const double dl = 1e-6, h = support_ratio * dl, m = kRho0 * dl * dl * dl;
  const int nx = 4, nz = 4;
  const Vec3 box(nx * dl, ny * dl, nz * dl);
  const double k = 2 * M_PI / box.y(), nu = kMu / kRho0, amplitude = 1e-4;  // m/s: displacements << dl
  test::ManualSystem s;
  std::vector<std::uint32_t> origin;  // of each particle: itself (real) or the real one it images
  std::vector<Vec3> offset;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (int iz = 0; iz < nz; ++iz) {
        origin.push_back(static_cast<std::uint32_t>(origin.size()));
        offset.push_back(Vec3::Zero());
        s.p.add(Kind::Fluid, Vec3((ix + 0.5) * dl, (iy + 0.5) * dl, (iz + 0.5) * dl), m);
      }
  const auto real = static_cast<std::uint32_t>(origin.size());
  const double halo = h + dl;
  for (std::uint32_t i = 0; i < real; ++i)
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          if (a == 0 && b == 0 && c == 0) continue;
          const Vec3 shift(a * box.x(), b * box.y(), c * box.z());
          const Vec3 x = s.p.position[i] + shift;
          bool near = true;
          for (int d = 0; d < 3; ++d) near = near && x[d] > -halo && x[d] < box[d] + halo;
          if (!near) continue;
          origin.push_back(i);
          offset.push_back(shift);
          s.p.add(Kind::Fluid, x, m);
        }
  s.finish(h, 2 * box.maxCoeff());
  SphFluid sph(morris_params(h, m), test::kThreads);
  FluidForceTerm term(sph);
  const std::size_t n = s.p.size();
  for (std::uint32_t i = 0; i < real; ++i) s.p.velocity[i] = Vec3(amplitude * std::sin(k * s.p.position[i].y()), 0, 0);
  const auto wave_amplitude = [&] {
    double sum = 0;
    for (std::uint32_t i = 0; i < real; ++i) sum += s.p.velocity[i].x() * std::sin(k * s.p.position[i].y());
    return 2.0 * sum / real;
  };
  const double a0 = wave_amplitude();
  const double dt = 0.1 * h * h / (8 * nu), t_end = decay_times / (nu * k * k);
  const long steps = std::lround(t_end / dt);
  for (long step = 0; step < steps; ++step) {
    for (std::size_t i = real; i < n; ++i) {
      s.p.position[i] = s.p.position[origin[i]] + offset[i];
      s.p.velocity[i] = s.p.velocity[origin[i]];
    }
    s.vest = s.p.velocity;
    s.zero();
    sph.compute_density(s.context());
    for (std::size_t i = real; i < n; ++i) s.p.density[i] = s.p.density[origin[i]];
    s.add(term);
    s.acc.reduce(s.p);
    for (std::uint32_t i = 0; i < real; ++i) {
      s.p.velocity[i] += dt / m * s.p.force[i];
      s.p.position[i] += dt * s.p.velocity[i];
    }
  }
  // The lists were built once: every particle must have stayed well inside half the skin.
  double moved = 0;
  for (std::uint32_t i = 0; i < real; ++i) {
    const std::uint32_t ix = i / static_cast<std::uint32_t>(ny * nz);  // the lattice column i started in
    moved = std::max(moved, std::abs(s.p.position[i].x() - (ix + 0.5) * dl));
  }
  EXPECT_LT(moved, 0.01 * h);
  return std::log(a0 / wave_amplitude()) / (double(steps) * dt);
}

}  // namespace

// The continuum rate nu k^2 (nu = mu / rho0), at h = 2 dL and 32 sites per wavelength, over half a
// decay time. Tolerance 5 %: Morris's sum over the lattice falls short of the continuum operator
// at this resolution (the b h^2 guard and k h = 0.39: 1.7 % low by the lattice sum of the pair
// formula for a sine wave, sum_j (m / rho^2) 2 mu (-r g / (r^2 + b h^2)) r (1 - cos k y_j) against
// mu k^2 / rho), plus 0.1 % from explicit Euler; 5 % leaves room for neither more.
TEST(MorrisViscosity, ShearWaveDecaysAtNuKSquared) {
  const double dl = 1e-6, k = 2 * M_PI / (32 * dl), nu = kMu / kRho0;
  const double rate = shear_wave_rate(2.0, 32, 0.5);
  EXPECT_NEAR(rate / (nu * k * k), 1.0, 0.05) << "measured " << rate << " 1/s, theory " << nu * k * k << " 1/s";
  std::printf("h = 2 dL: measured rate %.6g 1/s, nu k^2 %.6g 1/s, ratio %.4f\n", rate, nu * k * k, rate / (nu * k * k));
}

// At the paper's support h = 1.1 dL only the six nearest neighbours (at q = 1 / 1.1) lie within
// h, where dW/dr is small: Morris's law then gives a fraction of the viscosity mu stands for.
// The rate of the same wave against the lattice sum written out for that case (the two
// neighbours along y, at distance dl, carry the wave's variation; the density sum has the self
// term and six neighbours): 1 % (explicit Euler 0.1 %, the guard and kernel as in the header).
TEST(MorrisViscosity, AtThePapersSupportTheLatticeSumSetsTheRate) {
  const double dl = 1e-6, h = 1.1 * dl, m = kRho0 * dl * dl * dl, k = 2 * M_PI / (32 * dl), nu = kMu / kRho0;
  const LucyKernel w(h);
  const double rho = m * (w.value(0) + 6 * w.value(dl));
  const double g = w.gradient_over_r(dl);
  const double lattice =
      2 * (m / (rho * rho)) * 2 * kMu * (-dl * dl * g) / (dl * dl + kB * h * h) * (1 - std::cos(k * dl));
  const double rate = shear_wave_rate(1.1, 32, 0.05);
  EXPECT_NEAR(rate / lattice, 1.0, 0.01) << "measured " << rate << " 1/s, lattice sum " << lattice << " 1/s";
  std::printf("h = 1.1 dL: measured rate / nu k^2 = %.4f (lattice sum %.4f)\n", rate / (nu * k * k),
              lattice / (nu * k * k));
}

// The viscous diffusion bound of the fluid term with the Morris law: 0.125 h^2 rho0 / mu.
TEST(MorrisViscosity, ViscousDtBoundIsAnEighthOfHSquaredOverNu) {
  const double h = 1.177e-6, m = 6.6e-16;
  SphFluid sph(morris_params(h, m, 1.1), 1);
  FluidForceTerm term(sph);
  DtLimits limits;
  LimitScan scan;
  scan.fluid_density_max = kRho0;
  term.add_dt_limits(scan, limits);
  EXPECT_DOUBLE_EQ(limits.of("viscous diffusion"), 0.125 * h * h * kRho0 / kMu);
  bool found = false;
  for (const DtBound& b : limits.bounds())
    if (std::string(b.what) == "viscous diffusion") {
      found = true;
      EXPECT_EQ(b.term, &term);
      EXPECT_EQ(b.time_class, TimeClass::Slow);
    }
  EXPECT_TRUE(found);
}
