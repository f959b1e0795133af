// gsm: the Generalized Swept Mid-structure tool. Subcommands register themselves (see command.hpp).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <malloc.h>
#include <map>

#include "reference/core/input_error.hpp"
#include "reference/certification/interval_solver.hpp"
#include "robust/cli/command.hpp"

namespace gsm::cli {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

void add_limit_option(CLI::App& sub, std::vector<std::string>& values) {
  std::string names;
  for (const auto& [name, value] : ExactLimits{}.listed()) names += (names.empty() ? "" : ", ") + name;
  sub.add_option("--limit", values, "exact mode: NAME=VALUE sets one budget or precision cap (" + names + ")");
}

ExactLimits exact_limits(const std::vector<std::string>& values) {
  ExactLimits limits;
  for (const auto& text : values) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw InputError("--limit: '" + text + "' is not NAME=VALUE");
    const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
    bool known = false;
    for (const auto& [n, v] : limits.listed()) known = known || n == name;
    if (!known) throw InputError("--limit: unknown limit '" + name + "' (see gsm medial --help)");
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !limits.set(name, x))
      throw InputError("--limit " + name + ": '" + value + "' is out of range (a positive finite number; counts are "
                       "integers, caps below 1, fallback_bits in [53, 100000])");
  }
  return limits;
}

}  // namespace gsm::cli

int main(int argc, char** argv) {
  // Freed memory stays with the process for reuse instead of going back to the system: glibc's defaults map every
  // large vector afresh and the kernel zeroes its pages on first touch (gsm run on rockerarm: 0.1 s of 2.3, for
  // 97 MB of peak memory instead of 79).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"gsm: Generalized Swept Mid-structure of closed meshes; exact reference and fast paths"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(GSM_VERSION));
  auto& registry = gsm::cli::command_registry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, gsm::cli::Action> actions;
  for (const auto& spec : registry) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    actions[sub] = spec.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (argc > 1 && argv[1][0] != '-' && std::none_of(registry.begin(), registry.end(), [&](const auto& spec) {
          return spec.name == argv[1];
        })) {
      std::cerr << "error: unknown subcommand '" << argv[1] << "' (see gsm --help)\n";
      return 2;
    }
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::cerr << "error: " << what << " (see gsm --help)\n";
    return 2;
  }
  // Every failure ends as one "error:" line and its documented exit code (reference/input_error.hpp), never an abort.
  auto fail = [](int code, const std::string& prefix, std::string what) {
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::cerr << "error: " << prefix << what << "\n";
    return code;
  };
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const gsm::InputError& e) {
    return fail(2, "", e.what());
  } catch (const gsm::IoError& e) {
    return fail(4, "", e.what());
  } catch (const std::bad_alloc&) {
    return fail(3, "internal: ", "out of memory");
  } catch (const std::exception& e) {  // gsm::InternalError and anything else unexpected: never a result
    return fail(3, "internal: ", e.what());
  } catch (...) {
    return fail(3, "internal: ", "unknown exception");
  }
  return 2;
}
