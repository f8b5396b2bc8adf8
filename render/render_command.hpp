#pragma once
// `capsim render`: draws frames of a run file into PNG images, headless
// (docs/rendering.md). argv[0] is "render". Returns the exit status:
// 0 ok, 2 bad input (message on stderr), 1 a rendering failure.
namespace capsim {

int render_main(int argc, char** argv);

}  // namespace capsim
