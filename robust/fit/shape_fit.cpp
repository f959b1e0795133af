#include "robust/fit/shape_fit.hpp"

#include <algorithm>

#include "reference/core/input_error.hpp"

namespace gsm {

namespace {
// Pixel contours: smooth the staircase over a few pixels and fit within two pixels (a tighter fit only adds
// spans that chase the smoothed steps, and spans are what the exact path pays for).
constexpr double pixel_presmooth = 3, pixel_tolerance = 2;
// Inner contours of MPEG-7 silhouettes below 200 square pixels are specks of texture and scanning noise (deer-1
// has 95 of 2 to 75 px beside its real holes of 577 and 10620 px; bird-3 has 154 feather spots, all below 150 px),
// while the gaps a silhouette really encloses (the cups' handles, a deer's antlers, a bird's leg against its body,
// the large butterfly wing cells) are above. Polygons list their holes on purpose: all are kept.
constexpr double pixel_min_hole_area = 200;
}  // namespace

ShapeFit fit_shape(const std::string& path, const ShapeFitOptions& options) {
  ShapeFit out;
  out.shape = read_shape(path);
  const bool pixels = path.size() > 4 && path.compare(path.size() - 4, 4, ".ctx") == 0;
  fit::FitOptions fit_options = options.fit;
  if (pixels && fit_options.tolerance <= 0) fit_options.tolerance = pixel_tolerance;
  out.sigma = options.presmooth >= 0 ? options.presmooth : (pixels ? pixel_presmooth : 0);
  out.min_hole_area = options.min_hole_area >= 0 ? options.min_hole_area : (pixels ? pixel_min_hole_area : 0);
  std::vector<std::vector<Vec2>> loops{out.shape.polygon};
  std::vector<std::string> names{pixels ? "the outer contour" : "points"};
  for (const auto& hole : out.shape.holes) {
    if (hole.area < out.min_hole_area) {
      ++out.holes_dropped;
      continue;
    }
    loops.push_back(hole.polygon);
    names.push_back(hole.name);
    out.hole_names.push_back(hole.name);
  }
  // A polygon must bound a region before anything is fitted: simple, its holes disjoint and inside (pixel contours
  // may touch at a pixel, which smoothing resolves, so for them only the fitted curves are checked).
  if (!pixels)
    if (const std::string problem = fit::region_layout_problem(loops, names); !problem.empty())
      throw InputError(path + ": " + problem);
  for (auto& loop : loops) {
    const auto smoothed = smooth_closed_polygon(loop, out.sigma);
    out.smoothing_deviation = std::max(out.smoothing_deviation, max_vertex_deviation(loop, smoothed));
    loop = smoothed;
  }
  try {
    out.fit = fit::fit_region(loops, names, fit_options);
  } catch (const fit::UnfittablePolyline& e) {
    throw InputError(path + ": cannot fit a curve: " + e.what());
  }
  return out;
}

}  // namespace gsm
