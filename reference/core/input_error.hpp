#pragma once
// The three ways a gsm command fails, each with its own exit code (README, "Exit codes"); `what` names the file,
// field or value, and the CLI prints it as one line "error: <what>".
//   InputError    bad user input (a file, an option value, a path that would overwrite an input): exit 2.
//   InternalError a broken invariant of gsm itself (a post-condition that failed): exit 3; never a result.
//   IoError       the input was fine but a file could not be read or written (permissions, disk full): exit 4.
#include <stdexcept>
#include <string>

namespace gsm {
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InternalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace gsm
