#include "app/bench_command.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/command_checks.hpp"
#include "app/omp_wait_defaults.hpp"
#include "capsim/version.hpp"
#include "common/error.hpp"
#include "common/provenance.hpp"
#include "io/durable_file.hpp"
#include "io/output_target.hpp"
#include "simulation/simulation.hpp"

namespace capsim {
namespace {

namespace po = boost::program_options;

struct BenchScene {
  std::string name;
  std::string file;  // empty: built-in defaults
  std::vector<std::string> overrides;
};

// Built-in scenes. The plate starts in contact and moves at 2 m/s so that
// the timed window includes contact forces and, for the brittle ones,
// breakage (the physics is the validation preset's otherwise).
std::vector<BenchScene> builtin_scenes() {
  const std::vector<std::string> fast{"plates.speed=2", "shell.break_ratio=1.03"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), fast.begin(), fast.end());
    return extra;
  };
  return {{"paper-capsule-filled", "", with({})},
          {"paper-capsule-empty", "", with({"fluid.enabled=false"})},
          {"paper-capsule-fixed-dt-1e-10", "", with({"integrator.timestep=fixed", "integrator.dt=1e-10"})},
          {"capsule-10x-particles", "", with({"lattice.spacing=4.97e-7", "plates.width=4e-5"})},
          // 101^3 = 1,030,301 fluid particles between analytic walls, the plate moving in.
          {"fluid-box-1e6", "", with({"scene.geometry=fluid_box", "fluid_box.side=1.07e-4", "plates.model=wall"})}};
}

struct Measurement {
  std::size_t particles = 0;
  long steps = 0;
  double seconds = 0;
  StageTimes stages;
  double broken = 0;
  long neighbor_builds = 0;
};

Measurement measure(const BenchScene& s, int threads, long warmup, long steps) {
  const SceneConfig c = load_scene_file(s.file, s.overrides);
  Simulation sim(c, threads);
  for (long k = 0; k < warmup; ++k) sim.step();
  sim.times() = StageTimes{};
  const long builds_before = sim.neighbors().builds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) sim.step();
  Measurement m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.particles = sim.particles().size();
  m.steps = steps;
  m.stages = sim.times();
  m.broken = double(sim.bonds().broken_count());
  m.neighbor_builds = sim.neighbors().builds() - builds_before;
  return m;
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) * 1024.0;
}

nlohmann::json summarize(const BenchScene& s, int threads, std::vector<Measurement> runs) {
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.seconds < b.seconds; });
  const Measurement& med = runs[runs.size() / 2];
  const double ms = 1e3 * med.seconds / double(med.steps);
  const double pss = double(med.particles) * double(med.steps) / med.seconds;
  const auto per_step = [&](double t) { return 1e3 * t / double(med.steps); };
  nlohmann::json j = {{"scene", s.name},
                      {"threads", threads},
                      {"particles", med.particles},
                      {"steps", med.steps},
                      {"repeats", runs.size()},
                      {"ms_per_step", ms},
                      {"particle_steps_per_second", pss},
                      {"ns_per_particle_step", 1e9 / pss},
                      {"ms_per_step_min", 1e3 * runs.front().seconds / double(med.steps)},
                      {"ms_per_step_max", 1e3 * runs.back().seconds / double(med.steps)},
                      {"bonds_broken_in_window", med.broken},
                      {"neighbor_builds_per_step", double(med.neighbor_builds) / double(med.steps)},
                      {"peak_rss_bytes", peak_rss_bytes()}};
  j["stage_ms_per_step"] = {{"neighbor", per_step(med.stages.neighbor)},
                            {"density", per_step(med.stages.density)},
                            {"sph", per_step(med.stages.sph)},
                            {"bonds", per_step(med.stages.bonds)},
                            {"repulsion", per_step(med.stages.repulsion)},
                            {"integrate", per_step(med.stages.integrate)},
                            {"output", per_step(med.stages.output)}};
  return j;
}

