#include "reference/core/curve_eval.hpp"

#include <algorithm>
#include <cmath>

#include "reference/core/bspline_spans.hpp"

namespace gsm {

CurveEvaluator::CurveEvaluator(const BSplineCurve<double>& curve)
    : degree_(curve.degree), spans_(power_spans(curve)), knots_(curve.knots), t0_(curve.knots.front()),
      period_(curve.period()), unit_knots_(true) {
  for (std::size_t j = 0; j < knots_.size(); ++j) unit_knots_ = unit_knots_ && knots_[j] == t0_ + static_cast<double>(j);
  bool all_cubic = true;
  for (const auto& span : spans_) all_cubic = all_cubic && span.coeff[0].size() == 4 && span.coeff[1].size() == 4;
  if (!all_cubic) return;
  for (const auto& span : spans_) {
    const double h = span.t1 - span.t0;
    Cubic c{span.t0, h, h * h, {}};
    for (int a = 0; a < 2; ++a) std::copy(span.coeff[a].begin(), span.coeff[a].end(), c.c[a]);
    cubics_.push_back(c);
  }
}

double CurveEvaluator::wrap(double u) const {
  // Inside [t0, t0 + period) the floor below is 0 (u - t0 < period rounds below 1 after division): u as it is.
  if (const double d = u - t0_; d >= 0 && d < period_) return u >= t0_ + period_ ? t0_ : u;
  double w = u - period_ * std::floor((u - t0_) / period_);
  return w >= t0_ + period_ ? t0_ : w;
}

std::size_t CurveEvaluator::span_of(double w) const {
  const double from_t0 = w - t0_;
  if (unit_knots_ && from_t0 >= 0 && from_t0 < static_cast<double>(spans_.size())) {
    // The floor may be one off where w - t0 rounds; the knots decide, as the search below would.
    std::size_t j = static_cast<std::size_t>(from_t0);
    while (j > 0 && knots_[j] > w) --j;
    while (j + 1 < spans_.size() && knots_[j + 1] <= w) ++j;
    return j;
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), w);
  return std::min<std::size_t>(std::max<std::ptrdiff_t>(it - knots_.begin() - 1, 0), spans_.size() - 1);
}

double CurveEvaluator::cyclic_diff(double a, double b) const {
  double d = std::fmod(b - a, period_);
  if (d > 0.5 * period_) d -= period_;
  if (d <= -0.5 * period_) d += period_;
  return d;
}

CurveJet CurveEvaluator::span_jet(std::size_t j, double s) const {
  if (!cubics_.empty()) {
    // Cubic spans (every fitted curve) unrolled: the loops' own operations below in their order, so the same numbers.
    const Cubic& k = cubics_[j];
    CurveJet out{};
    for (int a = 0; a < 2; ++a) {
      const double* c = k.c[a];
      out.p[a] = ((((0 * s + c[3]) * s + c[2]) * s + c[1]) * s + c[0]);
      out.d1[a] = (((0 * s + 3.0 * c[3]) * s + 2.0 * c[2]) * s + 1.0 * c[1]) / k.h;
      out.d2[a] = ((0 * s + 3.0 * 2.0 * c[3]) * s + 2.0 * 1.0 * c[2]) / k.h2;
    }
    return out;
  }
  const auto& span = spans_[j];
  const double h = span.t1 - span.t0;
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

CurveJet CurveEvaluator::jet(double u) const {
  const double w = wrap(u);
  const std::size_t j = span_of(w);
  if (!cubics_.empty()) return span_jet(j, (w - cubics_[j].t0) / cubics_[j].h);
  return span_jet(j, (w - spans_[j].t0) / (spans_[j].t1 - spans_[j].t0));
}

}  // namespace gsm
