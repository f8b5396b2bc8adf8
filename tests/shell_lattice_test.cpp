// What the shell's lattice is as a material: its Young's modulus and its
// wave speeds, from capsim's own bonds (scene/capsule_builder.cpp) and bond law
// (lsm/harmonic_bond.hpp), against the analytical values of that lattice
// (paper/DEVIATIONS.md D9, D30).
//
// The lattice: simple cubic, spacing a = dL, every nearest (r0 = a) and
// next-nearest (r0 = sqrt 2 a) pair bonded with U = kb (r - r0)^2, i.e. a
// central spring of stiffness k = 2 kb. Its elastic constants (affine strain,
// exact for a Bravais lattice of central springs):
//   C11 = 3 k / a = 6 kb / a,   C12 = C44 = k / a = 2 kb / a,
// so along a cube axis E = (C11 - C12)(C11 + 2 C12)/(C11 + C12) = 5 kb / a and
// nu = C12 / (C11 + C12) = 1/4. With kb = 4.67 N/m, a = 1.07 um: E = 21.8 MPa,
// not the 4.85 MPa that Eq. 13 turned into kb; 4.85 MPa needs kb = E a / 5.
// Plane waves along a cube axis: m w^2 = 12 kb (1 - cos ka) (longitudinal),
// 4 kb (1 - cos ka) (transverse): long-wave speeds a sqrt(6 kb / m) and
// a sqrt(2 kb / m).
#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "forces/bond_loop.hpp"
#include "forces/force_context.hpp"
#include "lsm/harmonic_bond.hpp"
#include "scene/scene.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

// A shell particle of the scene with all 18 bonds (6 nearest, 12 next-nearest):
// a bulk site of the lattice.
std::uint32_t fully_bonded_shell_particle(const Scene& s) {
  for (std::uint32_t p = s.particles.shell.begin; p < s.particles.shell.end; ++p)
    if (s.bonds.row_end(p) - s.bonds.row_begin(p) == 18) return p;
  return s.particles.shell.end;
}

// Stress (tension positive) of the bulk site p under the affine strain eps,
// by capsim's bond law: sigma = -(1 / 2 a^3) sum_q s_pq d_pq (x) d_pq over the
// site's bonds (each bond shared by two sites), F_p = s_pq d_pq, d_pq = x_p - x_q.
Eigen::Matrix3d site_stress(const Scene& s, std::uint32_t p, const HarmonicBond& bond, const Eigen::Matrix3d& eps,
                            double a) {
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d f = Eigen::Matrix3d::Identity() + eps;
  for (std::uint32_t k = s.bonds.row_begin(p); k < s.bonds.row_end(p); ++k) {
    const std::uint32_t b = s.bonds.row_bond(k);
    const std::uint32_t q = s.bonds.i(b) == p ? s.bonds.j(b) : s.bonds.i(b);
    const Vec3 d = f * (s.particles.position[p] - s.particles.position[q]);
    sigma -= bond.force_over_r(d.norm(), s.bonds.r0(b)) * d * d.transpose();
  }
  return sigma / (2.0 * a * a * a);
}

}  // namespace

