#pragma once
// An 8-bit RGB image, row 0 at the top, and the few pixel operations the
// overlays need. Integer arithmetic only, so the bytes are reproducible.
#include <cstdint>
#include <vector>

namespace capsim::render {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;  // top-left origin, pixels
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h, Rgb8 fill);
  std::uint8_t* at(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
  const std::uint8_t* at(int x, int y) const { return rgb.data() + 3 * (std::size_t(y) * width + x); }
};

// Box-filters a bottom-up RGBA buffer of (width*factor) x (height*factor)
// pixels (as glReadPixels returns it) into a top-down RGB image.
Image downsample_rgba(const std::vector<std::uint8_t>& rgba, int width, int height, int factor);

void fill_rect(Image& img, Rect r, Rgb8 c);
void stroke_rect(Image& img, Rect r, Rgb8 c);  // 1-pixel outline
// Blends c over the pixel with coverage alpha in 0..255 (clipped to the image).
void blend_pixel(Image& img, int x, int y, Rgb8 c, int alpha);

}  // namespace capsim::render
