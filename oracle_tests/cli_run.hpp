#pragma once
// Runs the gsm CLI as a user would and captures exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gsm::testing {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CliRun run_cli(const std::string& arguments) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() / ("gsm-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / ("out" + std::to_string(counter)), err = dir / ("err" + std::to_string(counter));
  ++counter;
  const std::string command = std::string(GSM_CLI) + " " + arguments + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// An empty folder for one test: <temp>/gsm-SUITE-PID/NAME, emptied if an earlier run left it behind.
inline std::filesystem::path fresh_scratch(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gsm-" + suite + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string fixture(const std::string& relative) { return std::string(GSM_FIXTURES) + "/" + relative; }

}  // namespace gsm::testing
