#pragma once
// Bad user input: the CLI prints "error: <what>" on one line and exits 2. `what` names the file, field or value.
// A broken invariant of gsm itself (a post-condition that failed): "internal error: <what>", exit 3; never a result.
#include <stdexcept>
#include <string>

namespace gsm {
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InternalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace gsm
