#pragma once
// The GL side of a frame: an offscreen framebuffer (colour + 32-bit float
// depth), the impostor program and the instance buffer. Create it once per
// context; it reallocates the framebuffer only when the size changes.
#include <cstdint>
#include <vector>

#include "camera.hpp"
#include "image.hpp"
#include "sphere_list.hpp"

namespace capsim::render {

class SpherePipeline {
 public:
  SpherePipeline();  // needs a current GlContext; throws capsim::Error
  ~SpherePipeline();
  SpherePipeline(const SpherePipeline&) = delete;
  SpherePipeline& operator=(const SpherePipeline&) = delete;

  // Clears a width x height target to `background`, draws the spheres into
  // `viewport` (top-left origin, pixels) and returns the pixels as
  // glReadPixels gives them: RGBA, bottom row first.
  const std::vector<std::uint8_t>& draw(const std::vector<Sphere>& spheres, const Camera& camera, int width, int height,
                                        Rect viewport, Rgb8 background);

 private:
  void resize(int width, int height);
  void release_target();

  unsigned program_ = 0, vao_ = 0, vbo_ = 0;
  unsigned fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;
  int width_ = 0, height_ = 0;
  int loc_view_ = -1, loc_projection_ = -1, loc_orthographic_ = -1, loc_light_ = -1, loc_cue_ = -1;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace capsim::render
