// gsm check --curve CURVE.json|REGION.json CANDIDATE.json [--tol T] [--types LIST [--ignore-other-types]] [-o REPORT.json]
// [--junit REPORT.xml] [--limit NAME=VALUE ...]: another implementation's gsm.medial/1 result against the exact one. Exit 0 agree,
// 1 disagree, 2 bad input.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>

#include "reference/checker/checker.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/numbers/rational.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/cli/medial_edges.hpp"

namespace {

// The default suits a double-precision implementation: 1e-9 x diagonal leaves room for Newton-refined roots.
constexpr double default_tolerance = 1e-9;

struct CheckArgs {
  std::string curve, candidate, output, junit, types = "end,distance_critical,junction";
  std::vector<std::string> limits;
  double tolerance = default_tolerance;
  bool ignore_other_types = false;
};

std::array<bool, 3> parse_types(const std::string& list) {
  std::array<bool, 3> types{false, false, false};
  std::stringstream words(list);
  for (std::string word; std::getline(words, word, ',');) {
    if (word == "end") types[static_cast<int>(gsm::PointType::end)] = true;
    else if (word == "distance_critical") types[static_cast<int>(gsm::PointType::distance_critical)] = true;
    else if (word == "junction") types[static_cast<int>(gsm::PointType::junction)] = true;
    else throw gsm::InputError("--types: unknown type '" + word + "' (end, distance_critical, junction)");
  }
  if (types == std::array<bool, 3>{false, false, false}) throw gsm::InputError("--types: no type given");
  return types;
}

gsm::cli::Action setup_check(CLI::App& sub) {
  auto args = std::make_shared<CheckArgs>();
  sub.add_option("--curve", args->curve,
                 "the curve the candidate was computed for (gsm.curve/1), or the region (gsm.region/1)")
      ->required();
  sub.add_option("candidate", args->candidate, "the result to check (gsm.medial/1; edges optional)")->required();
  sub.add_option("--tol", args->tolerance,
                 "allowed center/radius/foot error, relative to the bounding-box diagonal (foot parameters: to the period)")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--types", args->types,
                 "the point types the candidate computes, comma-separated (default end,distance_critical,junction)");
  sub.add_flag("--ignore-other-types", args->ignore_other_types,
               "leave out candidate points of types not in --types instead of refusing the candidate");
  gsm::cli::add_limit_option(sub, args->limits);
  sub.add_option("-o,--output", args->output, "write the JSON report (gsm.check/1) here");
  sub.add_option("--junit", args->junit, "write a JUnit XML report here (one test case per exact point and per edge)");
  return [args]() {
    // A report written over an input (or over the other report) would destroy what was checked.
    gsm::cli::FileRoles files;
    files.input(args->candidate, "the candidate");
    files.input(args->curve, "the curve");
    if (!args->output.empty()) files.output(args->output, "-o");
    if (!args->junit.empty()) files.output(args->junit, "--junit");
    gsm::CheckOptions options;
    options.relative_tolerance = args->tolerance;
    options.types = parse_types(args->types);
    const gsm::LoadedRegion region = gsm::load_region_file(args->curve);
    const gsm::MedialResult candidate = gsm::medial_result_from_json_text(gsm::read_text_file(args->candidate), args->candidate);
    // A region's result says so (holes_reversed, one entry per hole): one for another region cannot be compared.
    if (candidate.holes_reversed.size() != region.hole_count())
      throw gsm::InputError(args->candidate + ": holes_reversed: a result for " +
                            std::to_string(candidate.holes_reversed.size()) + " hole(s), but " + args->curve +
                            " has " + std::to_string(region.hole_count()));
    // A point of a type the candidate says it does not compute is a contradiction, unless asked to ignore it.
    if (!args->ignore_other_types)
      for (std::size_t i = 0; i < candidate.points.size(); ++i)
        if (!options.types[static_cast<int>(candidate.points[i].type)])
          throw gsm::InputError(args->candidate + ": points[" + std::to_string(i) + "] (" + candidate.points[i].id +
                                ") is of type " + gsm::to_string(candidate.points[i].type) + ", not in --types " +
                                args->types + " (--ignore-other-types leaves such points out)");
    gsm::ExactOptions exact_options;
    exact_options.limits = gsm::cli::exact_limits(args->limits);
    // Sampled candidate edges are compared in geometry with the exact edges `gsm medial --edges` writes.
    const bool sampled = std::any_of(candidate.edges.begin(), candidate.edges.end(),
                                     [](const gsm::MedialEdge& e) { return e.samples.size() >= 2; });
    const bool every_type = options.types == std::array<bool, 3>{true, true, true};
    gsm::MedialResult exact;
    gsm::TourTopology topology;
    if (region.hole_count() > 0) {
      exact = gsm::solve_exact(region, exact_options);
      std::vector<gsm::Rational> periods;
      for (const auto& c : region.curves) periods.push_back(c.exact.period());
      topology = gsm::region_tour_topology(exact, periods);
      if (sampled && topology.valid && every_type) gsm::add_medial_edges(region, exact);
      for (std::size_t k = 1; k < region.curves.size(); ++k)
        options.hole_periods.push_back(gsm::to_double(region.curves[k].exact.period()));
    } else {
      const gsm::LoadedCurve& curve = region.outer();
      exact = gsm::solve_exact(curve, exact_options);
      topology = gsm::tour_topology(exact, curve.exact.period());
      if (sampled && topology.valid && every_type) gsm::add_medial_edges(curve, exact);
    }
    options.period = gsm::to_double(region.outer().exact.period());
    const gsm::CheckReport report = gsm::check_candidate(exact, topology, candidate, options);
    if (!args->output.empty()) gsm::cli::write_output(args->output, gsm::report_json_text(report));
    if (!args->junit.empty()) gsm::cli::write_output(args->junit, gsm::report_junit_xml(report));
    std::cerr << gsm::report_summary(report);
    return report.agree ? 0 : 1;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(check, "Check another implementation's transition points and topology against the exact result",
                     setup_check);
