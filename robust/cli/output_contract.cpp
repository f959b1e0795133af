#include "robust/cli/output_contract.hpp"

#include <filesystem>
#include <iostream>

#include "reference/core/input_error.hpp"
#include "reference/core/output_file.hpp"

namespace gsm::cli {

namespace {

namespace fs = std::filesystem;

// Two spellings of one file (./a, a, links to it) get one key; a path that does not exist yet is keyed by its
// canonical parent and name.
std::string identity(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : canonical.string();
}

bool same_file(const std::string& a_path, const std::string& a_key, const std::string& b_path, const std::string& b_key) {
  std::error_code ec;
  return a_key == b_key || fs::equivalent(a_path, b_path, ec);  // equivalent: hard links too
}

}  // namespace

void FileRoles::input(const std::string& path, const std::string& role) {
  inputs_.push_back({path, identity(path), role});
}

void FileRoles::output(const std::string& path, const std::string& option) {
  const std::string key = identity(path);
  for (const auto& in : inputs_)
    if (same_file(path, key, in.path, in.key))
      throw InputError(path + ": " + option + " is " + in.role + "; refusing to overwrite it");
  for (const auto& out : outputs_)
    if (same_file(path, key, out.path, out.key))
      throw InputError(path + ": " + option + " and " + out.role + " would both write it");
  outputs_.push_back({path, key, option});
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw IoError("standard output: cannot write");
    return;
  }
  write_file_atomically(path, text);
}

}  // namespace gsm::cli
