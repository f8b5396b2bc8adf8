// capsim command line: run, check, analyze, design, render, bench,
// export-lammps, export-h5md, config-doc, file-format-doc. Every failure ends here as one line on stderr,
// `capsim: error: ...`, and the exit status of common/exit_status.hpp.
#include <boost/program_options.hpp>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <new>

#include "app/analyze_command.hpp"
#include "app/bench_command.hpp"
#include "app/command_checks.hpp"
#include "app/design_command.hpp"
#include "app/export_h5md_command.hpp"
#include "app/omp_wait_defaults.hpp"
#include "common/error.hpp"
#include "common/exit_status.hpp"
#include "common/provenance.hpp"
#include "config/scene_config.hpp"
#include "io/file_format_doc.hpp"
#include "io/output_target.hpp"
#include "lammps/lammps_export.hpp"
#include "run/run_scene.hpp"
#include "scene/scene.hpp"
#include "scene/scene_size_estimate.hpp"
#include "scene/sphere_quad_shell.hpp"
#ifdef CAPSIM_WITH_RENDER
#include "render_command.hpp"
#endif

namespace po = boost::program_options;
using namespace capsim;

namespace {

const char* kUsage =
    "usage: capsim <command> [options]\n"
    "commands:\n"
    "  run SCENE|--defaults [--set k=v]... [--strict] -o OUTDIR [--threads N] [--quiet]   compress a capsule\n"
    "  run --restart OUTDIR [--threads N] [--quiet]   continue an interrupted run from its checkpoint\n"
    "  check SCENE|--defaults [--set k=v]... [--strict]   validate a scene and print its particle counts\n"
    "  analyze RUNDIR [-o OUTDIR [--overwrite]]   recompute the fracture and release analysis of a run\n"
    "  design SCENE|--defaults --target-peak-force F [--free E,r_max] -o DIR   find shell parameters (capsim design "
    "--help)\n"
    "  render RUN.h5 [options] -o out.png     draw a frame (capsim render --help)\n"
    "  bench [--scene FILE|--defaults] [--steps N] [--threads T...] [--json [-o FILE]]   time steps (median of "
    "repeats)\n"
    "  export-lammps SCENE|--defaults [--set k=v]... [--strict] -o DIR [--overwrite]   LAMMPS data file + input "
    "script\n"
    "  export-h5md RUN -o FILE [--overwrite]   a copy of RUN's run.h5 in nm and ps (for MDAnalysis)\n"
    "  config-doc                         print the scene key reference (docs/config.md)\n"
    "  file-format-doc                    print the run file reference (docs/file-format.md)\n"
    "  provenance                         print this binary's commit, dirty flag, physics fingerprint, build id\n"
    "  --version                          print the version and the physics fingerprint\n"
    "--defaults uses the built-in defaults (the paper's validation scene) instead of a scene file.\n"
    "A --set of a key the scene's physics does not use is a warning; --strict makes it an error.\n"
    "Exit status: 0 done, 1 numerical failure, 2 bad input, 3 I/O failure, 4 out of memory,\n"
    "5 internal error, 128+signal interrupted (SIGINT 130, SIGTERM 143, SIGHUP 129).\n";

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
  bool defaults = false, strict = false;
  po::options_description opts("run options");
  opts.add_options()("scene", po::value(&o.scene), "scene file (INI)")(
      "defaults", po::bool_switch(&defaults), "use the built-in default scene (no scene file)")(
      "set", po::value(&o.overrides)->composing(), "override a key: section.key=value")(
      "output,o", po::value(&o.output_dir), "output directory")(
      "restart", po::value(&o.restart_dir), "continue the run in this output directory from its checkpoint")(
      "threads", po::value(&o.threads),
      "OpenMP threads (default: OMP_NUM_THREADS, else the cores the load average leaves free)")(
      "overwrite", po::bool_switch(&o.overwrite), "replace the run that OUTDIR already holds")(
      "strict", po::bool_switch(&strict), "a --set of a key the scene does not use is an error")(
      "quiet,q", po::bool_switch(&o.quiet), "no progress output")("crash-after-steps", po::value(&o.crash_after_steps),
                                                                  "tests only: exit abruptly after this step");
  const po::variables_map vm = parse(argc, argv, opts);
  if (vm.count("threads")) check_threads(o.threads, "run");
  if (o.restart_dir.empty() && !vm.count("output"))
    throw po::error("the option '--output' is required (or --restart OUTDIR to continue a run)");
  if (!o.restart_dir.empty() && vm.count("output")) throw Error("--restart OUTDIR writes into OUTDIR: give no -o");
  if (!o.restart_dir.empty() && o.overwrite) throw Error("--restart continues the run in OUTDIR: give no --overwrite");
  if (!o.restart_dir.empty() && defaults)
    throw Error("--restart continues a run with the configuration stored in its run.h5: give no --defaults");
  if (o.restart_dir.empty()) {
    chosen_scene(o.scene, defaults, "run");
    // Refuse a scene too large for this machine before the output folder is made.
    const SceneConfig c = load_scene_file(o.scene, o.overrides);
    check_idle_overrides(c, strict, "run");
    require_scene_fits(c);
  }
  return run_scene(o);
}

