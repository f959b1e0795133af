#pragma once
// Least-squares fit of a closed periodic cubic B-spline to a closed polyline (slice boundaries, silhouettes).
#include <array>
#include <cmath>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/core/curve.hpp"
#include "reference/core/vec2.hpp"

namespace gsm::fit {

struct FitOptions {
  double tolerance = 0;              // Hausdorff distance curve <-> polyline allowed; <= 0: relative_tolerance
  double relative_tolerance = 2e-3;  // times the polyline's bounding-box diagonal
  double smoothing = 1e-4;           // bending weight relative to the data term (scale-invariant)
  int min_control_points = 8;
  int max_control_points = 400;
  int parameter_iterations = 4;      // point-to-curve reparameterization rounds per control-point count
};

struct FitResult {
  BSplineCurve<double> curve;  // degree 3, counter-clockwise; knots t_i = i, or halved spans from the fallback
  double max_error = 0;        // two-sided Hausdorff distance between the curve and the polyline's segments (hausdorff_distance)
  double tolerance = 0;        // the absolute tolerance that was used
  int control_points = 0;
  bool converged = false;      // max_error <= tolerance with a simple curve of positive speed
  bool simple = false;         // no self-intersection found on a dense sampling
  double min_speed = 0;        // min |C'(u)| on that sampling
};

// `closed_polyline`: at least 3 distinct points, implicitly closed (a repeated first point at the end is
// ignored), either orientation. Grows the control-point count from min_control_points by factors of 1.5 until
// converged or max_control_points is reached, and returns the last fit tried. The data are the polyline's vertices
// plus points resampled by arc length, at least 4 per span, so the least-squares system stays determined at any
// control-point count.
// When none of these uniform fits converges (a needle narrower than the tolerance, parts nearer to each other than
// it), a fallback fits on refined knots instead: parts nearer than half the tolerance pushed apart in the data (by at
// most a quarter of it), and spans halved where the fit fails (down to 1/64), up to max_control_points. It is
// measured like the uniform fits, against the polyline as given; when it does not converge either, the last uniform
// fit is returned. Fits that converge with uniform knots are unchanged by it. A polyline that crosses itself bounds
// no region and gets no fallback (resolving its crossings would fit another shape): its fit does not converge.
// A polyline no closed curve can be fitted to; what() says why, the caller names the file or component.
struct UnfittablePolyline : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws UnfittablePolyline for fewer than 3 distinct points, non-finite coordinates or zero enclosed area.
FitResult fit_periodic_cubic(const std::vector<Vec2>& closed_polyline, const FitOptions& options);

// Two-sided Hausdorff distance between the curve and the closed polyline (its segments), measured densely: the
// curve is replaced by the polygon of its samples with chords <= `spacing`, both sides are sampled at <= `spacing`
// and each sample's distance to the other side's segments is exact, so the result is within about spacing / 2
// of the true distance. Above `cutoff` it stops early and returns some value > cutoff (a lower bound).
double hausdorff_distance(const BSplineCurve<double>& curve, const std::vector<Vec2>& closed_polyline,
                          double spacing, double cutoff = INFINITY);

// Samples of a fit's curve at equal parameter steps within each span, as many in each, with chords <= `spacing`
// (and at least 16 per span), as a closed polygon: what hausdorff_distance and the region layout check measure.
std::vector<Vec2> sample_curve_polygon(const BSplineCurve<double>& curve, double spacing);

// An edge of one of several closed polylines: from point `index` of loop `loop` to the next.
struct PolylineEdge {
  int loop = 0, index = 0;
};
// The first two edges found crossing (in doubles) among the closed polylines, by a sweep in x; two edges next to each
// other along one loop do not count. None when no edges cross: one polyline is then simple, several also disjoint.
std::optional<std::array<PolylineEdge, 2>> first_crossing(const std::vector<std::vector<Vec2>>& loops);

// The fields of gsm.curve/1 (degree, control_points, knots) and "fit_error", without the schema: a curve file's
// body, and each curve of a gsm.region/1 file.
nlohmann::json curve_json(const FitResult& fit);
// gsm.curve/1 JSON with the extra "fit_error" field, written atomically; IoError when it cannot be written.
void write_curve_json(const std::string& path, const FitResult& fit);

}  // namespace gsm::fit
