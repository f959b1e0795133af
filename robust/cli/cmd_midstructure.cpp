// gsm midstructure CURVE.json|REGION.json --epsilon E [--mode exact|fast] [-o OUT.json]: the slice's mid-structure
// M_i (a region with holes: exact mode only until the fast path takes regions).
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/cli/medial_edges.hpp"
#include "robust/medial/midstructure.hpp"

namespace {

struct MidArgs {
  std::string curve, output, mode = "fast", leaf_measure = "erosion";
  double epsilon = 0;
};

gsm::cli::Action setup_midstructure(CLI::App& sub) {
  auto args = std::make_shared<MidArgs>();
  sub.add_option("curve", args->curve, "closed B-spline in gsm.curve/1, or a region with holes in gsm.region/1")->required();
  sub.add_option("--epsilon", args->epsilon, "edges smaller than this are simplified away (curve units)")
      ->required()
      ->check(gsm::cli::finite_non_negative);
  sub.add_option("--mode", args->mode, "fast (default) or exact transition points")->check(CLI::IsMember({"exact", "fast"}));
  sub.add_option("--leaf-measure", args->leaf_measure,
                 "leaf edges measured by erosion thickness (default: length less the radius growth) or length (the paper)")
      ->check(CLI::IsMember({"erosion", "length"}));
  sub.add_option("-o,--output", args->output, "write gsm.midstructure/1 here instead of stdout");
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->curve, "the input curve");
    if (!args->output.empty()) files.output(args->output, "-o");
    const gsm::LoadedRegion region = gsm::load_region_file(args->curve);
    gsm::MedialResult result;
    gsm::Vec2 centroid;
    if (region.hole_count() > 0) {
      result = args->mode == "fast" ? gsm::solve_fast(region.fast_view()) : gsm::solve_exact(region);
      centroid = gsm::region_centroid(region.fast_view());
    } else {
      const gsm::LoadedCurve& curve = region.outer();
      result = args->mode == "fast" ? gsm::solve_fast(curve.fast_view()) : gsm::solve_exact(curve);
      centroid = gsm::region_centroid(curve.fast);
    }
    const gsm::GraphReport graph = gsm::add_medial_edges(region, result);
    if (!graph.complete && result.points.size() > 1 && result.edges.empty())
      throw gsm::InputError(args->curve + ": no medial curves could be traced (" +
                            (graph.notes.empty() ? std::string("no reason recorded") : graph.notes.front()) + ")");
    // The centroid node's radius: the largest transition-point radius is a lower bound of the inradius.
    double radius = 0;
    for (const auto& p : result.points) radius = std::max(radius, p.radius);
    gsm::MidStructure m = gsm::simplify_medial_graph(result, args->epsilon, centroid, radius,
                                                      gsm::leaf_measure_from_string(args->leaf_measure));
    std::string text = gsm::to_json_text(m);
    gsm::cli::write_output(args->output, text);
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(midstructure, "The slice's mid-structure: the medial graph simplified with a threshold epsilon",
                     setup_midstructure);
