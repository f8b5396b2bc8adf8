#pragma once
// `capsim analyze RUNDIR [-o OUTDIR]`: recomputes the fracture and release
// analysis of a finished run from its run.h5 (the same code a run calls at
// its end) and rewrites the analysis keys of summary.json and /analysis in
// run.h5; with -o, RUNDIR is only read and OUTDIR receives summary.json and
// analysis.h5 (the /analysis group alone).
namespace capsim {

int analyze_main(int argc, char** argv);

}  // namespace capsim
