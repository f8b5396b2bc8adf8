#include "app/analyze_command.hpp"

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "io/analysis_writer.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_analysis_io.hpp"
#include "io/run_record_reader.hpp"

namespace capsim {
namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

struct AnalyzeOptions {
  std::string run_dir, output_dir;
  double min_crack_area_factor = 1.0;
  bool quiet = false;
};

nlohmann::json read_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": missing (expected a capsim run directory with summary.json and run.h5)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

void write_summary(const fs::path& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!(out << j.dump(2) << "\n")) throw Error(path.string() + ": cannot write");
}

void report(const RunAnalysis& a, const fs::path& where) {
  const double u = a.release.directions.uniformity_index;
  std::printf("%s: %s, %zu crack(s), %zu broken bonds; release uniformity %s (%zu exits)\n", where.c_str(),
              a.fracture.mode.c_str(), a.fracture.cracks.size(), a.fracture.broken,
              std::isfinite(u) ? std::to_string(u).c_str() : "undefined", a.release.exits);
}

int analyze(const AnalyzeOptions& o) {
  const fs::path dir(o.run_dir), h5path = dir / "run.h5";
  if (!fs::exists(h5path)) throw Error(h5path.string() + ": missing (expected a capsim run directory)");
  nlohmann::json summary = read_summary(dir / "summary.json");
  AnalysisOptions options;
  options.fracture.min_area_factor = o.min_crack_area_factor;
  RunAnalysis a;
  fs::path out_dir = dir;
  if (o.output_dir.empty()) {
    h5::Handle f = h5::open_file_readwrite(h5path.string());
    a = analyze_and_write(f.id(), options);
  } else {
    out_dir = o.output_dir;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw Error(out_dir.string() + ": cannot create output directory (" + ec.message() + ")");
    {
      h5::Handle f = h5::open_file_readonly(h5path.string());
      a = analyze_run(read_run_record(f.id()), options);
    }
    h5::Handle out = h5::create_file((out_dir / "analysis.h5").string());
    write_analysis(out.id(), a);
  }
  summary.erase("analysis_error");
  summary.update(analysis_summary(a));
  write_summary(out_dir / "summary.json", summary);
  if (!o.quiet) report(a, out_dir);
  return 0;
}

}  // namespace

int analyze_main(int argc, char** argv) {
  AnalyzeOptions o;
  po::options_description opts("analyze options");
  opts.add_options()("rundir", po::value(&o.run_dir)->required(), "run directory (run.h5 + summary.json)")(
      "output,o", po::value(&o.output_dir), "write summary.json and analysis.h5 here; RUNDIR is only read")(
      "min-crack-area-factor", po::value(&o.min_crack_area_factor)->default_value(1.0),
      "minimum crack area in units of (shell thickness)^2")("quiet,q", po::bool_switch(&o.quiet), "no summary line");
  po::positional_options_description pos;
  pos.add("rundir", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
  po::notify(vm);
  if (!(o.min_crack_area_factor > 0))
    throw Error("--min-crack-area-factor " + std::to_string(o.min_crack_area_factor) + ": expected a number > 0");
  return analyze(o);
}

}  // namespace capsim
