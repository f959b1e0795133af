#pragma once
// Double-precision evaluation of a closed B-spline at any real parameter (periodic), through its power spans.
#include <array>
#include <vector>

#include "reference/core/curve.hpp"

namespace gsm {

struct CurveJet {
  std::array<double, 2> p, d1, d2;  // C, C', C'' with respect to u
};

class CurveEvaluator {
 public:
  explicit CurveEvaluator(const BSplineCurve<double>& curve);
  CurveJet jet(double u) const;
  double t0() const { return t0_; }
  double period() const { return period_; }
  double wrap(double u) const;  // into [t0, t0 + period)

 private:
  std::vector<PowerSpan<double>> spans_;
  std::vector<double> knots_;
  double t0_, period_;
};

}  // namespace gsm
