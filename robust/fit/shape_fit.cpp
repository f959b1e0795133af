#include "robust/fit/shape_fit.hpp"

#include "reference/core/input_error.hpp"

namespace gsm {

namespace {
// Pixel contours: smooth the staircase over a few pixels and fit within two pixels (a tighter fit only adds
// spans that chase the smoothed steps, and spans are what the exact path pays for).
constexpr double pixel_presmooth = 3, pixel_tolerance = 2;
}  // namespace

ShapeFit fit_shape(const std::string& path, const ShapeFitOptions& options) {
  ShapeFit out;
  out.shape = read_shape(path);
  const bool pixels = path.size() > 4 && path.compare(path.size() - 4, 4, ".ctx") == 0;
  fit::FitOptions fit_options = options.fit;
  if (pixels && fit_options.tolerance <= 0) fit_options.tolerance = pixel_tolerance;
  out.sigma = options.presmooth >= 0 ? options.presmooth : (pixels ? pixel_presmooth : 0);
  const auto polygon = smooth_closed_polygon(out.shape.polygon, out.sigma);
  out.smoothing_deviation = max_vertex_deviation(out.shape.polygon, polygon);
  try {
    out.fit = fit::fit_periodic_cubic(polygon, fit_options);
  } catch (const fit::UnfittablePolyline& e) {
    throw InputError(path + ": cannot fit a curve: " + e.what());
  }
  return out;
}

}  // namespace gsm
