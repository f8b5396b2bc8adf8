#pragma once
// Which frames of a run to draw, from --frame, --frames or --displacement.
#include <cstddef>
#include <string>
#include <vector>

namespace capsim::render {

// "N" or "last".
std::size_t parse_frame(const std::string& text, std::size_t frame_count);
// "all", "N", "last" or "a:b[:step]" (b inclusive; a, b may be empty or "last").
std::vector<std::size_t> parse_frame_list(const std::string& text, std::size_t frame_count);
// The frame whose displacement (fraction of H0) is nearest `target`; NaN entries are skipped.
std::size_t frame_at_displacement(double target, const std::vector<double>& displacement);

}  // namespace capsim::render
