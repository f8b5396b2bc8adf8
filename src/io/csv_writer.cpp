#include "io/csv_writer.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "common/error.hpp"
#include "io/durable_file.hpp"

namespace capsim {

namespace {

const char* kHeader =
    "step,time_s,dt_s,plate_gap_m,displacement_percent,plate_force_N,lower_plate_force_N,broken_bonds,"
    "mean_fluid_pressure_Pa,fluid_released_fraction,max_density_deviation,kinetic_energy_J,max_speed_m_per_s,"
    "release_resultant_length";

std::size_t count_fields(const std::string& line) { return 1 + std::count(line.begin(), line.end(), ','); }

}  // namespace

void truncate_observables_csv(const std::string& path, std::int64_t last_step) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read (restart needs the run's observables.csv)");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.rfind(std::string(kHeader) + "\n", 0) != 0) throw Error(path + ": not a capsim observables.csv");
  const std::size_t fields = count_fields(kHeader);
  std::string kept = std::string(kHeader) + "\n";
  std::size_t at = kept.size();
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;  // partial last line
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    char* end = nullptr;
    const long long step = std::strtoll(line.c_str(), &end, 10);
    if (count_fields(line) != fields || end == line.c_str() || *end != ',' || step > last_step) break;
    kept += line + "\n";
  }
  write_file_durably(path, kept);
}

ObservablesCsv::ObservablesCsv(const std::string& path, bool append)
    : path_(path), file_(std::fopen(path.c_str(), append ? "a" : "w")) {
  if (!file_) throw IoError(os_failure(path_, "cannot open for writing"));
  if (!append) std::fprintf(file_, "%s\n", kHeader);
  flush();
}

void ObservablesCsv::flush() {
  // A torn last line (kill -9 mid-write) is cut by the restart; a failed write is an error now.
  if (std::ferror(file_) || std::fflush(file_) != 0) throw IoError(os_failure(path_, "cannot write"));
}

ObservablesCsv::~ObservablesCsv() {
  if (file_) std::fclose(file_);
}

void ObservablesCsv::write(const Observables& o) {
  std::fprintf(file_, "%lld,%.9e,%.6e,%.9e,%.6f,%.9e,%.9e,%lld,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n",
               static_cast<long long>(o.step), o.time, o.dt, o.plate_gap, 100.0 * o.displacement, o.plate_force,
               o.lower_plate_force, static_cast<long long>(o.broken_bonds), o.mean_fluid_pressure,
               o.fluid_released_fraction, o.max_density_deviation, o.kinetic_energy, o.max_speed,
               o.release_resultant_length);
  flush();
}

}  // namespace capsim
