#include "text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <vector>

#include "common/error.hpp"

namespace capsim::render {
namespace {

std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    char32_t cp = len == 1 ? c : c & (0x7F >> len);
    for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += std::size_t(len);
  }
  return out;
}

FT_Face face(void* f) { return static_cast<FT_Face>(f); }

}  // namespace

Font::Font(const std::string& path) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw Error("cannot initialise FreeType");
  library_ = lib;
  FT_Face f = nullptr;
  if (FT_New_Face(lib, path.c_str(), 0, &f)) {
    FT_Done_FreeType(lib);
    throw Error("--font " + path + ": cannot load the font (Debian: apt-get install fonts-dejavu-core)");
  }
  face_ = f;
  set_pixel_size(16);
}

Font::~Font() {
  FT_Done_Face(face(face_));
  FT_Done_FreeType(static_cast<FT_Library>(library_));
}

void Font::set_pixel_size(int px) {
  px_ = px;
  FT_Set_Pixel_Sizes(face(face_), 0, FT_UInt(px));
}

int Font::ascent() const { return int(face(face_)->size->metrics.ascender >> 6); }
int Font::descent() const { return int(-face(face_)->size->metrics.descender >> 6); }

// Walks the glyphs of text, calling glyph(bitmap_glyph_slot, pen_x) for each; returns the advance.
template <typename Glyph>
int Font::layout(const std::string& text, Glyph&& glyph) {
  FT_Face f = face(face_);
  long pen = 0;  // 26.6 fixed point
  FT_UInt previous = 0;
  for (char32_t cp : decode_utf8(text)) {
    const FT_UInt index = FT_Get_Char_Index(f, cp);
    if (previous && index && FT_HAS_KERNING(f)) {
      FT_Vector k;
      FT_Get_Kerning(f, previous, index, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    if (FT_Load_Glyph(f, index, FT_LOAD_RENDER)) continue;
    glyph(f->glyph, int((pen + 32) >> 6));
    pen += f->glyph->advance.x;
    previous = index;
  }
  return int((pen + 32) >> 6);
}

int Font::width(const std::string& text) {
  return layout(text, [](FT_GlyphSlot, int) {});
}

int Font::draw(Image& img, int x, int y, const std::string& text, Rgb8 color) {
  return layout(text, [&](FT_GlyphSlot g, int pen) {
    const FT_Bitmap& bm = g->bitmap;
    for (unsigned row = 0; row < bm.rows; ++row)
      for (unsigned col = 0; col < bm.width; ++col)
        blend_pixel(img, x + pen + g->bitmap_left + int(col), y - g->bitmap_top + int(row), color,
                    bm.buffer[row * unsigned(bm.pitch) + col]);
  });
}

}  // namespace capsim::render
