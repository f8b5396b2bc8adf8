#pragma once
// Checks shared by the subcommands' options.
//
// The scene a command works on: a scene file, or the built-in defaults when
// the user asks for them with --defaults. Neither is an error, so that a
// forgotten or mistyped scene argument never runs the defaults silently.
#include <string>

#include "common/error.hpp"

namespace capsim {

// Returns the scene path ("" for the defaults); throws capsim::Error (exit 2).
inline std::string chosen_scene(const std::string& scene, bool defaults, const std::string& command) {
  if (!scene.empty() && defaults) throw Error(command + ": give a scene file or --defaults, not both");
  if (scene.empty() && !defaults)
    throw Error(command +
                ": no scene given: give a scene file (e.g. paper/scenes/validation.ini), or --defaults "
                "for the built-in defaults (the paper's validation scene)");
  return scene;
}

// Thread counts beyond this are refused: OpenMP would try to start them all.
constexpr int kMaxThreads = 1024;

// Throws capsim::Error unless 1 <= threads <= kMaxThreads.
inline void check_threads(long threads, const std::string& command) {
  if (threads < 1 || threads > kMaxThreads)
    throw Error(command + ": --threads " + std::to_string(threads) + ": expected a whole number in [1, " +
                std::to_string(kMaxThreads) + "]");
}

}  // namespace capsim
