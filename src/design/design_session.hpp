#pragma once
// One design (capsim design): the search over solver runs (bracket_search,
// newton_search), its child processes (process_pool, with the launcher and
// the retry of a lost child) and the record of both (design_record:
// design.json, design.csv). The command line is src/app/design_command.cpp's;
// docs/design.md describes the method.
#include <filesystem>
#include <string>

#include "config/scene_config.hpp"
#include "design/design_record.hpp"

namespace capsim::design {

// Runs the design to its end in `dir` with the capsim binary `exe` for the
// child runs; returns the exit status of capsim design (0 targets met,
// 1 tolerance not met, 3 unreachable or no usable runs, 130 interrupted).
int run_design(DesignSetup setup, SceneConfig base, std::filesystem::path dir, std::string exe);

}  // namespace capsim::design
