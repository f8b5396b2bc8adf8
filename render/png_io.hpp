#pragma once
// PNG files through libpng. Writing is atomic: the image goes to a temporary
// file beside the target, which is renamed over it only once complete, so a
// failed or interrupted render never leaves a half-written PNG.
#include <string>

#include "image.hpp"

namespace capsim::render {

void write_png(const std::string& path, const Image& img);  // throws capsim::Error
Image read_png(const std::string& path);                    // any PNG, as 8-bit RGB; throws capsim::Error

}  // namespace capsim::render
