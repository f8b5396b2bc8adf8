#include "design/process_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

extern char** environ;

namespace capsim::design {
namespace {

using Clock = std::chrono::steady_clock;
// How often the parent looks for finished children and for a stop request.
constexpr std::chrono::milliseconds kPollInterval{50};

struct Running {
  pid_t pid;
  std::size_t index;
  Clock::time_point start;
};

// Starts one child; returns its pid, or -1 with `error` set.
pid_t spawn(const Command& c, std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, c.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, c.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = "cannot start " + c.program + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

void record_exit(int status, const Running& r, std::vector<CommandExit>& exits) {
  CommandExit& e = exits[r.index];
  e.wall_seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
}

}  // namespace

std::vector<CommandExit> run_commands(const std::vector<Command>& commands, int jobs,
                                      const std::function<bool()>& stop) {
  std::vector<CommandExit> exits(commands.size());
  std::vector<Running> running;
  std::size_t next = 0;
  bool stopping = false;
  while (next < commands.size() || !running.empty()) {
    if (!stopping && stop()) {
      stopping = true;
      for (const Running& r : running) kill(r.pid, SIGTERM);
    }
    while (!stopping && next < commands.size() && int(running.size()) < jobs) {
      const pid_t pid = spawn(commands[next], exits[next].error);
      if (pid > 0) running.push_back({pid, next, Clock::now()});
      ++next;
    }
    if (stopping)
      for (; next < commands.size(); ++next) exits[next].error = "skipped";
    bool reaped = false;
    for (std::size_t k = 0; k < running.size();) {
      int status = 0;
      const pid_t got = waitpid(running[k].pid, &status, WNOHANG);
      if (got == running[k].pid || (got < 0 && errno != EINTR)) {
        if (got == running[k].pid) record_exit(status, running[k], exits);
        running.erase(running.begin() + long(k));
        reaped = true;
      } else {
        ++k;
      }
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(kPollInterval);
  }
  return exits;
}

}  // namespace capsim::design