void print_text(const nlohmann::json& j) {
  const auto& st = j["stage_ms_per_step"];
  std::printf(
      "%-30s T=%d  N=%7zu  %8.3f ms/step  %6.2f M particle-steps/s  %6.1f ns/particle-step"
      "  [neigh %.3f dens %.3f sph %.3f bonds %.3f rep %.3f integ %.3f ms; %.3f builds/step]\n",
      j["scene"].get<std::string>().c_str(), j["threads"].get<int>(), j["particles"].get<std::size_t>(),
      j["ms_per_step"].get<double>(), 1e-6 * j["particle_steps_per_second"].get<double>(),
      j["ns_per_particle_step"].get<double>(), st["neighbor"].get<double>(), st["density"].get<double>(),
      st["sph"].get<double>(), st["bonds"].get<double>(), st["repulsion"].get<double>(), st["integrate"].get<double>(),
      j["neighbor_builds_per_step"].get<double>());
  std::fflush(stdout);
}

}  // namespace

int bench_main(int argc, char** argv) {
  std::string scene;
  std::vector<std::string> sets;
  long steps = 500, warmup = 100;
  int repeats = 5;
  std::vector<int> thread_counts;
  bool json = false, defaults = false, overwrite = false;
  std::string output;
  po::options_description opts("bench options");
  opts.add_options()("scene", po::value(&scene), "scene file (default: the built-in scenes)")(
      "defaults", po::bool_switch(&defaults), "the built-in default scene (with --set) instead of the built-in set")(
      "set", po::value(&sets)->composing(), "override a key of --scene")("steps", po::value(&steps), "timed steps")(
      "warmup", po::value(&warmup), "untimed steps first")("repeats", po::value(&repeats), "repeats (median)")(
      "threads", po::value(&thread_counts)->multitoken(), "thread counts (default: 1 2)")(
      "json", po::bool_switch(&json), "one JSON object per scene and thread count")(
      "output,o", po::value(&output), "with --json: write the objects to this file (whole, at the end)")(
      "overwrite", po::bool_switch(&overwrite), "replace the bench file that -o FILE already is");
  po::positional_options_description pos;
  pos.add("scene", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
  po::notify(vm);
  if (steps < 1 || warmup < 0 || repeats < 1) throw Error("bench: --steps >= 1, --warmup >= 0, --repeats >= 1");
  if (!output.empty() && !json) throw Error("bench: -o FILE writes the --json objects: give --json too");
  if (!output.empty()) check_output_target({output, OutputKind::kBenchJson, overwrite, "capsim bench -o"});
  for (int t : thread_counts) check_threads(t, "bench");
  if (thread_counts.empty()) thread_counts = {1, 2};
  // No scene and no --set: the built-in set of scenes; --set needs a scene or --defaults.
  const bool builtin = scene.empty() && !defaults && sets.empty();
  if (!builtin) chosen_scene(scene, defaults, "bench");
  const std::vector<BenchScene> scenes =
      builtin ? builtin_scenes() : std::vector<BenchScene>{{scene.empty() ? "defaults" : scene, scene, sets}};
  if (!json)
    std::printf("capsim %s bench: %ld steps after %ld warm-up, median of %d; flags: %s; OpenMP wait: %s\n", kVersion,
                steps, warmup, repeats, CAPSIM_CXX_FLAGS, omp_wait_setting().c_str());
  omp_set_dynamic(0);  // teams of exactly the count each Simulation asks for
  std::string lines;   // -o FILE: the JSON objects, written at the end
  for (const auto& s : scenes)
    for (int t : thread_counts) {
      std::vector<Measurement> runs;
      for (int r = 0; r < repeats; ++r) runs.push_back(measure(s, t, warmup, steps));
      nlohmann::json j = summarize(s, t, runs);
      j["build_flags"] = CAPSIM_CXX_FLAGS;
      j["capsim_version"] = kVersion;
      j["provenance"] = provenance_json(build_provenance());
      j["omp_wait"] = omp_wait_setting();
      if (json && !output.empty())
        lines += j.dump() + "\n";
      else if (json)
        std::printf("%s\n", j.dump().c_str());
      else
        print_text(j);
    }
  if (!output.empty()) write_file_durably(output, lines);
  return 0;
}

}  // namespace capsim
