// gsm medial CURVE.json [--mode exact|fast] [--digits D] [--cross-check] [-o OUT.json]: transition points in
// gsm.medial/1.
#include <filesystem>
#include <iostream>

#include "reference/cross_check/cross_check.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/cli/medial_edges.hpp"

namespace {

struct MedialArgs {
  std::string curve, output, mode = "exact";
  int digits = 0;
  bool edges = false, cross_check = false;
  std::vector<std::string> limits;
};

gsm::cli::Action setup_medial(CLI::App& sub) {
  auto args = std::make_shared<MedialArgs>();
  sub.add_option("curve", args->curve, "closed B-spline in gsm.curve/1, or a region with holes in gsm.region/1")->required();
  sub.add_option("--mode", args->mode, "exact (certified enclosures) or fast (double precision)")
      ->check(CLI::IsMember({"exact", "fast"}));
  sub.add_option("--digits", args->digits,
                 "exact mode: significant digits of the enclosures (default: width <= 1e-30 x diagonal)")
      ->check(CLI::Range(0, 1000));
  sub.add_flag("--edges", args->edges,
               "also the medial curves between the points (exact: the boundary walk's topology, confirmed by tracing)");
  sub.add_flag("--cross-check", args->cross_check,
               "exact mode: solve the end and distance-critical points again with CGAL's algebraic kernels and "
               "compare (\"cross_check\" in the output; a disagreement is exit 3)");
  gsm::cli::add_limit_option(sub, args->limits);
  sub.add_option("-o,--output", args->output, "write the result here instead of stdout");
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->curve, "the input curve");
    if (!args->output.empty()) files.output(args->output, "-o");
    if (args->cross_check && args->mode != "exact")
      throw gsm::InputError("--cross-check: compares two exact solvers; it needs --mode exact");
    const gsm::LoadedRegion region = gsm::load_region_file(args->curve);
    if (region.hole_count() > 0) {
      if (args->cross_check)
        throw gsm::InputError(args->curve + ": a region with holes: not supported by --cross-check (use the default "
                              "--mode exact, without --cross-check)");
      if (args->mode == "fast") {
        const gsm::FastRegion fast = region.fast_view();
        gsm::MedialResult result = gsm::solve_fast(fast);
        if (args->edges)
          for (const auto& note : gsm::add_medial_edges(fast, result).notes) result.notes.push_back(note);
        gsm::cli::write_output(args->output, gsm::to_json_text(result));
        return 0;
      }
      gsm::ExactOptions options;
      options.digits = args->digits;
      options.limits = gsm::cli::exact_limits(args->limits);
      gsm::MedialResult result = gsm::solve_exact(region, options);
      if (args->edges)
        for (const auto& note : gsm::add_medial_edges(region, result).notes) result.notes.push_back(note);
      gsm::cli::write_output(args->output, gsm::to_json_text(result));
      return 0;
    }
    const gsm::LoadedCurve& curve = region.outer();
    gsm::MedialResult result;
    gsm::ExactLimits limits;
    if (args->mode == "fast") {
      result = gsm::solve_fast(curve.fast_view());
    } else {
      gsm::ExactOptions options;
      options.digits = args->digits;
      options.limits = limits = gsm::cli::exact_limits(args->limits);
      result = gsm::solve_exact(curve, options);
    }
    if (args->edges) {
      const gsm::GraphReport graph = gsm::add_medial_edges(curve, result);
      for (const auto& note : graph.notes) result.notes.push_back(note);
    }
    if (!args->cross_check) {
      gsm::cli::write_output(args->output, gsm::to_json_text(result));
      return 0;
    }
    const gsm::CrossCheckReport report = gsm::cross_check(curve, result, limits);
    gsm::cli::write_output(args->output, gsm::with_cross_check(gsm::to_json_text(result), report));
    if (report.agree()) return 0;
    const gsm::CrossCheckDifference& first = report.differences.front();
    std::cerr << "error: " << args->curve << ": the algebraic cross-check disagrees with the subdivision solver ("
              << report.differences.size() << " difference(s); first: " << first.type << " "
              << (first.id.empty() ? std::string("solution") : first.id) << ": " << first.what << ")\n";
    return 3;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(medial, "Medial-axis transition points of a closed B-spline (gsm.curve/1 -> gsm.medial/1)",
                     setup_medial);
