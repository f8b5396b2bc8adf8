#include "app/analyze_command.hpp"

#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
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

// summary.json as a run writes it: an object with at least its status and step count,
// so that a file of another shape is named here, not met as a JSON type error later.
nlohmann::json read_summary(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path.string() + ": missing (expected a capsim run directory with summary.json and run.h5)");
  if (fs::is_directory(path, ec)) throw Error(path.string() + ": is a directory, expected the run's summary.json");
  errno = 0;
  std::ifstream in(path);
  if (!in) throw IoError(path.string() + ": cannot open (" + std::strerror(errno ? errno : EIO) + ")");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    if (in.bad()) throw IoError(path.string() + ": cannot read (" + std::strerror(errno ? errno : EIO) + ")");
    throw Error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  const auto wrong = [&](const std::string& what) {
    throw Error(path.string() + ": not a capsim run summary: " + what + " (docs/file-format.md)");
  };
  if (!j.is_object()) wrong(std::string("a JSON ") + j.type_name() + ", expected an object");
  if (!j.contains("status") || !j["status"].is_string()) wrong("no \"status\" string");
  if (!j.contains("steps") || !j["steps"].is_number_integer()) wrong("no \"steps\" whole number");
  return j;
}

void write_summary(const fs::path& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!(out << j.dump(2) << "\n"))
    throw IoError(path.string() + ": cannot write (" + std::strerror(errno ? errno : EIO) + ")");
}

// Runs `read` on run.h5; an error of HDF5 or of the record reader gets the file's name.
template <typename F>
RunAnalysis from_run_file(const fs::path& h5path, F read) {
  try {
    return read();
  } catch (const IoError&) {
    throw;
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (msg.find(h5path.string()) != std::string::npos) throw;
    throw Error(h5path.string() + ": " + msg + " (truncated, corrupt or not a capsim run file?)");
  }
}

void report(const RunAnalysis& a, const fs::path& where) {
  const double u = a.release.directions.uniformity_index;
  std::printf("%s: %s, %zu crack(s), %zu broken bonds; release uniformity %s (%zu exits)\n", where.c_str(),
              a.fracture.mode.c_str(), a.fracture.cracks.size(), a.fracture.broken,
              std::isfinite(u) ? std::to_string(u).c_str() : "undefined", a.release.exits);
}

int analyze(const AnalyzeOptions& o) {
  const fs::path dir(o.run_dir), h5path = dir / "run.h5";
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw Error(dir.string() + ": no such run directory");
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": not a directory (expected a capsim run directory)");
  if (!fs::exists(h5path, ec)) throw Error(h5path.string() + ": missing (expected a capsim run directory)");
  if (!fs::is_regular_file(h5path, ec)) throw Error(h5path.string() + ": not a file (expected the run's run.h5)");
  nlohmann::json summary = read_summary(dir / "summary.json");
  AnalysisOptions options;
  options.fracture.min_area_factor = o.min_crack_area_factor;
  RunAnalysis a;
  fs::path out_dir = dir;
  if (o.output_dir.empty()) {
    a = from_run_file(h5path, [&] {
      h5::Handle f = h5::open_file_readwrite(h5path.string());
      return analyze_and_write(f.id(), options);
    });
  } else {
    out_dir = o.output_dir;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw IoError(out_dir.string() + ": cannot create output directory (" + ec.message() + ")");
    a = from_run_file(h5path, [&] {
      h5::Handle f = h5::open_file_readonly(h5path.string());
      return analyze_run(read_run_record(f.id()), options);
    });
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
