#include "io/run_analysis_io.hpp"

#include <exception>

#include "analysis/summary_keys.hpp"
#include "io/analysis_writer.hpp"
#include "io/run_record_reader.hpp"

namespace capsim {

RunAnalysis analyze_and_write(hid_t file, const AnalysisOptions& options) {
  RunAnalysis a = analyze_run(read_run_record(file), options);
  write_analysis(file, a);
  return a;
}

nlohmann::json analyze_open_run_file(hid_t file) {
  try {
    return analysis_summary(analyze_and_write(file));
  } catch (const std::exception& e) {
    nlohmann::json j;
    put_summary_key(j, "analysis_error", e.what());
    return j;
  }
}

}  // namespace capsim