// The scene's shell lattice: which bonds a bulk site has, and its elastic
// constants from capsim's bond law at the default (validation) scene.
TEST(ShellLattice, BulkSiteGivesTheAnalyticalElasticConstants) {
  const SceneConfig c = test::config_with({});
  const Scene s = build_scene(c);
  const double a = c.lattice.spacing, kb = c.shell.kb();
  const std::uint32_t p = fully_bonded_shell_particle(s);
  ASSERT_LT(p, s.particles.shell.end) << "no shell particle with 18 bonds";
  int nearest = 0, next = 0;
  for (std::uint32_t k = s.bonds.row_begin(p); k < s.bonds.row_end(p); ++k) {
    const double r0 = s.bonds.r0(s.bonds.row_bond(k));
    if (std::abs(r0 - a) < 1e-9 * a) ++nearest;
    if (std::abs(r0 - std::sqrt(2.0) * a) < 1e-9 * a) ++next;
  }
  EXPECT_EQ(nearest, 6);
  EXPECT_EQ(next, 12);

  const HarmonicBond bond{kb};
  // Strain 1e-7: the bond law is harmonic in r, so the stress is linear in the
  // strain up to O(strain) geometric terms: 1e-6 relative covers them.
  const double e = 1e-7, tol = 1e-6;
  Eigen::Matrix3d exx = Eigen::Matrix3d::Zero();
  exx(0, 0) = e;
  const Eigen::Matrix3d sxx = site_stress(s, p, bond, exx, a);
  const double c11 = sxx(0, 0) / e, c12 = sxx(1, 1) / e;
  EXPECT_NEAR(c11, 6 * kb / a, tol * 6 * kb / a);
  EXPECT_NEAR(c12, 2 * kb / a, tol * 2 * kb / a);
  EXPECT_NEAR(sxx(2, 2) / e, 2 * kb / a, tol * 2 * kb / a);
  Eigen::Matrix3d exy = Eigen::Matrix3d::Zero();
  exy(0, 1) = exy(1, 0) = e;  // engineering shear 2e
  const double c44 = site_stress(s, p, bond, exy, a)(0, 1) / (2 * e);
  EXPECT_NEAR(c44, 2 * kb / a, tol * 2 * kb / a);

  // Uniaxial stress: lateral strain -nu e with nu = C12 / (C11 + C12) leaves the
  // lateral stress zero; E = sigma_xx / e.
  const double nu = c12 / (c11 + c12);
  EXPECT_NEAR(nu, 0.25, 1e-6);
  Eigen::Matrix3d uni = Eigen::Matrix3d::Zero();
  uni(0, 0) = e;
  uni(1, 1) = uni(2, 2) = -nu * e;
  const Eigen::Matrix3d su = site_stress(s, p, bond, uni, a);
  EXPECT_LT(std::abs(su(1, 1)), 1e-5 * su(0, 0));
  const double youngs = su(0, 0) / e;
  EXPECT_NEAR(youngs, 5 * kb / a, tol * 5 * kb / a);
  // The reading reported in DEVIATIONS.md D9 (not applied): 21.8 MPa at the
  // default, against the paper's E = 4.85 MPa; kb for 4.85 MPa on this lattice.
  EXPECT_NEAR(youngs, 21.82e6, 0.01e6);
  std::printf("[ lattice  ] dL %.4g m, kb %.4g N/m: E %.4g MPa, nu %.4g; kb for E = 4.85 MPa: %.4g N/m\n", a, kb,
              youngs * 1e-6, nu, 4.85e6 * a / 5.0);
}

