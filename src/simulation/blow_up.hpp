#pragma once
// What the blow-up guard reports when a run goes unstable: the step, the
// particle, why it was flagged and the force term that pushes it hardest.
// BlowUpError carries the report so the run can write it to summary.json.
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/vec3.hpp"

namespace capsim {

struct BlowUpReport {
  std::int64_t step = 0;
  double time = 0;               // s
  std::int64_t particle = -1;    // index in run.h5; -1 for the upper plate itself
  std::string kind;              // fluid, shell, upper plate, ...
  Vec3 position = Vec3::Zero();  // m
  Vec3 velocity = Vec3::Zero();  // m/s
  std::string cause;             // what the guard saw
  std::string term;              // force term with the largest force on the particle
  double term_force = 0;         // N, that force's magnitude
  std::string message;           // all of the above in one line
};

class BlowUpError : public Error {
 public:
  explicit BlowUpError(BlowUpReport report) : Error(report.message), report_(std::move(report)) {}
  const BlowUpReport& report() const { return report_; }

 private:
  BlowUpReport report_;
};

}  // namespace capsim
