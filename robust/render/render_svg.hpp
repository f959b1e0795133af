#pragma once
// The slice debugger's picture: curve, control polygon, medial edges, transition points by type with their maximal
// circles and feet (as in the paper's Fig. 5); degenerate points ringed and labelled with their reason.
#include <string>
#include <vector>

#include "reference/core/curve.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct RenderOptions {
  int width_px = 900;
  bool circles = true;  // maximal circles of the transition points
  std::vector<BSplineCurve<double>> holes;  // a region's holes, drawn as cut-outs of the curve's shape
};

// `curve` in the input's own parametrization (the result's feet refer to it).
std::string render_svg(const BSplineCurve<double>& curve, const MedialResult& result, const RenderOptions& options = {});

}  // namespace gsm
