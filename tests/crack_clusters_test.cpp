// Crack clustering (analysis/crack_clusters, crack_geometry, fracture_analysis)
// on hand-made broken-bond records whose answer is known by construction.
#include "analysis/crack_clusters.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/crack_geometry.hpp"
#include "analysis/fracture_analysis.hpp"
#include "common/error.hpp"

using namespace capsim;

namespace {

// A rule of 1 m^2 per bond, so min_area is the minimum number of bonds.
CrackRule bonds_rule(double min_bonds) { return {min_bonds, 1.0}; }

struct RecordBuilder {
  BondBreaks r;
  // Bond a-b, broken at `step` (time = step * 1e-9 s), or intact for step < 0.
  void bond(std::uint32_t a, std::uint32_t b, std::int64_t step) {
    r.i.push_back(a);
    r.j.push_back(b);
    r.step.push_back(step);
    r.time.push_back(step >= 0 ? double(step) * 1e-9 : -1.0);
  }
  // A chain first, first+1, ..., first+n: n bonds, each sharing a particle with the next.
  void chain(std::uint32_t first, std::uint32_t n, std::int64_t step) {
    for (std::uint32_t k = 0; k < n; ++k) bond(first + k, first + k + 1, step);
  }
};

constexpr std::size_t kParticles = 1000;

}  // namespace

TEST(CrackClusters, OneChainOfBrokenBondsIsOneCrack) {
  RecordBuilder b;
  b.chain(0, 30, 5);
  b.bond(500, 501, -1);  // an intact bond belongs to nothing
  const CrackSet s = find_cracks(b.r, kParticles, bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 1u);
  EXPECT_EQ(s.cracks[0].bonds.size(), 30u);
  EXPECT_EQ(s.cracks[0].open_step, 5);
  EXPECT_EQ(s.broken, 30u);
  EXPECT_EQ(s.regions_final, 1u);
  EXPECT_EQ(s.bond_crack[0], 0);
  EXPECT_EQ(s.bond_crack[30], -1);
  EXPECT_STREQ(fracture_mode_name(s.cracks.size()), "single_crack");
}

TEST(CrackClusters, TwoSeparateChainsAreTwoCracks) {
  RecordBuilder b;
  b.chain(0, 30, 5);
  b.chain(100, 40, 7);
  const CrackSet s = find_cracks(b.r, kParticles, bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 2u);
  EXPECT_EQ(s.cracks[0].bonds.size(), 30u);
  EXPECT_EQ(s.cracks[1].bonds.size(), 40u);
  EXPECT_EQ(s.cracks[1].open_step, 7);
  EXPECT_EQ(s.regions_final, 2u);
  EXPECT_STREQ(fracture_mode_name(s.cracks.size()), "multiple_cracks");
}

TEST(CrackClusters, IsolatedBondsAndClustersBelowTheMinimumAreNoCrack) {
  RecordBuilder b;
  for (std::uint32_t k = 0; k < 40; ++k) b.bond(2 * k, 2 * k + 1, 3);  // 40 bonds, no shared particle
  b.chain(200, 27, 4);                                                 // one bond short of the minimum
  const CrackSet s = find_cracks(b.r, kParticles, bonds_rule(28));
  EXPECT_EQ(s.cracks.size(), 0u);
  EXPECT_EQ(s.broken, 67u);
  EXPECT_STREQ(fracture_mode_name(0), "intact");
  b.bond(227, 228, 6);  // the 28th bond of the chain makes it a crack, born at that step
  const CrackSet t = find_cracks(b.r, kParticles, bonds_rule(28));
  ASSERT_EQ(t.cracks.size(), 1u);
  EXPECT_EQ(t.cracks[0].bonds.size(), 28u);
  EXPECT_EQ(t.cracks[0].open_step, 4);
  EXPECT_EQ(t.cracks[0].born_step, 6);
}

