#include "frame_renderer.hpp"

#include <algorithm>

#include "colormap.hpp"
#include "hidden_columns.hpp"
#include "overlay.hpp"
#include "sphere_list.hpp"

namespace capsim::render {

namespace {

// Nearest first: hidden fragments then fail the depth test and skip their
// writes (llvmpipe still shades them, as the shader writes gl_FragDepth).
// The stable sort keeps ties in file order, so the image is reproducible.
void sort_front_to_back(std::vector<Sphere>& spheres, const Camera& camera) {
  const Eigen::RowVector4f z = camera.view.row(2);
  std::stable_sort(spheres.begin(), spheres.end(), [&](const Sphere& a, const Sphere& b) {
    return z.dot(Eigen::Vector4f(a.x, a.y, a.z, 1)) > z.dot(Eigen::Vector4f(b.x, b.y, b.z, 1));
  });
}

}  // namespace

FrameRenderer::FrameRenderer(const std::string& font_path) : font_(font_path) {}

Image FrameRenderer::render(const Frame& frame, const FrameRequest& r) {
  const Layout layout = make_layout(font_, r.size.width, r.size.height, r.title, r.scale, r.show);
  SphereStyle style{r.scale, r.show, std::nullopt, r.radius};
  if (r.view == View::Cutaway)
    style.clip = ClipPlane{r.camera.center.value_or(capsule_centre(frame)), r.camera.normal.normalized()};
  std::vector<Sphere> spheres = build_spheres(frame, style);
  const double aspect = double(layout.scene.w) / layout.scene.h;
  const Camera camera = frame_camera(r.view, r.camera, r.framed, sphere_box(spheres), aspect);
  sort_front_to_back(spheres, camera);
  drop_hidden_columns(spheres, eye_direction(r.view, r.camera), camera.orthographic);
  const int s = r.supersample;
  const Rect viewport{layout.scene.x * s, layout.scene.y * s, layout.scene.w * s, layout.scene.h * s};
  const auto& pixels =
      pipeline_.draw(spheres, camera, r.size.width * s, r.size.height * s, viewport, palette::kBackground);
  Image img = downsample_rgba(pixels, r.size.width, r.size.height, s);
  draw_overlay(img, font_, layout, r.title, r.scale, r.show);
  return img;
}

}  // namespace capsim::render