// The sphere_quad shell's layers, mesh and bond counts (scene/sphere_quad_shell.hpp).
void print_sphere_quad(const SceneConfig& c) {
  const SphereQuadGeometry g = sphere_quad_geometry(c);
  const SphereQuadCounts n = sphere_quad_counts(g.cells, c.shell.layers, c.shell.next_nearest_bonds);
  std::printf("shell sphere_quad: %d layers at r =", c.shell.layers);
  for (double r : g.radii) std::printf(" %.6g", r);
  std::printf(
      " m, cube-sphere n = %d (%zu particles a layer), mean edge %.4g m (%.4g x lattice.spacing); "
      "%zu bonds within layers, %zu between\n",
      g.cells, n.particles / g.radii.size(), g.mean_edge, g.mean_edge / c.lattice.spacing, n.in_layer_bonds,
      n.between_layer_bonds);
}

int cmd_check(int argc, char** argv) {
  std::string scene;
  bool defaults = false, strict = false;
  std::vector<std::string> sets;
  po::options_description opts("check options");
  opts.add_options()("scene", po::value(&scene), "scene file")("set", po::value(&sets)->composing(), "override")(
      "defaults", po::bool_switch(&defaults), "use the built-in default scene")(
      "strict", po::bool_switch(&strict), "a --set of a key the scene does not use is an error");
  parse(argc, argv, opts);
  chosen_scene(scene, defaults, "check");
  const SceneConfig c = load_scene_file(scene, sets);
  check_idle_overrides(c, strict, "check");
  const Scene s = build_scene(c);  // refuses a scene too large for this machine first
  const SceneSizeEstimate e = estimate_scene_size(c);
  const std::optional<double> available = available_memory_bytes();
  const bool morris = c.fluid.viscosity_law == ViscosityLaw::Morris;  // no alpha (fluid.viscosity_law)
  std::printf(
      "scene ok: %s\nfluid %u, shell %u, plate %u particles, %zu bonds\nkb = %.6g N/m, h = %.6g m, "
      "sigma = %.6g m, %s = %.6g, fluid mass = %.6g kg\nmemory estimate %s (%s available)\n",
      c.name.c_str(), s.particles.fluid.size(), s.particles.shell.size(),
      s.particles.lower_plate.size() + s.particles.upper_plate.size(), s.bonds.size(), c.shell.kb(), c.support_radius(),
      c.sigma(), morris ? "Morris viscosity mu (Pa s)" : "alpha", morris ? c.fluid.dynamic_viscosity : c.alpha(),
      s.fluid_particle_mass, format_bytes(e.bytes).c_str(), available ? format_bytes(*available).c_str() : "unknown");
  if (c.geometry.kind == Geometry::Capsule && c.shell.lattice == ShellLattice::SphereQuad) print_sphere_quad(c);
  std::printf("\n%s", c.resolved_ini.c_str());
  const std::vector<IdleKey> idle = idle_keys(c);
  if (!idle.empty()) std::printf("# set but not used by this scene's physics:\n");
  for (const IdleKey& k : idle)
    std::printf("#   %s = %s (%s): %s\n", k.given.key.c_str(), k.given.value.c_str(), k.given.origin.c_str(),
                k.why.c_str());
  return 0;
}

