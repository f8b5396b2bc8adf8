#pragma once
// The numbers a run reports in summary.json, accumulated from its
// observable rows (peak force, displacement at peak) and its final state.
// Rupture is the first row at which more than 1 % of the fluid is outside
// the shell; for an empty shell, the first row with more than 1 % of the
// bonds broken.
#include <nlohmann/json.hpp>
#include <string>

#include "simulation/blow_up.hpp"
#include "simulation/observables.hpp"
#include "simulation/simulation.hpp"

namespace capsim {

// The paper's Table 1 particle counts, for the comparison in the summary.
inline constexpr long kPaperFluidParticles = 5731;
inline constexpr long kPaperShellParticles = 5604;

class RunSummary {
 public:
  RunSummary(std::size_t bonds_total, bool has_fluid) : bonds_total_(bonds_total), has_fluid_(has_fluid) {}
  void record(const Observables& o);
  static constexpr double kRuptureFraction = 0.01;
  // The keys of summary.json that every run writes (analysis/summary_keys.hpp), but the analysis's.
  nlohmann::json to_json(const Simulation& sim, double wall_seconds, int threads, std::int64_t restarts,
                         const std::string& status) const;
  double peak_force() const { return peak_force_; }
  // The accumulators, for checkpoints: a restarted run goes on from them.
  struct State {
    double peak_force = 0, displacement_at_peak = 0, released = 0, rupture_displacement = -1, rupture_force = 0;
    std::int64_t rows = 0;
  };
  State state() const {
    return {peak_force_, displacement_at_peak_, released_, rupture_displacement_, rupture_force_, rows_};
  }
  void restore(const State& s) {
    peak_force_ = s.peak_force;
    displacement_at_peak_ = s.displacement_at_peak;
    released_ = s.released;
    rupture_displacement_ = s.rupture_displacement;
    rupture_force_ = s.rupture_force;
    rows_ = s.rows;
  }
  double displacement_at_peak() const { return displacement_at_peak_; }

 private:
  std::size_t bonds_total_;
  bool has_fluid_;
  double peak_force_ = 0, displacement_at_peak_ = 0, released_ = 0;
  double rupture_displacement_ = -1, rupture_force_ = 0;
  std::int64_t rows_ = 0;
};

// A run stopped by the blow-up guard: the report, with `sim` restored to the last good state.
void add_blow_up(nlohmann::json& j, const BlowUpReport& r, const Simulation& sim);

}  // namespace capsim
