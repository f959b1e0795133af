#pragma once
// Fast double-precision medial-axis transition points of a closed planar B-spline, or of a region with holes bounded
// by several (GSM paper Sec. 5.2): end points (curvature maxima), distance-critical points (bitangent chords
// perpendicular at both feet) and junctions (three-contact maximal disks). No exact arithmetic, no enclosures; mode
// "fast".
#include "reference/core/curve.hpp"
#include "reference/core/fast_curve.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct FastOptions {
  // Foot samples per span for the shrinking-ball seeding (each sample gets its maximal disk against all samples).
  // Raised to at least 4 * degree internally.
  int samples_per_span = 16;
  // Bisection steps locating a partner jump (junction foot) between two samples before Newton. 20 narrow a sample
  // spacing to 1e-6 of it: nearly circular curves have clusters of junctions whose feet lie 2e-5 of a span apart,
  // two jumps that ten steps saw as one (one junction missing, the tree count broken).
  int junction_bisections = 20;
  // Extra samples at foot ± h/2, h/4, ... (h = sample spacing) around every curvature maximum, this many levels.
  int end_refinement = 6;
  // A curve point closer to the center than radius - containment_tolerance * diagonal rejects a disk as
  // not inscribed; another contact within that tolerance (not one of the feet) makes the point degenerate.
  double containment_tolerance = 1e-10;
};

// `ccw_curve` should be counter-clockwise; a clockwise curve is reversed internally (u -> t_0 + t_n - u) and
// the result says reversed = true with feet in the given curve's parameter. Feet u lie in [t_0, t_n).
MedialResult solve_fast(const BSplineCurve<double>& ccw_curve, const FastOptions& options = {});
// Solves the curve in its unit frame, then maps the result to the input's coordinates and parametrization
// (reversal_sum - u when reversed). Refuses (InputError) curves whose results doubles cannot resolve in input
// coordinates: farther from the origin than max_fast_offset_ratio times their size, or smaller than min_fast_size.
MedialResult solve_fast(const FastCurve& curve, const FastOptions& options = {});
// The region bounded by region.curves (outer counter-clockwise, holes clockwise, one unit frame): solved there with
// the samples, partner searches and disk tests of all curves at once (a maximal disk may touch any curves: junctions
// with feet on one, two or three curves, distance-critical points between two), then mapped to the input's
// coordinates and each foot to its curve's parametrization (Foot::curve set; holes_reversed says which holes were
// given counter-clockwise). Every curve must be fast-representable. A region without holes gives exactly what
// solve_fast of its outer curve gives.
MedialResult solve_fast(const FastRegion& region, const FastOptions& options = {});
// Adds an "incomplete: ..." note to a fast result without degenerate points whose counts break the medial graph's
// #end - #junction = 2 - 2 holes (it missed or added points). Both solve_fast entries call it.
void note_broken_tree_count(MedialResult& result, std::size_t holes);
constexpr double max_fast_offset_ratio = 4e9;  // an ulp there is 1e-6 of the size
constexpr double min_fast_size = 0x1p-968;     // 2^52 above the smallest normal double
void require_fast_representable(const FastCurve& curve);

}  // namespace gsm
