// gsm fit SHAPE -o CURVE.json: least-squares periodic cubic B-splines through a silhouette (.ctx) or a polygon
// (gsm.polygon/1), control-point count chosen from a tolerance so pixel staircases do not become spurious ends; a
// gsm.curve/1 file, or gsm.region/1 when the shape keeps holes.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/core/output_file.hpp"
#include "reference/input/region_input.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/fit/shape_fit.hpp"

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

struct FitArgs {
  std::string shape, output;
  gsm::ShapeFitOptions options;
};

gsm::cli::Action setup_fit(CLI::App& sub) {
  auto args = std::make_shared<FitArgs>();
  sub.add_option("shape", args->shape,
                 "an MPEG-7 .ctx contour file (its largest outer contour and that contour's holes) or a gsm.polygon/1 file")
      ->required();
  sub.add_option("-o,--output", args->output, "the file to write: gsm.curve/1, or gsm.region/1 when holes are kept")
      ->required();
  sub.add_option("--tolerance", args->options.fit.tolerance,
                 "max distance of the (smoothed) contour to the curve; default 2 for .ctx pixels")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--relative-tolerance", args->options.fit.relative_tolerance,
                 "the same relative to the bounding-box diagonal (polygons, without --tolerance)")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--presmooth", args->options.presmooth,
                 "Gaussian smoothing of the contour before fitting, sigma in vertices (default 3 for .ctx, 0 otherwise)")
      ->check(gsm::cli::finite_non_negative);
  sub.add_option("--min-hole-area", args->options.min_hole_area,
                 "holes enclosing less area are dropped (default 200 for .ctx: square pixels of specks; 0 otherwise)")
      ->check(gsm::cli::finite_non_negative);
  sub.add_option("--smoothing", args->options.fit.smoothing, "weight of the bending energy")->check(gsm::cli::finite_non_negative);
  sub.add_option("--max-control-points", args->options.fit.max_control_points, "upper bound of the control-point count")
      ->check(CLI::Range(4, 100000));
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->shape, "the input shape");
    files.output(args->output, "-o");
    const gsm::ShapeFit result = gsm::fit_shape(args->shape, args->options);
    const auto& fit = result.fit.outer;
    if (!fit.converged)
      throw gsm::InputError(args->shape + ": no simple fit within tolerance " + std::to_string(fit.tolerance) + " up to " +
                            std::to_string(fit.control_points) + " control points (max error " +
                            std::to_string(fit.max_error) + ")");
    if (!result.fit.problem.empty()) throw gsm::InputError(args->shape + ": " + result.fit.problem);
    const auto& holes = result.fit.holes;
    if (holes.empty()) {
      gsm::fit::write_curve_json(args->output, fit);
    } else {
      // The fitter checked the layout in doubles; what is written must pass gsm medial's region loader (certified).
      const std::string text = gsm::fit::region_json_text(result.fit);
      const std::string origin = args->shape + ": the fitted region";
      gsm::load_region(gsm::parse_json_text(text, origin), origin);
      gsm::write_file_atomically(args->output, text);
    }
    double worst = fit.max_error;
    int control_points = fit.control_points;
    for (const auto& hole : holes) worst = std::max(worst, hole.max_error), control_points += hole.control_points;
    std::fprintf(stderr,
                 "fit: %s: %zu points -> %d control points, max error %.4g (tolerance %.4g); smoothing sigma %g moved "
                 "the contour by at most %.4g%s%s\n",
                 args->shape.c_str(), result.shape.polygon.size(), fit.control_points, fit.max_error, fit.tolerance,
                 result.sigma, result.smoothing_deviation, result.shape.note.empty() ? "" : ", ",
                 result.shape.note.c_str());
    if (!holes.empty())
      std::fprintf(stderr, "fit: %zu holes (%s) -> %d control points in all, max error %.4g: wrote gsm.region/1\n",
                   holes.size(), join(result.hole_names).c_str(), control_points, worst);
    if (result.holes_dropped > 0)
      std::fprintf(stderr, "fit: dropped %d of %zu holes enclosing less than %g (--min-hole-area)\n",
                   result.holes_dropped, result.shape.holes.size(), result.min_hole_area);
    if (result.shape.islands > 0)
      std::fprintf(stderr, "fit: dropped %d islands inside holes (a region has one outer boundary)\n",
                   result.shape.islands);
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(fit, "Fit a periodic cubic B-spline to a silhouette (.ctx) or polygon (gsm.polygon/1)", setup_fit);
