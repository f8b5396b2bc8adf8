// drop_hidden_columns: in an axis-aligned orthographic view only the nearest
// sphere of an exactly aligned column can show; everything else is kept.
#if __has_include("hidden_columns.hpp")
#include <gtest/gtest.h>

#include "hidden_columns.hpp"

namespace r = capsim::render;

namespace {

r::Sphere at(float x, float y, float z, float radius = 0.5f) { return {x, y, z, radius, {1, 2, 3, 255}}; }

TEST(RenderHiddenColumns, KeepsOnlyTheNearestOfAnAlignedColumn) {
  // Side view: the camera is at -y, so smaller y is nearer.
  std::vector<r::Sphere> s{at(0, 3, 0), at(0, -2, 0), at(0, 1, 0), at(1, 5, 0), at(0, 4, 0, 0.7f)};
  r::drop_hidden_columns(s, {0, -1, 0}, true);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].y, -2.f);       // the nearest of the column at x = z = 0
  EXPECT_EQ(s[1].x, 1.f);        // another column
  EXPECT_EQ(s[2].radius, 0.7f);  // same place, other size: not hidden
}

TEST(RenderHiddenColumns, LeavesOtherViewsAlone) {
  std::vector<r::Sphere> s{at(0, 0, 0), at(0, 1, 0)};
  r::drop_hidden_columns(s, {0.6, -0.8, 0}, true);  // not along an axis
  EXPECT_EQ(s.size(), 2u);
  r::drop_hidden_columns(s, {0, -1, 0}, false);  // perspective
  EXPECT_EQ(s.size(), 2u);
  s.push_back(at(1e-7f, 0, 5));                // almost, but not exactly, above (0, 0, 0)
  r::drop_hidden_columns(s, {0, 0, 1}, true);  // top view: columns along z
  EXPECT_EQ(s.size(), 3u);
}

}  // namespace
#endif
