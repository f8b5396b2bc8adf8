// The sphere_quad shell (scene/sphere_quad_shell.hpp) as build_scene lays it:
// particle and bond counts against the closed form, which pairs are bonded,
// each bond's r0, the fluid kept clear of the shell, the rest state, Newton's
// third law of the bond forces.
#include "scene/sphere_quad_shell.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "forces/bond_loop.hpp"
#include "forces/force_context.hpp"
#include "lsm/harmonic_bond.hpp"
#include "scene/cube_sphere.hpp"
#include "scene/scene.hpp"
#include "simulation/simulation.hpp"
#include "test_support.hpp"

using namespace capsim;

namespace {

std::vector<std::string> sphere_quad(std::vector<std::string> extra = {}) {
  extra.insert(extra.begin(), "shell.lattice=sphere_quad");
  return test::coarse(extra);
}

// The layer of shell particle i: its radius's index among the layer radii.
int layer_of(const Scene& s, const SphereQuadGeometry& g, std::uint32_t i) {
  const double r = s.particles.position[i].norm();
  for (std::size_t k = 0; k < g.radii.size(); ++k)
    if (std::abs(r - g.radii[k]) < 1e-12 * g.radii[k]) return static_cast<int>(k);
  return -1;
}

}  // namespace

// Counted from the built scene, against V = 6 n^2 + 2 nodes, E = 12 n^2 edges and
// Q = 6 n^2 quads per layer: L V particles; per layer E edges (+ 2 Q diagonals),
// per pair of adjacent layers V radial bonds (+ 2 E edge diagonals).
TEST(SphereQuadShell, ParticleAndBondCountsAreTheClosedForm) {
  for (int layers : {1, 2, 3, 4})
    for (bool nnb : {true, false}) {
      const SceneConfig c =
          test::config_with(sphere_quad({"shell.layers=" + std::to_string(layers),
                                         std::string("shell.next_nearest_bonds=") + (nnb ? "true" : "false")}));
      const Scene s = build_scene(c);
      const SphereQuadGeometry g = sphere_quad_geometry(c);
      const std::size_t n = g.cells, l = layers, v = 6 * n * n + 2, e = 12 * n * n, q = 6 * n * n;
      const std::string what = "layers " + std::to_string(layers) + ", next-nearest " + (nnb ? "on" : "off");
      EXPECT_EQ(s.particles.shell.size(), l * v) << what;
      std::size_t in_layer = 0, between = 0, next_nearest = 0;
      for (std::size_t b = 0; b < s.bonds.size(); ++b) {
        const int li = layer_of(s, g, s.bonds.i(b)), lj = layer_of(s, g, s.bonds.j(b));
        ASSERT_GE(li, 0);
        ASSERT_GE(lj, 0);
        ASSERT_LE(std::abs(li - lj), 1) << what << ": bond " << b << " skips a layer";
        (li == lj ? in_layer : between) += 1;
        next_nearest += s.bonds.type(b) == BondType::NextNearest;
      }
      // Next-nearest: the 2 Q quad diagonals of each layer and the 2 E cross pairs of each pair of layers.
      EXPECT_EQ(next_nearest, nnb ? l * 2 * q + (l - 1) * 2 * e : 0) << what;
      EXPECT_EQ(in_layer, l * (e + (nnb ? 2 * q : 0))) << what;
      EXPECT_EQ(between, (l - 1) * (v + (nnb ? 2 * e : 0))) << what;
      const SphereQuadCounts closed = sphere_quad_counts(g.cells, layers, nnb);
      EXPECT_EQ(closed.particles, s.particles.shell.size()) << what;
      EXPECT_EQ(closed.in_layer_bonds, in_layer) << what;
      EXPECT_EQ(closed.between_layer_bonds, between) << what;
    }
}

// The paper's geometry at dL = 1.24 um, 3 layers: n = 17 (tests/cube_sphere_test.cpp), 3 x 1736 particles.
TEST(SphereQuadShell, PapersGeometryAtTableOnesSpacing) {
  const SceneConfig c = test::config_with({"shell.lattice=sphere_quad", "lattice.spacing=1.24e-6"});
  const Scene s = build_scene(c);
  const SphereQuadGeometry g = sphere_quad_geometry(c);
  EXPECT_EQ(g.cells, 17);
  ASSERT_EQ(g.radii.size(), 3u);
  EXPECT_DOUBLE_EQ(g.radii[0], 13e-6);
  EXPECT_DOUBLE_EQ(g.radii[1], 14.25e-6);
  EXPECT_DOUBLE_EQ(g.radii[2], 15.5e-6);
  EXPECT_EQ(s.particles.shell.size(), 3u * (6 * 17 * 17 + 2));
  EXPECT_EQ(s.bonds.size(), sphere_quad_counts(17, 3, true).bonds());
  // The mean in-layer edge is within 2 % of dL.
  EXPECT_NEAR(g.mean_edge / 1.24e-6, 1.0, 0.02);
}

