#pragma once
// Runs commands as child processes, at most `jobs` at a time, each with its
// stdout and stderr in a log file. The design launches its solver runs this
// way: a run that blows up or crashes takes only its own process down, runs
// share no process-wide state (OpenMP thread count, signal flags), and
// parallelism needs no threads in the parent.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace capsim::design {

struct Command {
  std::string program;            // the file to execute
  std::vector<std::string> argv;  // argv[0] as the program should see it
  std::filesystem::path log;      // stdout and stderr go here (its directory must exist)
};

struct CommandExit {
  int exit_code = -1;  // -1 when killed by a signal or never started
  int signal = 0;      // the signal that ended it, 0 if none
  double wall_seconds = 0;
  std::string error;  // why it could not be started, empty otherwise
};

// Runs every command and returns their exits in the given order. When
// `stop()` turns true the running children get SIGTERM (capsim run then
// ends cleanly) and the commands not yet started are skipped (error "skipped").
std::vector<CommandExit> run_commands(const std::vector<Command>& commands, int jobs,
                                      const std::function<bool()>& stop);

}  // namespace capsim::design
