#pragma once
// Bad user input: the CLI prints "error: <what>" on one line and exits 2. `what` names the file, field or value.
#include <stdexcept>
#include <string>

namespace gsm {
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace gsm
