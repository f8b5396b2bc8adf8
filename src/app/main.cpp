// capsim command line: run, check, config-doc.
#include <boost/program_options.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/analyze_command.hpp"
#include "app/bench_command.hpp"
#include "app/design_command.hpp"
#include "app/run_command.hpp"
#include "capsim/version.hpp"
#include "common/error.hpp"
#include "config/scene_config.hpp"
#include "lammps/lammps_export.hpp"
#include "scene/scene.hpp"
#ifdef CAPSIM_WITH_RENDER
#include "render_command.hpp"
#endif

namespace po = boost::program_options;
using namespace capsim;

namespace {

const char* kUsage =
    "usage: capsim <command> [options]\n"
    "commands:\n"
    "  run [SCENE] [--set k=v]... -o OUTDIR [--threads N] [--quiet]   compress a capsule\n"
    "  run --restart OUTDIR [--threads N] [--quiet]   continue an interrupted run from its checkpoint\n"
    "  check [SCENE] [--set k=v]...       validate a scene and print its particle counts\n"
    "  analyze RUNDIR [-o OUTDIR]         recompute the fracture and release analysis of a run\n"
    "  design [SCENE] --target-peak-force F [--free E,r_max] -o DIR   find shell parameters (capsim design --help)\n"
    "  render RUN.h5 [options] -o out.png     draw a frame (capsim render --help)\n"
    "  bench [--scene FILE] [--steps N] [--threads T...] [--json]   time steps (median of repeats)\n"
    "  export-lammps [SCENE] [--set k=v]... -o DIR   LAMMPS data file + input script of the scene\n"
    "  config-doc                         print the scene key reference (docs/config.md)\n"
    "  --version\n"
    "Without SCENE the built-in defaults are used (the paper's validation scene).\n";

po::variables_map parse(int argc, char** argv, po::options_description& opts) {
  po::positional_options_description pos;
  pos.add("scene", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
  po::notify(vm);
  return vm;
}

int cmd_run(int argc, char** argv) {
  RunOptions o;
  po::options_description opts("run options");
  opts.add_options()("scene", po::value(&o.scene), "scene file (INI)")(
      "set", po::value(&o.overrides)->composing(), "override a key: section.key=value")(
      "output,o", po::value(&o.output_dir), "output directory")(
      "restart", po::value(&o.restart_dir), "continue the run in this output directory from its checkpoint")(
      "threads", po::value(&o.threads), "OpenMP threads")(
      "overwrite", po::bool_switch(&o.overwrite), "replace the run that OUTDIR already holds")("quiet,q", po::bool_switch(&o.quiet), "no progress output")(
      "crash-after-steps", po::value(&o.crash_after_steps), "tests only: exit abruptly after this step");
  const po::variables_map vm = parse(argc, argv, opts);
  if (vm.count("threads") && o.threads < 1)
    throw Error("--threads " + std::to_string(o.threads) + ": expected a whole number >= 1");
  if (o.restart_dir.empty() && !vm.count("output"))
    throw po::error("the option '--output' is required (or --restart OUTDIR to continue a run)");
  if (!o.restart_dir.empty() && vm.count("output"))
    throw Error("--restart OUTDIR writes into OUTDIR: give no -o");
  if (!o.restart_dir.empty() && o.overwrite) throw Error("--restart continues the run in OUTDIR: give no --overwrite");
  return run_scene(o);
}

int cmd_check(int argc, char** argv) {
  std::string scene;
  std::vector<std::string> sets;
  po::options_description opts("check options");
  opts.add_options()("scene", po::value(&scene), "scene file")("set", po::value(&sets)->composing(), "override");
  parse(argc, argv, opts);
  const SceneConfig c = load_scene_file(scene, sets);
  const Scene s = build_scene(c);
  std::printf("scene ok: %s\nfluid %u, shell %u, plate %u particles, %zu bonds\nkb = %.6g N/m, h = %.6g m, "
              "sigma = %.6g m, alpha = %.6g, fluid mass = %.6g kg\n\n%s",
              c.name.c_str(), s.particles.fluid.size(), s.particles.shell.size(),
              s.particles.lower_plate.size() + s.particles.upper_plate.size(), s.bonds.size(), c.shell.kb(),
              c.support_radius(), c.sigma(), c.alpha(), s.fluid_particle_mass, c.resolved_ini.c_str());
  return 0;
}

int cmd_export_lammps(int argc, char** argv) {
  std::string scene, dir;
  std::vector<std::string> sets;
  po::options_description opts("export-lammps options");
  opts.add_options()("scene", po::value(&scene), "scene file")("set", po::value(&sets)->composing(), "override")(
      "output,o", po::value(&dir)->required(), "output directory");
  parse(argc, argv, opts);
  const LammpsExport e = export_lammps(load_scene_file(scene, sets), dir);
  for (const std::string& w : e.warnings) std::fprintf(stderr, "capsim export-lammps: warning: not exported: %s\n", w.c_str());
  std::printf("wrote %s and %s (%zu bond types); run: cd %s && lmp -in in.capsule [-var steps N] (default %ld)\n",
              e.data_file.c_str(), e.input_file.c_str(), e.bond_types, dir.c_str(), e.default_steps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "run") return cmd_run(argc - 1, argv + 1);
    if (cmd == "check") return cmd_check(argc - 1, argv + 1);
    if (cmd == "analyze") return analyze_main(argc - 1, argv + 1);
    if (cmd == "bench") return bench_main(argc - 1, argv + 1);
    if (cmd == "design") return design_main(argc - 1, argv + 1);
    if (cmd == "export-lammps") return cmd_export_lammps(argc - 1, argv + 1);
#ifdef CAPSIM_WITH_RENDER
    if (cmd == "render") return render_main(argc - 1, argv + 1);
#endif
    if (cmd == "config-doc") {
      std::fputs(config_reference_markdown().c_str(), stdout);
      return 0;
    }
    if (cmd == "--version") {
      std::printf("capsim %s\n", kVersion);
      return 0;
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    std::fprintf(stderr, "capsim: unknown command '%s'\n%s", cmd.c_str(), kUsage);
    return 2;
  } catch (const po::error& e) {
    std::fprintf(stderr, "capsim %s: %s\n%s", cmd.c_str(), e.what(), kUsage);
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "capsim: error: %s\n", e.what());
    return 3;
  } catch (const Error& e) {
    std::fprintf(stderr, "capsim: error: %s\n", e.what());
    return 2;
  }
}