// No pair bonded twice, every r0 the bond's initial length bit for bit, and the
// bonds of a bulk node: the cubic lattice's 6 + 12 (4 edges, 2 radial, 4 quad
// diagonals, 8 edge diagonals to the layers above and below); 14 at the 8 nodes
// of valence 3 on each layer (3 + 2 + 3 + 6).
TEST(SphereQuadShell, BondsAreUniqueWithTheirOwnRestLengths) {
  const SceneConfig c = test::config_with(sphere_quad());
  const Scene s = build_scene(c);
  const SphereQuadGeometry g = sphere_quad_geometry(c);
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const std::uint32_t i = s.bonds.i(b), j = s.bonds.j(b);
    EXPECT_TRUE(pairs.insert({std::min(i, j), std::max(i, j)}).second) << "bond " << b << " repeats a pair";
    EXPECT_EQ(s.bonds.r0(b), (s.particles.position[i] - s.particles.position[j]).norm()) << "bond " << b;
    // Nearest and next-nearest: from the corner cells' shortest edge to the outer layer's diagonals.
    EXPECT_GT(s.bonds.r0(b), 0.5 * c.lattice.spacing);
    EXPECT_LT(s.bonds.r0(b), 2.5 * c.lattice.spacing);
  }
  std::size_t full = 0, corner = 0, other = 0;
  for (std::uint32_t p = s.particles.shell.begin; p < s.particles.shell.end; ++p) {
    if (layer_of(s, g, p) != 1) continue;
    const std::uint32_t bonds = s.bonds.row_end(p) - s.bonds.row_begin(p);
    (bonds == 18 ? full : bonds == 14 ? corner : other) += 1;
  }
  EXPECT_EQ(full, cube_sphere_nodes(g.cells) - 8);
  EXPECT_EQ(corner, 8u);
  EXPECT_EQ(other, 0u);
}

// The layers sit on their radii, evenly spaced from R_in to R_out, and every
// layer holds the same directions (the radial bond is radial).
TEST(SphereQuadShell, LayersLieOnEvenlySpacedSpheres) {
  const SceneConfig c = test::config_with(sphere_quad({"shell.layers=4"}));
  const Scene s = build_scene(c);
  const SphereQuadGeometry g = sphere_quad_geometry(c);
  ASSERT_EQ(g.radii.size(), 4u);
  EXPECT_DOUBLE_EQ(g.radii.front(), 0.5 * c.capsule.inner_diameter);
  EXPECT_DOUBLE_EQ(g.radii.back(), 0.5 * c.capsule.outer_diameter);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(g.radii[k] - g.radii[k - 1], c.capsule.thickness() / 3, 1e-18);
  std::vector<int> per_layer(4, 0);
  for (std::uint32_t p = s.particles.shell.begin; p < s.particles.shell.end; ++p) {
    const int k = layer_of(s, g, p);
    ASSERT_GE(k, 0) << "particle " << p << " is on no layer";
    ++per_layer[k];
    // Particle node * L + layer: the particle one layer out is the next index, in the same direction.
    if (k < 3) {
      const Vec3 a = s.particles.position[p].normalized(), b = s.particles.position[p + 1].normalized();
      EXPECT_LT((a - b).norm(), 1e-15) << "particle " << p;
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(per_layer[k], static_cast<int>(cube_sphere_nodes(g.cells)));
}

// The core keeps every lattice site inside R_in at least max(sigma, dL) from
// every shell particle, and only those (counted by brute force).
TEST(SphereQuadShell, FluidKeepsItsGapFromTheShell) {
  const SceneConfig c = test::config_with(sphere_quad());
  const Scene s = build_scene(c);
  const ParticleSystem& p = s.particles;
  const double dl = c.lattice.spacing, gap = std::max(c.sigma(), dl), r_in = 0.5 * c.capsule.inner_diameter;
  const auto clear = [&](const Vec3& x) {
    for (std::uint32_t i = p.shell.begin; i < p.shell.end; ++i)
      if ((p.position[i] - x).norm() < gap * (1 - 1e-9)) return false;
    return true;
  };
  std::size_t expected = 0;
  const int n = static_cast<int>(r_in / dl) + 1;
  for (int ix = -n; ix <= n; ++ix)
    for (int iy = -n; iy <= n; ++iy)
      for (int iz = -n; iz <= n; ++iz) {
        const Vec3 x = dl * Vec3(ix, iy, iz);
        if (x.norm() < r_in * (1 - 1e-9) && clear(x)) ++expected;
      }
  EXPECT_EQ(p.fluid.size(), expected);
  EXPECT_GT(p.fluid.size(), 0.5 * 4.0 / 3.0 * M_PI * std::pow(r_in / dl, 3));
  for (std::uint32_t i = p.fluid.begin; i < p.fluid.end; ++i) ASSERT_TRUE(clear(p.position[i])) << "fluid " << i;
}

// As Scene.FluidStartsForceFreeAtRestDensity for the cubic shell: no bond
// stretched, no repulsion, the fluid at its rest density but for the boundary deficit.
TEST(SphereQuadShell, StartsForceFreeAtRestDensity) {
  Simulation sim(test::config_with(sphere_quad()), test::kThreads);
  const ParticleSystem& p = sim.particles();
  double dev_max = 0;
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) dev_max = std::max(dev_max, std::abs(p.density[i] / 900.0 - 1));
  EXPECT_LT(dev_max, 0.02);
  const double spring_scale = 2 * 4.67 * 0.01 * 1.6e-6;  // a bond stretched by 1 %
  for (auto i = p.fluid.begin; i < p.fluid.end; ++i) EXPECT_LT(p.force[i].norm(), 1e-3 * spring_scale);
  for (auto i = p.shell.begin; i < p.shell.end; ++i) EXPECT_LT(p.force[i].norm(), 1e-3 * spring_scale);
  EXPECT_EQ(sim.potential_energy(), 0.0);
}

// Central bond forces on the perturbed shell: they sum to zero force and zero
// torque (each bond's pair F, -F along its line), to rounding.
TEST(SphereQuadShell, BondForcesObeyNewtonsThirdLaw) {
  Scene s = build_scene(test::config_with(sphere_quad()));
  ParticleSystem& p = s.particles;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 0.05 * 1.6e-6);
  for (auto i = p.shell.begin; i < p.shell.end; ++i) p.position[i] += Vec3(g(rng), g(rng), g(rng));
  std::vector<double> stiff(p.size(), 0.0);
  const std::vector<Vec3> v(p.size(), Vec3::Zero());
  NeighborLists none;
  ForceAccumulator acc;
  acc.bind(test::kThreads, p, stiff);
  const ForceContext ctx{p, v, none, s.bonds, 0, 0};
  add_bond_forces(ctx, HarmonicBond{4.67}, BondDashpot{}, acc);
  acc.reduce(p);
  Vec3 total = Vec3::Zero(), torque = Vec3::Zero();
  double scale = 0;
  for (auto i = p.shell.begin; i < p.shell.end; ++i) {
    total += p.force[i];
    torque += p.position[i].cross(p.force[i]);
    scale += p.force[i].norm();
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-12 * scale);
  EXPECT_LT(torque.norm(), 1e-12 * scale * 16e-6);
}

