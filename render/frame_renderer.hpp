#pragma once
// Draws one frame into an image: spheres through the GL pipeline at
// `supersample` times the size, box-filtered down, then the overlays.
// Holds the GL context, so one FrameRenderer serves a whole sequence.
#include <string>

#include "camera.hpp"
#include "field_scale.hpp"
#include "gl_context.hpp"
#include "image.hpp"
#include "render_options.hpp"
#include "run_frame.hpp"
#include "sphere_pipeline.hpp"
#include "text.hpp"

namespace capsim::render {

struct FrameRequest {
  View view = View::Iso;
  CameraOptions camera;
  Visibility show;
  FieldScale scale;
  ImageSize size;
  int supersample = 2;
  double radius = 0;  // m
  Box framed;         // um: what the camera fits (shared by a sequence so it does not jump)
  std::string title;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const std::string& font_path);
  Image render(const Frame& frame, const FrameRequest& request);
  std::string gl_renderer() const { return context_.renderer(); }

 private:
  GlContext context_;
  SpherePipeline pipeline_;
  Font font_;
};

}  // namespace capsim::render
