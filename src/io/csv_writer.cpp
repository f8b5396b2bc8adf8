#include "io/csv_writer.hpp"

#include "common/error.hpp"

namespace capsim {

ObservablesCsv::ObservablesCsv(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw Error(path + ": cannot write");
  std::fprintf(file_,
               "step,time_s,dt_s,plate_gap_m,displacement_percent,plate_force_N,lower_plate_force_N,broken_bonds,"
               "mean_fluid_pressure_Pa,fluid_released_fraction,max_density_deviation,kinetic_energy_J,"
               "max_speed_m_per_s,release_resultant_length\n");
  std::fflush(file_);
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
  std::fflush(file_);
}

}  // namespace capsim
