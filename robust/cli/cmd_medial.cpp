// gsm medial CURVE.json [--mode exact|fast] [--digits D] [-o OUT.json]: transition points in gsm.medial/1.
#include <filesystem>

#include "reference/curve_input.hpp"
#include "reference/exact_medial.hpp"
#include "reference/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/fast_medial.hpp"
#include "robust/medial_graph.hpp"

namespace {

struct MedialArgs {
  std::string curve, output, mode = "exact";
  int digits = 0;
  bool edges = false;
  std::vector<std::string> limits;
};

gsm::cli::Action setup_medial(CLI::App& sub) {
  auto args = std::make_shared<MedialArgs>();
  sub.add_option("curve", args->curve, "closed B-spline in gsm.curve/1")->required();
  sub.add_option("--mode", args->mode, "exact (certified enclosures) or fast (double precision)")
      ->check(CLI::IsMember({"exact", "fast"}));
  sub.add_option("--digits", args->digits,
                 "exact mode: significant digits of the enclosures (default: width <= 1e-30 x diagonal)")
      ->check(CLI::Range(0, 1000));
  sub.add_flag("--edges", args->edges,
               "also the medial curves between the points (exact: the boundary walk's topology, confirmed by tracing)");
  gsm::cli::add_limit_option(sub, args->limits);
  sub.add_option("-o,--output", args->output, "write the result here instead of stdout");
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->curve, "the input curve");
    if (!args->output.empty()) files.output(args->output, "-o");
    const gsm::LoadedCurve curve = gsm::load_curve_file(args->curve);
    gsm::MedialResult result;
    if (args->mode == "fast") {
      result = gsm::solve_fast(curve);
    } else {
      gsm::ExactOptions options;
      options.digits = args->digits;
      options.limits = gsm::cli::exact_limits(args->limits);
      result = gsm::solve_exact(curve, options);
    }
    if (args->edges) {
      const gsm::GraphReport graph = gsm::add_medial_edges(curve, result);
      for (const auto& note : graph.notes) result.notes.push_back(note);
    }
    gsm::cli::write_output(args->output, gsm::to_json_text(result));
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(medial, "Medial-axis transition points of a closed B-spline (gsm.curve/1 -> gsm.medial/1)",
                     setup_medial);
