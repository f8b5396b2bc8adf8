#include "particles/bond_network.hpp"

#include <utility>

#include "common/error.hpp"

namespace capsim {

void BondNetwork::add(std::uint32_t i, std::uint32_t j, double r0, BondType type) {
  i_.push_back(i);
  j_.push_back(j);
  r0_.push_back(r0);
  type_.push_back(type);
  broken_step_.push_back(-1);
  broken_time_.push_back(-1.0);
}

void BondNetwork::finalize(const IndexRange& shell) {
  shell_ = shell;
  row_offset_.assign(shell.size() + 1, 0);
  for (std::size_t b = 0; b < size(); ++b) {
    if (!shell.contains(i_[b]) || !shell.contains(j_[b])) throw Error("internal: bond outside the shell");
    ++row_offset_[i_[b] - shell.begin + 1];
    ++row_offset_[j_[b] - shell.begin + 1];
  }
  for (std::size_t p = 0; p < shell.size(); ++p) row_offset_[p + 1] += row_offset_[p];
  row_bond_.assign(row_offset_.back(), 0);
  std::vector<std::uint32_t> fill(row_offset_.begin(), row_offset_.end() - 1);
  for (std::size_t b = 0; b < size(); ++b) {
    row_bond_[fill[i_[b] - shell.begin]++] = static_cast<std::uint32_t>(b);
    row_bond_[fill[j_[b] - shell.begin]++] = static_cast<std::uint32_t>(b);
  }
}

std::size_t BondNetwork::break_overstretched(const std::vector<Vec3>& x, double break_ratio, std::int64_t step,
                                             double time, int threads) {
  const double ratio_sq = break_ratio * break_ratio;
  const auto n = static_cast<std::int64_t>(size());
  std::size_t newly = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : newly)
  for (std::int64_t b = 0; b < n; ++b) {
    if (broken_step_[b] >= 0) continue;
    if (break_if_overstretched(b, (x[i_[b]] - x[j_[b]]).squaredNorm(), ratio_sq, step, time)) ++newly;
  }
  count_new_breaks(newly);
  return newly;
}

void BondNetwork::set_break_reference(std::vector<double> lengths) {
  if (lengths.size() != size()) throw Error("internal: break reference lengths of the wrong size");
  break_reference_ = std::move(lengths);
}

void BondNetwork::set_broken(std::size_t b, std::int64_t step, double time) {
  const bool was_intact = broken_step_[b] < 0;
  broken_step_[b] = step;
  broken_time_[b] = step < 0 ? -1.0 : time;
  if (was_intact && step >= 0) ++broken_count_;
  if (!was_intact && step < 0) --broken_count_;
}

void BondNetwork::restore_record(const std::vector<std::int64_t>& step, const std::vector<double>& time) {
  if (step.size() != size() || time.size() != size()) throw Error("internal: bond record of the wrong size");
  broken_step_ = step;
  broken_time_ = time;
  broken_count_ = 0;
  for (std::int64_t s : broken_step_) broken_count_ += s >= 0;
}

std::vector<std::int32_t> BondNetwork::intact_per_particle(std::size_t n_particles) const {
  std::vector<std::int32_t> count(n_particles, 0);
  for (std::size_t b = 0; b < size(); ++b)
    if (intact(b)) {
      ++count[i_[b]];
      ++count[j_[b]];
    }
  return count;
}

}  // namespace capsim
