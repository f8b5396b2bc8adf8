#include "camera.hpp"

#include <algorithm>
#include <cmath>

#include "sphere_list.hpp"

namespace capsim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 1.06;  // empty border around the framed capsule
constexpr double kIsoFovY = 30 * kPi / 180;

Eigen::Vector3d position(const Frame& f, std::size_t i) {
  return {f.position[3 * i], f.position[3 * i + 1], f.position[3 * i + 2]};
}

// Indices of the particles that define "the capsule" in this frame.
std::vector<std::size_t> capsule_particles(const Frame& f) {
  for (Species s : {Species::Shell, Species::Fluid}) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.active[i] && f.kind(i) == s) idx.push_back(i);
    if (!idx.empty()) return idx;
  }
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.active[i]) idx.push_back(i);
  return idx;
}

Eigen::Matrix4f look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Eigen::Matrix4f orthographic(double half_w, double half_h, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1 / half_w;
  m(1, 1) = 1 / half_h;
  m(2, 2) = -2 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m.cast<float>();
}

Eigen::Matrix4f perspective(double tan_half_y, double aspect, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 1 / (tan_half_y * aspect);
  m(1, 1) = 1 / tan_half_y;
  m(2, 2) = -(far + near) / (far - near);
  m(2, 3) = -2 * far * near / (far - near);
  m(3, 2) = -1;
  return m.cast<float>();
}

Eigen::Vector3d up_vector(View view, const Eigen::Vector3d& eye_dir) {
  if (view == View::Top || std::abs(eye_dir.z()) > 0.99) return {0, 1, 0};
  return {0, 0, 1};
}

// The capsule is a body of revolution about z (a sphere, then a barrel):
// its outline from any side lies inside the vertical cylinder inscribed in
// its bounding box, which fits tighter than the box corners do off-axis.
std::vector<Eigen::Vector3d> cylinder_points(const Box& box) {
  const Eigen::Vector3d c = box.center(), half = 0.5 * box.sizes();
  std::vector<Eigen::Vector3d> p;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * kPi * k / 64;
    for (double z : {box.min().z(), box.max().z()})
      p.emplace_back(c.x() + half.x() * std::cos(a), c.y() + half.y() * std::sin(a), z);
  }
  return p;
}

std::vector<Eigen::Vector3d> corners(const Box& box) {
  std::vector<Eigen::Vector3d> p;
  for (int c = 0; c < 8; ++c) p.push_back(box.corner(Box::CornerType(c)));
  return p;
}

// Camera-space offsets of points from the target: s across, u up, e towards the camera.
struct Extents {
  double half_x = 0, half_y = 0;  // largest |offset| across / up the image
  double near_z = -1e300, far_z = 1e300;
};

Extents extents(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& target, const Eigen::Vector3d& e,
                const Eigen::Vector3d& s, const Eigen::Vector3d& u) {
  Extents x;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - target;
    x.half_x = std::max(x.half_x, std::abs(d.dot(s)));
    x.half_y = std::max(x.half_y, std::abs(d.dot(u)));
    x.near_z = std::max(x.near_z, d.dot(e));
    x.far_z = std::min(x.far_z, d.dot(e));
  }
  return x;
}

// Smallest distance from the target at which every point is inside a
// frustum of half-angle tangents tx, ty.
double fitting_distance(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& e, const Eigen::Vector3d& s, const Eigen::Vector3d& u, double tx,
                        double ty) {
  double dist = 0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - target;
    dist = std::max({dist, d.dot(e) + std::abs(d.dot(s)) / tx, d.dot(e) + std::abs(d.dot(u)) / ty});
  }
  return dist;
}

}  // namespace

Box capsule_box(const Frame& frame, double radius_um) {
  Box b;
  for (std::size_t i : capsule_particles(frame)) b.extend(position(frame, i) / kMicrometre);
  if (b.isEmpty()) b.extend(Eigen::Vector3d::Zero());
  b.min().array() -= radius_um;
  b.max().array() += radius_um;
  return b;
}

Box sphere_box(const std::vector<Sphere>& spheres) {
  Box b;
  for (const Sphere& s : spheres) {
    b.extend(Eigen::Vector3d(s.x - s.radius, s.y - s.radius, s.z - s.radius));
    b.extend(Eigen::Vector3d(s.x + s.radius, s.y + s.radius, s.z + s.radius));
  }
  return b;
}

Eigen::Vector3d capsule_centre(const Frame& frame) {
  const std::vector<std::size_t> idx = capsule_particles(frame);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i : idx) sum += position(frame, i);
  return idx.empty() ? sum : Eigen::Vector3d(sum / double(idx.size()));
}

Eigen::Vector3d eye_direction(View view, const CameraOptions& o) {
  switch (view) {
    case View::Top:
      return {0, 0, 1};
    case View::Side:
      return {0, -1, 0};
    case View::Cutaway:
      return o.normal.normalized();
    case View::Iso: {
      const double az = o.azimuth_deg * kPi / 180, el = o.elevation_deg * kPi / 180;
      return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    }
  }
  return {0, -1, 0};
}

Camera frame_camera(View view, const CameraOptions& o, const Box& framed, const Box& drawn, double aspect) {
  const Eigen::Vector3d e = eye_direction(view, o);
  const Eigen::Vector3d target = o.center ? Eigen::Vector3d(*o.center / kMicrometre) : framed.center();
  const Eigen::Vector3d up = up_vector(view, e);
  const Eigen::Vector3d s = (-e).cross(up).normalized();
  const Eigen::Vector3d u = s.cross(-e);
  const std::vector<Eigen::Vector3d> outline = cylinder_points(framed);
  Box all = drawn;
  all.extend(framed);
  const Extents depth = extents(corners(all), target, e, s, u);

  const Extents fit = extents(outline, target, e, s, u);
  Camera cam;
  if (view != View::Iso) {
    // Half-height of the view (um): fit both directions, or span --extent across the shorter side.
    double half_h = std::max(fit.half_y, fit.half_x / aspect) * kMargin;
    if (o.extent) half_h = 0.5 * (*o.extent / kMicrometre) / std::min(1.0, aspect);
    half_h /= o.zoom;
    const double dist = depth.near_z + 1.0;
    cam.view = look_at(target + dist * e, target, up);
    cam.projection = orthographic(half_h * aspect, half_h, 0.5, dist - depth.far_z + 1.0);
    cam.cue_near = float(fit.near_z - dist);
    cam.cue_far = float(fit.far_z - dist);
    return cam;
  }
  // Perspective: as close as the outline allows with a frustum widened by the margin and zoom.
  const double t = std::tan(kIsoFovY / 2);
  const double widen = o.zoom / kMargin;
  double dist = fitting_distance(outline, target, e, s, u, t * aspect * widen, t * widen);
  if (o.extent) dist = 0.5 * (*o.extent / kMicrometre) / (t * std::min(1.0, aspect) * o.zoom);
  const double near = std::max(dist - depth.near_z - 1.0, 0.05 * dist);
  cam.orthographic = false;
  cam.view = look_at(target + dist * e, target, up);
  cam.projection = perspective(t, aspect, near, dist - depth.far_z + 1.0);
  cam.cue_near = float(fit.near_z - dist);
  cam.cue_far = float(fit.far_z - dist);
  return cam;
}

}  // namespace capsim::render
