// gsm fit SHAPE -o CURVE.json: least-squares periodic cubic B-spline through a silhouette (.ctx) or a polygon
// (gsm.polygon/1), control-point count chosen from a tolerance so pixel staircases do not become spurious ends.
#include <cstdio>
#include <filesystem>

#include "reference/core/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/fit/shape_fit.hpp"

namespace {

struct FitArgs {
  std::string shape, output;
  gsm::ShapeFitOptions options;
};

gsm::cli::Action setup_fit(CLI::App& sub) {
  auto args = std::make_shared<FitArgs>();
  sub.add_option("shape", args->shape, "an MPEG-7 .ctx contour file (its largest outer contour) or a gsm.polygon/1 file")
      ->required();
  sub.add_option("-o,--output", args->output, "the gsm.curve/1 file to write")->required();
  sub.add_option("--tolerance", args->options.fit.tolerance,
                 "max distance of the (smoothed) contour to the curve; default 2 for .ctx pixels")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--relative-tolerance", args->options.fit.relative_tolerance,
                 "the same relative to the bounding-box diagonal (polygons, without --tolerance)")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--presmooth", args->options.presmooth,
                 "Gaussian smoothing of the contour before fitting, sigma in vertices (default 3 for .ctx, 0 otherwise)")
      ->check(gsm::cli::finite_non_negative);
  sub.add_option("--smoothing", args->options.fit.smoothing, "weight of the bending energy")->check(gsm::cli::finite_non_negative);
  sub.add_option("--max-control-points", args->options.fit.max_control_points, "upper bound of the control-point count")
      ->check(CLI::Range(4, 100000));
  return [args]() {
    gsm::cli::FileRoles files;
    files.input(args->shape, "the input shape");
    files.output(args->output, "-o");
    const gsm::ShapeFit result = gsm::fit_shape(args->shape, args->options);
    const auto& fit = result.fit;
    if (!fit.converged)
      throw gsm::InputError(args->shape + ": no simple fit within tolerance " + std::to_string(fit.tolerance) + " up to " +
                            std::to_string(fit.control_points) + " control points (max error " +
                            std::to_string(fit.max_error) + ")");
    gsm::fit::write_curve_json(args->output, fit);
    std::fprintf(stderr,
                 "fit: %s: %zu points -> %d control points, max error %.4g (tolerance %.4g); smoothing sigma %g moved "
                 "the contour by at most %.4g%s%s\n",
                 args->shape.c_str(), result.shape.polygon.size(), fit.control_points, fit.max_error, fit.tolerance,
                 result.sigma, result.smoothing_deviation, result.shape.note.empty() ? "" : ", ",
                 result.shape.note.c_str());
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(fit, "Fit a periodic cubic B-spline to a silhouette (.ctx) or polygon (gsm.polygon/1)", setup_fit);
