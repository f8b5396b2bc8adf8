#pragma once
// The exceptions capsim throws, one per exit status of the command
// (docs/file-format.md, "Exit status"). Every message is meant for the
// user: it says where (file, line or key), what, and what was expected.
#include <stdexcept>
#include <string>

namespace capsim {

// Bad input: a scene file, a --set value, a flag, a run folder that cannot
// be used as asked (exit status 2).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A file that could not be read or written for a reason of the system
// (disk full, permission, a folder in the way): exit status 3. The message
// names the file and the OS reason.
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(message) {}
};

}  // namespace capsim
