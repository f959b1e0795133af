#include "robust/medial/curve_eval.hpp"

#include <algorithm>
#include <cmath>

#include "reference/core/bspline_spans.hpp"

namespace gsm {

CurveEvaluator::CurveEvaluator(const BSplineCurve<double>& curve)
    : spans_(power_spans(curve)), knots_(curve.knots), t0_(curve.knots.front()), period_(curve.period()) {}

double CurveEvaluator::wrap(double u) const {
  double w = u - period_ * std::floor((u - t0_) / period_);
  return w >= t0_ + period_ ? t0_ : w;
}

CurveJet CurveEvaluator::jet(double u) const {
  const double w = wrap(u);
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), w);
  const std::size_t j = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - knots_.begin() - 1, 0), spans_.size() - 1);
  const auto& span = spans_[j];
  const double h = span.t1 - span.t0, s = (w - span.t0) / h;
  CurveJet out{};
  for (int a = 0; a < 2; ++a) {
    const auto& c = span.coeff[a];
    for (std::size_t k = c.size(); k-- > 0;) out.p[a] = out.p[a] * s + c[k];
    for (std::size_t k = c.size(); k-- > 1;) out.d1[a] = out.d1[a] * s + double(k) * c[k];
    for (std::size_t k = c.size(); k-- > 2;) out.d2[a] = out.d2[a] * s + double(k) * double(k - 1) * c[k];
    out.d1[a] /= h;
    out.d2[a] /= h * h;
  }
  return out;
}

}  // namespace gsm
