#pragma once
// The fast path's input: a loaded curve as doubles only, so the fast path, tracing and the mid-structure need no
// exact arithmetic. Built from the exact loader's LoadedCurve by its caller (LoadedCurve::fast_view).
#include <string>
#include <vector>

#include "reference/core/curve.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

// x -> offset + scale x on points and lengths, u -> parameter_offset + parameter_scale u on parameters: the doubles
// of a result mapped between frames. Enclosures are exact decimals, not doubles: apply leaves them as they are
// (the exact UnitFrame maps them).
struct ResultMap {
  Vec2 offset{0, 0};
  double scale = 1, parameter_offset = 0, parameter_scale = 1;

  Vec2 point(const Vec2& p) const { return {offset[0] + scale * p[0], offset[1] + scale * p[1]}; }
  double parameter(double u) const { return parameter_offset + parameter_scale * u; }
  MedialResult apply(const MedialResult& in) const;
};

struct FastCurve {
  std::string origin;         // file name, for messages
  // Counter-clockwise (a region's hole: clockwise, so the region lies on its left), reversed when the input ran the
  // other way.
  BSplineCurve<double> oriented;
  bool reversed = false;
  double reversal_sum = 0;    // t_0 + t_n of `oriented`: its parameter u is (reversal_sum - u) in the input when reversed
  double diagonal = 0;        // bounding-box diagonal of the control polygon

  // The unit frame (reference/input/unit_frame.hpp), where the fast path solves and traces: `oriented` there, and the
  // frame's maps with coefficients rounded once from the exact ones.
  BSplineCurve<double> unit_oriented;
  double unit_reversal_sum = 0, unit_diagonal = 0;
  ResultMap to_input, to_unit;
  double offset_ratio = 0;  // max |frame centre coordinate| / frame scale
  double scale = 1;         // frame scale: the input's size in unit-frame lengths

  // The curve in its unit frame as a curve of its own (identity maps).
  FastCurve unit_view() const;
};

// A region with holes as the fast path takes it: curves[0] the outer curve (counter-clockwise), curves[1 + i]
// holes[i] (clockwise). Their unit_* fields share one unit frame, the outer curve's, so the region on the left of
// every curve is one shape there; each curve keeps its own parameter map to its input (to_input.parameter_*,
// reversal_sum). Built by LoadedRegion::fast_view. A Foot's `curve` indexes `curves`.
struct FastRegion {
  std::string origin;
  std::vector<FastCurve> curves;

  const FastCurve& outer() const { return curves.front(); }
  std::size_t hole_count() const { return curves.size() - 1; }
};

}  // namespace gsm