int cmd_export_lammps(int argc, char** argv) {
  std::string scene, dir;
  bool defaults = false, strict = false, overwrite = false;
  std::vector<std::string> sets;
  po::options_description opts("export-lammps options");
  opts.add_options()("scene", po::value(&scene), "scene file")("set", po::value(&sets)->composing(), "override")(
      "output,o", po::value(&dir)->required(), "output directory")("defaults", po::bool_switch(&defaults),
                                                                   "use the built-in default scene")(
      "strict", po::bool_switch(&strict), "a --set of a key the scene does not use is an error")(
      "overwrite", po::bool_switch(&overwrite), "replace the export that DIR already holds");
  parse(argc, argv, opts);
  chosen_scene(scene, defaults, "export-lammps");
  check_output_target({dir, OutputKind::kLammpsFolder, overwrite, "capsim export-lammps -o"});
  const SceneConfig c = load_scene_file(scene, sets);
  check_idle_overrides(c, strict, "export-lammps");
  const LammpsExport e = export_lammps(c, dir);
  for (const std::string& w : e.warnings)
    std::fprintf(stderr, "capsim export-lammps: warning: not exported: %s\n", w.c_str());
  for (const std::string& k : e.dropped_keys)
    std::fprintf(stderr, "capsim export-lammps: warning: dropped key %s\n", k.c_str());
  std::printf("wrote %s and %s (%zu bond types); run: cd %s && lmp -in in.capsule [-var steps N] (default %ld)\n",
              e.data_file.c_str(), e.input_file.c_str(), e.bond_types, dir.c_str(), e.default_steps);
  return 0;
}

int dispatch(const std::string& cmd, int argc, char** argv) {
  if (cmd == "run") return cmd_run(argc - 1, argv + 1);
  if (cmd == "check") return cmd_check(argc - 1, argv + 1);
  if (cmd == "analyze") return analyze_main(argc - 1, argv + 1);
  if (cmd == "bench") return bench_main(argc - 1, argv + 1);
  if (cmd == "design") return design_main(argc - 1, argv + 1);
  if (cmd == "export-lammps") return cmd_export_lammps(argc - 1, argv + 1);
  if (cmd == "export-h5md") return export_h5md_main(argc - 1, argv + 1);
#ifdef CAPSIM_WITH_RENDER
  if (cmd == "render") return render_main(argc - 1, argv + 1);
#endif
  if (cmd == "config-doc" || cmd == "file-format-doc" || cmd == "--version" || cmd == "provenance" || cmd == "--help" ||
      cmd == "-h" || cmd == "help") {
    if (argc > 2) throw Error(cmd + " takes no arguments (got '" + argv[2] + "')");
    if (cmd == "config-doc")
      std::fputs(config_reference_markdown().c_str(), stdout);
    else if (cmd == "file-format-doc")
      std::fputs(file_format_markdown().c_str(), stdout);
    else if (cmd == "--version")
      std::printf("%s\n", version_line().c_str());
    else if (cmd == "provenance")
      std::printf("%s\n", provenance_json(build_provenance()).dump(2).c_str());
    else
      std::fputs(kUsage, stdout);
    return exit_status::kDone;
  }
  std::fprintf(stderr, "capsim: error: unknown command '%s'\n%s", cmd.c_str(), kUsage);
  return exit_status::kBadInput;
}

}  // namespace

// capsim's OpenMP wait default, set before libgomp's constructor (linked into this binary, without a
// priority, so after every prioritised one) reads the environment: app/omp_wait_defaults.hpp.
__attribute__((constructor(101))) static void omp_wait_defaults_before_libgomp() { apply_omp_wait_defaults(); }

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return exit_status::kBadInput;
  }
  const std::string cmd = argv[1];
  // One line per failure and the documented status; nothing escapes as an abort.
  try {
    return dispatch(cmd, argc, argv);
  } catch (const po::error& e) {
    std::fprintf(stderr, "capsim: error: %s: %s (capsim --help for usage)\n", cmd.c_str(), e.what());
    return exit_status::kBadInput;
  } catch (const IoError& e) {
    std::fprintf(stderr, "capsim: error: %s\n", e.what());
    return exit_status::kIoFailure;
  } catch (const Error& e) {
    std::fprintf(stderr, "capsim: error: %s\n", e.what());
    return exit_status::kBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "capsim: error: out of memory (an allocation failed; the scene's estimate fitted the "
                 "memory available when it started): use fewer particles or free memory\n");
    return exit_status::kOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capsim: error: internal error: %s (a bug in capsim; please report it)\n", e.what());
    return exit_status::kInternalError;
  } catch (...) {
    std::fprintf(stderr, "capsim: error: internal error: an unknown exception (a bug in capsim; please report it)\n");
    return exit_status::kInternalError;
  }
}
