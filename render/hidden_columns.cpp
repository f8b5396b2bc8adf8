#include "hidden_columns.hpp"

#include <cstdint>
#include <cstring>
#include <functional>
#include <unordered_map>

namespace capsim::render {
namespace {

// The axis the view looks along, or -1 if it is not a coordinate axis.
int view_axis(const Eigen::Vector3d& e) {
  for (int a = 0; a < 3; ++a)
    if (e[a] != 0 && e[(a + 1) % 3] == 0 && e[(a + 2) % 3] == 0) return a;
  return -1;
}

std::uint32_t bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// A column: the two coordinates across the view axis and the radius, bit for bit.
struct Column {
  std::uint32_t a, b, r;
  bool operator==(const Column& o) const { return a == o.a && b == o.b && r == o.r; }
};
struct ColumnHash {
  std::size_t operator()(const Column& c) const {
    return std::hash<std::uint64_t>()((std::uint64_t(c.a) << 32 | c.b) ^ (std::uint64_t(c.r) * 0x9E3779B97F4A7C15ull));
  }
};

}  // namespace

void drop_hidden_columns(std::vector<Sphere>& spheres, const Eigen::Vector3d& eye_dir, bool orthographic) {
  const int axis = view_axis(eye_dir);
  if (!orthographic || axis < 0) return;
  const float sign = eye_dir[axis] > 0 ? 1.f : -1.f;
  std::unordered_map<Column, std::size_t, ColumnHash> nearest;  // column -> its nearest sphere
  std::vector<Column> keys(spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const float* p = &spheres[i].x;  // x, y, z are consecutive
    const Column key{bits(p[(axis + 1) % 3]), bits(p[(axis + 2) % 3]), bits(spheres[i].radius)};
    keys[i] = key;
    auto [it, inserted] = nearest.emplace(key, i);
    if (!inserted && sign * p[axis] > sign * (&spheres[it->second].x)[axis]) it->second = i;
  }
  std::vector<Sphere> kept;
  kept.reserve(nearest.size());
  for (std::size_t i = 0; i < spheres.size(); ++i)
    if (nearest.at(keys[i]) == i) kept.push_back(spheres[i]);
  spheres.swap(kept);
}

}  // namespace capsim::render
