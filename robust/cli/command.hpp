#pragma once
// Subcommand registry of the gsm CLI. Each robust/cli/cmd_*.cpp registers itself:
//   GSM_REGISTER_COMMAND(medial, "Transition points of a closed B-spline", setup_medial);
// where setup_medial(CLI::App& sub) declares the options and returns the action to run after parsing.
// The action returns the exit code; it throws gsm::InputError for bad input (main prints "error: ..." and exits 2).
#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace gsm {
struct ExactLimits;
}

namespace gsm::cli {

using Action = std::function<int()>;
using Setup = std::function<Action(CLI::App&)>;

struct CommandSpec {
  std::string name, description;
  Setup setup;
};

std::vector<CommandSpec>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, Setup setup) {
    command_registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

// --limit NAME=VALUE (repeatable): one of the exact solver's budgets or caps (ExactLimits); parsed by exact_limits.
void add_limit_option(CLI::App& sub, std::vector<std::string>& values);
// The limits with every NAME=VALUE applied; an unknown name or a bad value is an InputError naming it.
ExactLimits exact_limits(const std::vector<std::string>& values);

// Option checks for doubles that also refuse NaN (CLI11's PositiveNumber and NonNegativeNumber let NaN through,
// since every comparison with it is false) and infinity.
inline const CLI::Validator finite_positive(
    [](std::string& text) {
      double x = 0;
      return CLI::detail::lexical_cast(text, x) && std::isfinite(x) && x > 0 ? std::string()
                                                                               : "'" + text + "' is not a finite number > 0";
    },
    "FINITE > 0");
inline const CLI::Validator finite_non_negative(
    [](std::string& text) {
      double x = 0;
      return CLI::detail::lexical_cast(text, x) && std::isfinite(x) && x >= 0 ? std::string()
                                                                                : "'" + text + "' is not a finite number >= 0";
    },
    "FINITE >= 0");

}  // namespace gsm::cli

#define GSM_REGISTER_COMMAND(name, description, setup) \
  static ::gsm::cli::CommandRegistrar gsm_command_registrar_##name(#name, description, setup)