TEST(CrackClusters, CracksThatMeetLaterStaySeparateOrigins) {
  RecordBuilder b;
  b.chain(0, 30, 1);   // crack 0: particles 0..30
  b.chain(40, 30, 2);  // crack 1: particles 40..70
  b.chain(30, 10, 3);  // 30-31-...-40 joins them
  b.chain(80, 5, 3);   // a small cluster ...
  b.bond(70, 80, 4);   // ... that joins crack 1's side
  const CrackSet s = find_cracks(b.r, kParticles, bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 2u);
  EXPECT_EQ(s.regions_final, 1u);
  EXPECT_EQ(s.cracks[1].merged_into, 0);
  EXPECT_EQ(s.cracks[1].merged_step, 3);
  EXPECT_EQ(s.cracks[0].merged_into, -1);
  // Bonds keep the crack they broke in; later bonds go to the older crack.
  EXPECT_EQ(s.cracks[0].bonds.size(), 30u + 10u + 5u + 1u);
  EXPECT_EQ(s.cracks[1].bonds.size(), 30u);
  for (std::size_t bond = 30; bond < 60; ++bond) EXPECT_EQ(s.bond_crack[bond], 1) << bond;
  EXPECT_EQ(s.bond_crack.back(), 0);
}

TEST(CrackClusters, ClustersJoinedWithinOneStepBecomeOneCrack) {
  // Two halves of 20 bonds break in the same step together with the bond
  // between them: one crack of 41 bonds, not two below the minimum.
  RecordBuilder b;
  b.chain(0, 20, 9);
  b.chain(30, 20, 9);
  b.bond(20, 30, 9);
  const CrackSet s = find_cracks(b.r, kParticles, bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 1u);
  EXPECT_EQ(s.cracks[0].bonds.size(), 41u);
  EXPECT_EQ(s.cracks[0].born_step, 9);
}

TEST(CrackClusters, BadRecordsAreRejected) {
  RecordBuilder b;
  b.chain(0, 3, 1);
  EXPECT_THROW(find_cracks(b.r, 3, bonds_rule(1)), Error);  // particle 3 outside 0..2
  EXPECT_THROW(find_cracks(b.r, kParticles, CrackRule{1.0, 0.0}), Error);
}

TEST(CrackRule, MinimumBondsFromAreaAtThePaperAndQuickSpacing) {
  // t^2 / (dL^2 / 5): 5 * 6.25 / 1.1449 = 27.29 -> 28; 5 * 6.25 / 2.56 = 12.21 -> 13.
  const double t = 2.5e-6;
  EXPECT_EQ((CrackRule{t * t, area_per_broken_bond(1.07e-6, true)}.min_bonds()), 28u);
  EXPECT_EQ((CrackRule{t * t, area_per_broken_bond(1.6e-6, true)}.min_bonds()), 13u);
  EXPECT_EQ((CrackRule{t * t, area_per_broken_bond(1.07e-6, false)}.min_bonds()), 6u);  // 5.46 -> 6
  EXPECT_EQ((CrackRule{10.0, 1.0}.min_bonds()), 10u);  // an exact multiple stays itself
}

