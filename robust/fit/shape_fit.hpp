#pragma once
// A shape file to a fitted curve with the defaults that suit its kind: what `gsm fit` and the corpus test share.
#include <string>

#include "robust/fit/periodic_fit.hpp"
#include "robust/fit/shape_input.hpp"

namespace gsm {

struct ShapeFitOptions {
  fit::FitOptions fit;   // fit.tolerance <= 0: 2 pixels for .ctx, else fit.relative_tolerance
  double presmooth = -1;  // Gaussian sigma in vertices; < 0: 3 for .ctx (pixel staircases), 0 otherwise
};

struct ShapeFit {
  Shape shape;
  double sigma = 0;      // the smoothing used
  double smoothing_deviation = 0;  // how far smoothing moved the contour
  fit::FitResult fit;
};

ShapeFit fit_shape(const std::string& path, const ShapeFitOptions& options = {});

}  // namespace gsm
