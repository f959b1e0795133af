// gsm render CURVE.json [--result RESULT.json] -o OUT.svg: the slice debugger's picture.
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/render/render_svg.hpp"

namespace {

struct RenderArgs {
  std::string curve, result, output;
  bool no_circles = false;
};

gsm::cli::Action setup_render(CLI::App& sub) {
  auto args = std::make_shared<RenderArgs>();
  sub.add_option("curve", args->curve, "closed B-spline in gsm.curve/1, or a region with holes in gsm.region/1")->required();
  sub.add_option("--result", args->result, "a gsm.medial/1 result to draw (default: compute the exact one)");
  sub.add_option("-o,--output", args->output, "the SVG file to write")->required();
  sub.add_flag("--no-circles", args->no_circles, "leave out the maximal circles");
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->curve, "the input curve");
    if (!args->result.empty()) files.input(args->result, "the --result");
    files.output(args->output, "-o");
    const gsm::LoadedRegion region = gsm::load_region_file(args->curve);
    const gsm::LoadedCurve& curve = region.outer();
    gsm::MedialResult result;
    if (args->result.empty()) {
      result = gsm::solve_exact(region);
    } else {
      result = gsm::medial_result_from_json_text(gsm::read_text_file(args->result), args->result);
    }
    gsm::RenderOptions options;
    options.circles = !args->no_circles;
    for (std::size_t k = 1; k < region.curves.size(); ++k) options.holes.push_back(region.curves[k].fast);
    gsm::cli::write_output(args->output, gsm::render_svg(curve.fast, result, options));
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(render, "Draw a curve with its medial axis, transition points, maximal circles and feet (SVG)",
                     setup_render);
