#pragma once
// `capsim bench`: time steps of fixed scenes (built-in or a scene file) after
// a warm-up, median over repeats, with the split by stage; text or JSON.
namespace capsim {

int bench_main(int argc, char** argv);

}  // namespace capsim