namespace {

// A free block of n x n x (2n) lattice sites bonded as the shell is (nearest and
// next-nearest neighbours, the offsets of scene/capsule_builder.cpp), pulled
// along x by grips on its two end layers that fix x only (lateral contraction
// free). Returns E = grip force / (n^2 a^2) / strain, the grip force from
// capsim's add_bond_forces at the equilibrium positions.
double block_youngs_modulus(int n, double a, double kb, double strain, double* residual) {
  const int nx = 2 * n;
  ParticleSystem p;
  std::map<std::array<int, 3>, std::uint32_t> index;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < n; ++iy)
      for (int iz = 0; iz < n; ++iz) index[{ix, iy, iz}] = p.add(Kind::Shell, a * Vec3(ix, iy, iz), 1e-15);
  p.finish();
  BondNetwork bonds;
  static const std::array<std::array<int, 3>, 9> offsets = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}}};
  for (const auto& [site, i] : index)
    for (const auto& o : offsets) {
      const auto it = index.find({site[0] + o[0], site[1] + o[1], site[2] + o[2]});
      if (it != index.end()) bonds.add(i, it->second, (p.position[i] - p.position[it->second]).norm());
    }
  bonds.finalize(p.shell);

  // Linear elasticity of the block: K u = 0 on the free degrees of freedom, u
  // given on the constrained ones (x of the grip layers; y, z of two axis
  // sites and z of one more, which remove the rigid motions but do not load).
  const auto nd = static_cast<int>(3 * p.size());
  const double k = 2.0 * kb;  // d2U/dr2 of U = kb (r - r0)^2
  std::vector<Eigen::Triplet<double>> kt;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const Vec3 e = (p.position[bonds.i(b)] - p.position[bonds.j(b)]).normalized();
    const Eigen::Matrix3d kb3 = k * e * e.transpose();
    const int i = 3 * static_cast<int>(bonds.i(b)), j = 3 * static_cast<int>(bonds.j(b));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        kt.emplace_back(i + r, i + c, kb3(r, c));
        kt.emplace_back(j + r, j + c, kb3(r, c));
        kt.emplace_back(i + r, j + c, -kb3(r, c));
        kt.emplace_back(j + r, i + c, -kb3(r, c));
      }
  }
  Eigen::SparseMatrix<double> kfull(nd, nd);
  kfull.setFromTriplets(kt.begin(), kt.end());
  std::vector<int> fixed_value_index(nd, -1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nd);
  std::vector<bool> fixed(nd, false);
  const double stretch = strain * (nx - 1) * a;
  for (const auto& [site, i] : index) {
    if (site[0] == 0) fixed[3 * i] = true;
    if (site[0] == nx - 1) fixed[3 * i] = true, u[3 * i] = stretch;
  }
  const std::uint32_t c0 = index.at({0, n / 2, n / 2}), c1 = index.at({nx - 1, n / 2, n / 2}),
                      c2 = index.at({0, 0, n / 2});
  fixed[3 * c0 + 1] = fixed[3 * c0 + 2] = fixed[3 * c1 + 1] = fixed[3 * c1 + 2] = fixed[3 * c2 + 2] = true;
  std::vector<int> free_of(nd, -1);
  int nf = 0;
  for (int d = 0; d < nd; ++d)
    if (!fixed[d]) free_of[d] = nf++;
  std::vector<Eigen::Triplet<double>> ft;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  for (int col = 0; col < kfull.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(kfull, col); it; ++it) {
      const int r = static_cast<int>(it.row()), cc = static_cast<int>(it.col());
      if (free_of[r] < 0) continue;
      if (free_of[cc] >= 0)
        ft.emplace_back(free_of[r], free_of[cc], it.value());
      else
        rhs[free_of[r]] -= it.value() * u[cc];
    }
  Eigen::SparseMatrix<double> kff(nf, nf);
  kff.setFromTriplets(ft.begin(), ft.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-12);
  cg.setMaxIterations(20000);
  cg.compute(kff);
  const Eigen::VectorXd uf = cg.solve(rhs);
  for (int d = 0; d < nd; ++d)
    if (free_of[d] >= 0) u[d] = uf[free_of[d]];
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += u.segment<3>(3 * static_cast<int>(i));

  // capsim's bond forces at the deformed positions: the grip reaction, and the
  // largest force on a free degree of freedom (equilibrium check).
  std::vector<double> stiff(p.size(), 0.0);
  const std::vector<Vec3> v(p.size(), Vec3::Zero());
  NeighborLists none;
  ForceAccumulator acc;
  acc.bind(test::kThreads, p, stiff);
  const ForceContext ctx{p, v, none, bonds, 0, 0};
  add_bond_forces(ctx, HarmonicBond{kb}, BondDashpot{}, acc);
  acc.reduce(p);
  double grip = 0, worst_free = 0;
  for (const auto& [site, i] : index) {
    if (site[0] == nx - 1) grip -= p.force[i].x();  // the grip holds the layer against the bonds' pull
    for (int d = 0; d < 3; ++d)
      if (free_of[3 * i + d] >= 0) worst_free = std::max(worst_free, std::abs(p.force[i][d]));
  }
  *residual = worst_free / (grip / (n * n));
  return grip / (n * n * a * a) / strain;
}

}  // namespace

// A uniaxial test on a free block: stretch by a small strain, stress = grip
// force / cross-section. The free lateral faces lack some diagonal bonds, so a
// finite block is softer by ~0.65 / n (0.89 and 0.95 of 5 kb / a at n = 6 and
// 12); E(n) = E (1 - c / n) + O(1/n^2) is extrapolated from n = 6 and 12.
// Tolerance 0.5 %: the O(1/n^2) remainder of that extrapolation, 0.1 % when
// the same block is solved at n = 8 and 16 (prototype, recorded in D9).
TEST(ShellLattice, UniaxialBlockTestGivesFiveKbOverDL) {
  const SceneConfig c = test::config_with({});
  const double a = c.lattice.spacing, kb = c.shell.kb(), analytic = 5 * kb / a;
  double res6 = 0, res12 = 0;
  const double e6 = block_youngs_modulus(6, a, kb, 1e-6, &res6);
  const double e12 = block_youngs_modulus(12, a, kb, 1e-6, &res12);
  EXPECT_LT(res6, 1e-6);  // equilibrium by capsim's own forces, relative to the force per column
  EXPECT_LT(res12, 1e-6);
  EXPECT_LT(e6, e12);
  EXPECT_LT(e12, analytic);
  EXPECT_GT(e12, 0.9 * analytic);
  const double extrapolated = 2 * e12 - e6;
  EXPECT_NEAR(extrapolated, analytic, 5e-3 * analytic);
  std::printf("[ block    ] E(n=6) %.4g MPa, E(n=12) %.4g MPa, extrapolated %.4g MPa, 5 kb / dL %.4g MPa\n", e6 * 1e-6,
              e12 * 1e-6, extrapolated * 1e-6, analytic * 1e-6);
}

