#pragma once
// A shape file to fitted curves with the defaults that suit its kind: what `gsm fit` and the corpus test share.
#include <string>

#include "robust/fit/region_fit.hpp"
#include "robust/fit/shape_input.hpp"

namespace gsm {

struct ShapeFitOptions {
  fit::FitOptions fit;   // fit.tolerance <= 0: 2 pixels for .ctx, else fit.relative_tolerance
  double presmooth = -1;  // Gaussian sigma in vertices; < 0: 3 for .ctx (pixel staircases), 0 otherwise
  double min_hole_area = -1;  // holes enclosing less are dropped; < 0: 200 square pixels for .ctx, 0 otherwise
};

struct ShapeFit {
  Shape shape;
  double sigma = 0;                // the smoothing used
  double smoothing_deviation = 0;  // how far smoothing moved the contours
  double min_hole_area = 0;        // the threshold used
  int holes_dropped = 0;           // holes of shape.holes below it
  std::vector<std::string> hole_names;  // the kept holes, in fit.holes' order
  fit::RegionFit fit;              // the outer curve and the kept holes' curves; fit.problem says what is wrong
};

ShapeFit fit_shape(const std::string& path, const ShapeFitOptions& options = {});

}  // namespace gsm