TEST(SphereQuadShell, LayersCloserThanHalfTheSpacingAreRefused) {
  // t0 = 2.5 um over 8 layers: 0.357 um apart, under 0.5 x 1.6 um.
  try {
    build_scene(test::config_with(sphere_quad({"shell.layers=8"})));
    FAIL() << "built";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("shell.layers = 8 with shell.lattice = sphere_quad"), std::string::npos)
        << e.what();
  }
}

// The particle plates start at contact: the closest shell-plate pair of each plate is sigma apart (to
// the 1e-12 the builder keeps clear of Eq. 12's jump), though the shell's lowest nodes are not above
// plate particles. Odd and even n (a cell centre or a node at the pole).
TEST(SphereQuadShell, ParticlePlatesStartAtContact) {
  for (const char* dl : {"lattice.spacing=1.6e-6", "lattice.spacing=1.24e-6"}) {
    const SceneConfig c = test::config_with({"shell.lattice=sphere_quad", dl});
    const Scene s = build_scene(c);
    const ParticleSystem& p = s.particles;
    const auto closest = [&](IndexRange plate) {
      double d = 1e9;
      for (std::uint32_t i = p.shell.begin; i < p.shell.end; ++i)
        for (std::uint32_t j = plate.begin; j < plate.end; ++j) d = std::min(d, (p.position[i] - p.position[j]).norm());
      return d;
    };
    const double lower = closest(p.lower_plate), upper = closest(p.upper_plate);
    EXPECT_GT(lower, c.sigma()) << dl;
    EXPECT_LT(lower, c.sigma() * (1 + 1e-9)) << dl;
    EXPECT_GT(upper, c.sigma()) << dl;
    EXPECT_LT(upper, c.sigma() * (1 + 1e-9)) << dl;
    // The displacement counts from this gap: zero at the start, the plates' travel from contact on.
    EXPECT_LT(s.plates.contact_reach, 2 * c.sigma()) << dl;
    Simulation sim(c, test::kThreads);
    EXPECT_NEAR(sim.displacement(), 0.0, 1e-12) << dl;
    EXPECT_NEAR(sim.contact_gap(), s.plates.upper_z - s.plates.lower_z, 1e-12 * sim.contact_gap()) << dl;
    std::printf("[ plates   ] %s: n = %d, closest pairs sigma x (1 + %.2g) below, (1 + %.2g) above\n", dl,
                sphere_quad_geometry(c).cells, lower / c.sigma() - 1, upper / c.sigma() - 1);
  }
}
