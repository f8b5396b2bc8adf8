#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "common/error.hpp"
#include "png_io.hpp"

namespace capsim::render {
namespace {

// Writes img to an open file; false on a libpng error. Only plain data lives
// across setjmp, as libpng's longjmp error handling requires.
bool encode(FILE* f, const Image& img, const std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  // Level 3 with the "up" filter: about as small as the default here at a third of the time.
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// mkstemp creates 0600 files; give the image the usual umask-based mode.
void set_default_mode(int fd) {
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
}

}  // namespace

void write_png(const std::string& path, const Image& img) {
  const std::filesystem::path target(path);
  std::string tmp = (target.parent_path() / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = mkstemp(tmp.data());
  if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
  set_default_mode(fd);
  FILE* f = fdopen(fd, "wb");
  std::vector<png_bytep> rows(std::size_t(img.height));
  for (int y = 0; y < img.height; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(img.at(0, y));
  bool ok = f && encode(f, img, rows);
  ok = ok && std::fflush(f) == 0;
  const int saved = errno;
  if (f ? std::fclose(f) != 0 : close(fd) != 0) ok = false;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = ok ? errno : saved;
    std::remove(tmp.c_str());
    throw Error("cannot write " + path + ": " + (err ? std::strerror(err) : "PNG encoding failed"));
  }
}

}  // namespace capsim::render
