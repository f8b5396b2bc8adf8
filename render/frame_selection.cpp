#include "frame_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "io/observable_columns.hpp"

namespace capsim::render {
namespace {

std::string out_of_range(const std::string& flag, const std::string& text, std::size_t count) {
  return flag + " " + text + ": frame out of range; the run has " + std::to_string(count) + " frame" +
         (count == 1 ? "" : "s") + " (0.." + std::to_string(count - 1) + " or 'last')";
}

// One frame number of a spec; `fallback` when empty.
std::size_t index_in(const std::string& flag, const std::string& whole, const std::string& part, std::size_t count,
                     std::size_t fallback) {
  if (part.empty()) return fallback;
  if (part == "last") return count - 1;
  if (part.find_first_not_of("0123456789") != std::string::npos || part.size() > 9)
    throw Error(flag + " " + whole + ": expected a frame number or 'last'");
  const std::size_t i = std::stoul(part);
  if (i >= count) throw Error(out_of_range(flag, whole, count));
  return i;
}

}  // namespace

std::size_t parse_frame(const std::string& text, std::size_t frame_count) {
  if (text.empty()) throw Error("--frame: expected a frame number or 'last'");
  return index_in("--frame", text, text, frame_count, 0);
}

std::vector<std::size_t> parse_frame_list(const std::string& text, std::size_t frame_count) {
  if (text == "all") return parse_frame_list("0:last", frame_count);
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (!text.empty() && text.back() == ':') parts.push_back("");
  if (parts.empty() || parts.size() > 3) throw Error("--frames " + text + ": expected all, N or a:b[:step]");
  if (parts.size() == 1) return {index_in("--frames", text, parts[0], frame_count, 0)};
  const std::size_t a = index_in("--frames", text, parts[0], frame_count, 0);
  const std::size_t b = index_in("--frames", text, parts[1], frame_count, frame_count - 1);
  std::size_t step = 1;
  if (parts.size() == 3 && !parts[2].empty()) {
    if (parts[2].find_first_not_of("0123456789") != std::string::npos || parts[2].size() > 9 ||
        std::stoul(parts[2]) == 0)
      throw Error("--frames " + text + ": the step must be a whole number >= 1");
    step = std::stoul(parts[2]);
  }
  if (a > b) throw Error("--frames " + text + ": the first frame is after the last");
  std::vector<std::size_t> frames;
  for (std::size_t i = a; i <= b; i += step) frames.push_back(i);
  return frames;
}

std::size_t frame_at_displacement(double target, const std::vector<double>& displacement) {
  std::size_t best = displacement.size();
  for (std::size_t i = 0; i < displacement.size(); ++i) {
    if (std::isnan(displacement[i])) continue;
    if (best == displacement.size() || std::abs(displacement[i] - target) < std::abs(displacement[best] - target))
      best = i;
  }
  if (best == displacement.size())
    throw Error("--displacement: the run file has no " + run_file_observable_path(kDisplacementPercentColumn) +
                " to select a frame by");
  // Beyond the run's range by more than the spacing of its frames: the nearest frame would mislead.
  double lo = displacement[best], hi = lo, gap = 0.0, prev = std::nan("");
  for (double d : displacement) {
    if (std::isnan(d)) continue;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    if (!std::isnan(prev)) gap = std::max(gap, std::abs(d - prev));
    prev = d;
  }
  const double tolerance = std::max(0.01, gap);
  if (target < lo - tolerance || target > hi + tolerance) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "--displacement %.4g: outside the run, whose frames span %.4g to %.4g of H0", target,
                  lo, hi);
    throw Error(msg);
  }
  return best;
}

}  // namespace capsim::render
