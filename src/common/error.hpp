#pragma once
// The one exception type capsim throws for bad input or a failed run.
// Its message is meant for the user: it says where, what and what was expected.
#include <stdexcept>
#include <string>

namespace capsim {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace capsim
