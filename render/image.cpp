#include "image.hpp"

#include <algorithm>

namespace capsim::render {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h), rgb(std::size_t(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Image downsample_rgba(const std::vector<std::uint8_t>& rgba, int width, int height, int factor) {
  Image out(width, height, Rgb8{});
  const int src_w = width * factor, src_h = height * factor;
  const int n = factor * factor;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int sum[3] = {n / 2, n / 2, n / 2};  // round to nearest
      for (int dy = 0; dy < factor; ++dy) {
        const int src_row = src_h - 1 - (y * factor + dy);  // flip: GL rows start at the bottom
        const std::uint8_t* p = rgba.data() + 4 * (std::size_t(src_row) * src_w + std::size_t(x) * factor);
        for (int dx = 0; dx < factor; ++dx, p += 4) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      std::uint8_t* q = out.at(x, y);
      for (int c = 0; c < 3; ++c) q[c] = std::uint8_t(sum[c] / n);
    }
  }
  return out;
}

void fill_rect(Image& img, Rect r, Rgb8 c) {
  const int x0 = std::max(r.x, 0), x1 = std::min(r.x + r.w, img.width);
  const int y0 = std::max(r.y, 0), y1 = std::min(r.y + r.h, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
}

void stroke_rect(Image& img, Rect r, Rgb8 c) {
  fill_rect(img, {r.x, r.y, r.w, 1}, c);
  fill_rect(img, {r.x, r.y + r.h - 1, r.w, 1}, c);
  fill_rect(img, {r.x, r.y, 1, r.h}, c);
  fill_rect(img, {r.x + r.w - 1, r.y, 1, r.h}, c);
}

void blend_pixel(Image& img, int x, int y, Rgb8 c, int alpha) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || alpha <= 0) return;
  alpha = std::min(alpha, 255);
  std::uint8_t* p = img.at(x, y);
  const std::uint8_t src[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) p[k] = std::uint8_t((src[k] * alpha + p[k] * (255 - alpha) + 127) / 255);
}

}  // namespace capsim::render
