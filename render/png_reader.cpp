#include <png.h>

#include <cstring>

#include "common/error.hpp"
#include "png_io.hpp"

namespace capsim::render {

Image read_png(const std::string& path) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) throw Error(path + ": cannot read PNG: " + pi.message);
  pi.format = PNG_FORMAT_RGB;
  Image img(int(pi.width), int(pi.height), Rgb8{});
  if (!png_image_finish_read(&pi, nullptr, img.rgb.data(), 0, nullptr)) {
    png_image_free(&pi);
    throw Error(path + ": cannot read PNG: " + pi.message);
  }
  return img;
}

}  // namespace capsim::render
