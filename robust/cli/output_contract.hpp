#pragma once
// The output contract every gsm command follows (README, "Exit codes and the output contract"):
// - no output path may resolve to one of the command's inputs, or to another of its outputs (InputError, exit 2),
//   checked before anything is computed or written;
// - every file is written atomically (reference/output_file.hpp), so a failed run leaves what was there.
#include <string>
#include <vector>

namespace gsm::cli {

class FileRoles {
 public:
  // `role` names the file in the refusal, e.g. "the candidate".
  void input(const std::string& path, const std::string& role);
  // `option` names where the output path came from, e.g. "-o"; refuses a path that is an input or already an output.
  void output(const std::string& path, const std::string& option);

 private:
  struct Entry {
    std::string path, key, role;
  };
  std::vector<Entry> inputs_, outputs_;
};

// Writes text to the file at path atomically, or to stdout when path is empty.
void write_output(const std::string& path, const std::string& text);

}  // namespace gsm::cli