namespace {

Vec3 direction(double polar_deg, double azimuth_deg) {
  const double t = polar_deg * M_PI / 180, p = azimuth_deg * M_PI / 180;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// Bonds along an arc of constant polar angle on a sphere of radius 1e-5 m,
// from azimuth a0 to a1 (deg), one bond per degree; particles from `first`.
void arc(RecordBuilder& b, std::vector<Vec3>& x, double polar, double a0, double a1) {
  const auto first = std::uint32_t(x.size());
  for (double a = a0; a <= a1 + 1e-9; a += 1.0) x.push_back(1e-5 * direction(polar, a));
  b.chain(first, std::uint32_t(x.size()) - first - 1, 1);
}

}  // namespace

TEST(CrackGeometry, ClusterAcrossTheAzimuthCutIsOneShortArc) {
  RecordBuilder b;
  std::vector<Vec3> x;
  arc(b, x, 90.0, 160.0, 200.0);  // azimuth 160 .. 180 .. -160 deg, on the equator
  const CrackSet s = find_cracks(b.r, x.size(), bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 1u);
  const CrackGeometry g = crack_geometry(s.cracks[0].bonds, b.r, x, Vec3::Zero());
  // Midpoints from 160.5 to 199.5 deg: an extent of 39 deg, not 321.
  EXPECT_NEAR(g.azimuth_extent * 180 / M_PI, 39.0, 1e-9);
  EXPECT_NEAR(std::abs(g.azimuth) * 180 / M_PI, 180.0, 1e-6);
  EXPECT_NEAR(g.polar * 180 / M_PI, 90.0, 1e-6);
  EXPECT_STREQ(g.band, "equator");
  EXPECT_GT(g.centroid_offset, 0.9);
}

TEST(CrackGeometry, PolarCapCrackAndRingAroundTheAxis) {
  RecordBuilder b;
  std::vector<Vec3> x;
  arc(b, x, 20.0, -30.0, 30.0);  // near the upper pole
  const CrackSet s = find_cracks(b.r, x.size(), bonds_rule(28));
  ASSERT_EQ(s.cracks.size(), 1u);
  const CrackGeometry g = crack_geometry(s.cracks[0].bonds, b.r, x, Vec3::Zero());
  EXPECT_STREQ(g.band, "pole");
  // Midpoints sit on a chord slightly inside the sphere: polar angle a little under 20 deg at the centre.
  EXPECT_NEAR(g.polar_min * 180 / M_PI, 20.0, 0.1);
  EXPECT_NEAR(g.polar_max * 180 / M_PI, 20.0, 0.1);
  EXPECT_NEAR(g.azimuth_extent * 180 / M_PI, 59.0, 1e-9);

  RecordBuilder ring;
  std::vector<Vec3> y;
  arc(ring, y, 150.0, -180.0, 179.0);            // all the way round the lower cap (359 bonds)
  ring.bond(std::uint32_t(y.size()) - 1, 0, 1);  // and closed
  const CrackSet r = find_cracks(ring.r, y.size(), bonds_rule(28));
  ASSERT_EQ(r.cracks.size(), 1u);
  const CrackGeometry h = crack_geometry(r.cracks[0].bonds, ring.r, y, Vec3::Zero());
  EXPECT_NEAR(h.azimuth_extent * 180 / M_PI, 359.0, 1e-6);
  EXPECT_NEAR(h.polar * 180 / M_PI, 180.0, 1e-6);  // the centroid lies on the axis below the centre
  EXPECT_LT(h.centroid_offset, 0.9);               // cos(30 deg): a ring, not a compact crack
}

TEST(FractureAnalysis, ModeAndSensitivityToTheMinimumArea) {
  // Cracks of 20 and 40 bonds at a minimum of 28: one; at 14: two; at 56: none.
  RunRecord run;
  run.spacing = 1.0;
  run.next_nearest_bonds = false;         // 1 m^2 per bond
  run.shell_thickness = std::sqrt(28.0);  // t^2 = 28 bonds
  RecordBuilder b;
  b.chain(0, 20, 1);
  b.chain(100, 40, 2);
  run.bonds = b.r;
  run.reference.assign(kParticles, Vec3(1, 0, 0));
  run.shell_begin = 0;
  run.shell_end = kParticles;
  run.observables.time = {0.0, 4e-9};
  run.observables.displacement = {0.0, 0.4};
  run.observables.released = {0.0, 0.0};
  const FractureAnalysis a = analyze_fracture(run);
  EXPECT_EQ(a.mode, "single_crack");
  ASSERT_EQ(a.cracks.size(), 1u);
  EXPECT_DOUBLE_EQ(a.cracks[0].area, 40.0);
  EXPECT_NEAR(a.cracks[0].open_displacement, 0.2, 1e-12);  // break at 2e-9 s, halfway through the rows
  ASSERT_EQ(a.sensitivity.size(), 2u);
  EXPECT_EQ(a.sensitivity[0].crack_count, 2u);
  EXPECT_EQ(a.sensitivity[0].mode, "multiple_cracks");
  EXPECT_EQ(a.sensitivity[1].crack_count, 0u);
  EXPECT_EQ(a.sensitivity[1].mode, "intact");
}