// Plane waves along x on the scene's shell: the restoring force that capsim's
// bonds put on a bulk site displaced by u = u0 cos(k (x - x_p)) is -m w(k)^2 u;
// w(k) / k is the wave speed (exact dispersion of the lattice above). The
// long-wave limits are the shell's lattice wave speeds, 109 and 63 m/s at the
// default, not the "below 2.5 m/s" D30 said.
TEST(ShellLattice, PlaneWaveSpeedsAreTheLatticeSoundSpeeds) {
  const SceneConfig c = test::config_with({});
  Scene s = build_scene(c);
  const double a = c.lattice.spacing, kb = c.shell.kb(), m = c.shell.particle_mass;
  const std::uint32_t p = fully_bonded_shell_particle(s);
  ASSERT_LT(p, s.particles.shell.end);
  const double wavelength = 40 * a, k = 2 * M_PI / wavelength, u0 = 1e-4 * a;
  const std::vector<Vec3> rest = s.particles.position;
  const std::vector<Vec3> v(s.particles.size(), Vec3::Zero());
  NeighborLists none;
  const auto speed = [&](int axis) {
    for (std::uint32_t i = s.particles.shell.begin; i < s.particles.shell.end; ++i) {
      s.particles.position[i] = rest[i];
      s.particles.position[i][axis] += u0 * std::cos(k * (rest[i].x() - rest[p].x()));
    }
    std::fill(s.particles.force.begin(), s.particles.force.end(), Vec3::Zero());
    std::vector<double> stiff(s.particles.size(), 0.0);
    ForceAccumulator acc;
    acc.bind(test::kThreads, s.particles, stiff);
    const ForceContext ctx{s.particles, v, none, s.bonds, 0, 0};
    add_bond_forces(ctx, HarmonicBond{kb}, BondDashpot{}, acc);
    acc.reduce(s.particles);
    const double omega_sq = -s.particles.force[p][axis] / (m * u0);
    return std::sqrt(omega_sq) / k;
  };
  const double c_long = speed(0), c_trans = speed(1);
  const double ka = k * a;
  const double exact_long = std::sqrt(12 * kb * (1 - std::cos(ka)) / m) / k;
  const double exact_trans = std::sqrt(4 * kb * (1 - std::cos(ka)) / m) / k;
  // 1e-3: the bonds' nonlinearity at u0 = 1e-4 a enters at O(u0 k) ~ 1e-5; the
  // rest is rounding. The dispersion at 40 dL is 0.1 % below the long-wave limit.
  EXPECT_NEAR(c_long, exact_long, 1e-3 * exact_long);
  EXPECT_NEAR(c_trans, exact_trans, 1e-3 * exact_trans);
  EXPECT_NEAR(c_long, a * std::sqrt(6 * kb / m), 3e-3 * c_long);
  EXPECT_NEAR(c_trans, a * std::sqrt(2 * kb / m), 3e-3 * c_trans);
  EXPECT_NEAR(c_long, 109.0, 1.0);
  EXPECT_NEAR(c_trans, 63.0, 1.0);
  std::printf(
      "[ waves    ] longitudinal %.4g m/s (a sqrt(6 kb/m) = %.4g), transverse %.4g m/s (a sqrt(2 kb/m) = %.4g)\n",
      c_long, a * std::sqrt(6 * kb / m), c_trans, a * std::sqrt(2 * kb / m));
}

// The builder types each bond by its lattice offset: axis neighbours (r0 = dL) nearest, face diagonals
// (r0 = sqrt 2 dL) next-nearest; the breaking rules of scene/break_reference.hpp read the type.
TEST(ShellLattice, BondTypesFollowTheLatticeOffsets) {
  const SceneConfig c = test::config_with({"fluid.enabled=false", "lattice.spacing=1.6e-6"});
  const Scene s = build_scene(c);
  const double dl = c.lattice.spacing;
  std::size_t nearest = 0;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const bool is_nearest = s.bonds.type(b) == BondType::Nearest;
    nearest += is_nearest;
    EXPECT_NEAR(s.bonds.r0(b), (is_nearest ? 1.0 : std::sqrt(2.0)) * dl, 1e-9 * dl) << "bond " << b;
  }
  EXPECT_GT(nearest, 0u);
  EXPECT_LT(nearest, s.bonds.size());
}
