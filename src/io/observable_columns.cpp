#include "io/observable_columns.hpp"

#include <cstdio>
#include <cstring>

#include "io/run_file_layout.hpp"

namespace capsim {

namespace {

// The CSV header's spelling of an H5MD unit string; empty for a pure number or a percentage.
std::string csv_unit_suffix(const std::string& unit) {
  if (unit == "1" || unit == "0.01") return "";
  if (unit == "m s-1") return "_m_per_s";
  return "_" + unit;
}

}  // namespace

std::string csv_column_name(const ObservableColumn& c) { return c.name + csv_unit_suffix(c.unit); }

std::string csv_cell(const ObservableColumn& c, const Observables& o) {
  char cell[64];
  const double v = c.value(o);
  if (std::strcmp(c.csv_format, "%lld") == 0)
    std::snprintf(cell, sizeof cell, "%lld", static_cast<long long>(v));
  else
    std::snprintf(cell, sizeof cell, c.csv_format, v);
  return cell;
}

std::string run_file_observable_path(const ObservableColumn& c) {
  return std::string(layout::kObservables) + "/" + c.name;
}

}  // namespace capsim
