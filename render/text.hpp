#pragma once
// Text drawn into an Image with FreeType (anti-aliased grey glyphs, kerning).
// Strings are UTF-8.
#include <string>

#include "image.hpp"

namespace capsim::render {

class Font {
 public:
  explicit Font(const std::string& path);  // throws capsim::Error if the font cannot be loaded
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  void set_pixel_size(int px);
  int pixel_size() const { return px_; }
  int ascent() const;   // pixels above the baseline
  int descent() const;  // pixels below the baseline (positive)
  int width(const std::string& text);
  // Draws text with its baseline at y, starting at x; returns the advance.
  int draw(Image& img, int x, int y, const std::string& text, Rgb8 color);

 private:
  template <typename Glyph>
  int layout(const std::string& text, Glyph&& glyph);
  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int px_ = 0;
};

}  // namespace capsim::render
