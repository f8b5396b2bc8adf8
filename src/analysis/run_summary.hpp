#pragma once
// The numbers a run reports in summary.json, accumulated from its
// observable rows (peak force, displacement at peak) and its final state.
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/observables.hpp"
#include "simulation/simulation.hpp"

namespace capsim {

// The paper's Table 1 particle counts, for the comparison in the summary.
inline constexpr long kPaperFluidParticles = 5731;
inline constexpr long kPaperShellParticles = 5604;

class RunSummary {
 public:
  void record(const Observables& o);
  nlohmann::json to_json(const Simulation& sim, double wall_seconds, int threads, const std::string& status) const;
  double peak_force() const { return peak_force_; }
  double displacement_at_peak() const { return displacement_at_peak_; }

 private:
  double peak_force_ = 0, displacement_at_peak_ = 0, released_ = 0;
  std::int64_t rows_ = 0;
};

}  // namespace capsim
