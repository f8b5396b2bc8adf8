#pragma once
// `capsim design [SCENE] --target-peak-force F [--target-displacement D]
// [--free E,r_max] [--bounds E=lo:hi,...] [--jobs J] -o DIR [--set k=v]...`:
// finds shell parameters that make the capsule rupture at the target by
// searching over solver runs (docs/design.md). Every run is a child process
// `capsim run` writing DIR/run-NNN; DIR/design.json and DIR/design.csv
// list them all with the final parameters.
namespace capsim {

// Exit status: 0 targets met, 1 tolerance not met (max runs, stalled),
// 2 bad input, 3 target unreachable within the bounds (or no usable runs),
// 130 interrupted.
int design_main(int argc, char** argv);

}  // namespace capsim
