#pragma once
// Executes a parsed `capsim render` request: opens the run, picks the frames,
// checks the output path, fixes one colour scale and one camera framing for
// all frames, then renders and writes each image.
#include "render_options.hpp"

namespace capsim::render {

void run_render_job(const RenderOptions& options);  // throws capsim::Error on bad input

}  // namespace capsim::render
