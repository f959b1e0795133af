// gsm check --curve CURVE.json CANDIDATE.json [--tol T] [-o REPORT.json]: another implementation's gsm.medial/1
// result against the exact one. Exit 0 agree, 1 disagree, 2 bad input.
#include <iostream>

#include "reference/checker.hpp"
#include "reference/curve_input.hpp"
#include "reference/exact_medial.hpp"
#include "reference/input_error.hpp"
#include "reference/json_exact.hpp"
#include "robust/cli/command.hpp"

namespace {

// The default suits a double-precision implementation: 1e-9 x diagonal leaves room for Newton-refined roots.
constexpr double default_tolerance = 1e-9;

struct CheckArgs {
  std::string curve, candidate, output;
  double tolerance = default_tolerance;
};

gsm::cli::Action setup_check(CLI::App& sub) {
  auto args = std::make_shared<CheckArgs>();
  sub.add_option("--curve", args->curve, "the curve the candidate was computed for (gsm.curve/1)")->required();
  sub.add_option("candidate", args->candidate, "the result to check (gsm.medial/1; edges optional)")->required();
  sub.add_option("--tol", args->tolerance, "allowed center/radius error, relative to the bounding-box diagonal")
      ->check(CLI::PositiveNumber);
  sub.add_option("-o,--output", args->output, "write the JSON report (gsm.check/1) here");
  return [args]() {
    const gsm::LoadedCurve curve = gsm::load_curve_file(args->curve);
    const gsm::MedialResult candidate = gsm::medial_result_from_json_text(gsm::read_text_file(args->candidate), args->candidate);
    const gsm::MedialResult exact = gsm::solve_exact(curve);
    const gsm::TourTopology topology = gsm::tour_topology(exact, curve.exact.period());
    const gsm::CheckReport report = gsm::check_candidate(exact, topology, candidate, args->tolerance);
    if (!args->output.empty()) gsm::cli::write_output(args->output, gsm::report_json_text(report));
    std::cerr << gsm::report_summary(report);
    return report.agree ? 0 : 1;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(check, "Check another implementation's transition points and topology against the exact result",
                     setup_check);
