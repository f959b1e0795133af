// The one double-precision curve evaluator (reference/core/curve_eval.hpp) against exact rational evaluation of the
// same curve's power spans: position and derivatives at knots, inside spans, at negative u and beyond the period,
// with the period rule and the one-sided limits at knots the header states.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/core/bspline_spans.hpp"
#include "reference/core/curve_eval.hpp"
#include "reference/numbers/rational.hpp"

using namespace gsm;

namespace {

// A star-like closed curve with non-uniform knots starting away from 0 (t_0 = 0.5, period 6).
BSplineCurve<double> test_curve(int degree) {
  BSplineCurve<double> c;
  c.degree = degree;
  const int n = 9;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n, r = i % 2 ? 0.6 : 1.0;
    c.control_points.push_back({3 + r * std::cos(t), -2 + r * std::sin(t)});
  }
  c.knots = {0.5, 1.25, 2, 2.125, 3.5, 4, 4.5, 5.75, 6.25, 6.5};
  return c;
}

struct ExactJet {
  Rational p[2], d1[2], d2[2];
};

// C, C', C'' at u exactly: u moved into [t_0, t_n) by a whole number of periods, then on the span holding it
// (the one starting there at a knot); `left` takes the span ending at a knot instead.
ExactJet exact_jet(const RationalCurve& curve, const std::vector<RationalSpan>& spans, double u, bool left = false) {
  const Rational periods = (Rational(u) - curve.knots.front()) / curve.period();
  mpz_class k;
  mpz_fdiv_q(k.get_mpz_t(), periods.get_num_mpz_t(), periods.get_den_mpz_t());
  const Rational w = Rational(u) - Rational(k) * curve.period();
  std::size_t j = 0;
  while (j + 1 < spans.size() && spans[j + 1].t0 <= w) ++j;
  Rational s = (w - spans[j].t0) / (spans[j].t1 - spans[j].t0);
  if (left && s == 0) j = (j + spans.size() - 1) % spans.size(), s = 1;
  const RationalSpan& span = spans[j];
  const Rational h = span.t1 - span.t0;
  ExactJet out;
  for (int a = 0; a < 2; ++a) {
    const auto& c = span.coeff[a];
    Rational x = 1;
    for (std::size_t m = 0; m < c.size(); ++m, x *= s) {
      out.p[a] += c[m] * x;
      if (m + 1 < c.size()) out.d1[a] += Rational(static_cast<long>(m + 1)) * c[m + 1] * x / h;
      if (m + 2 < c.size()) out.d2[a] += Rational(static_cast<long>((m + 1) * (m + 2))) * c[m + 2] * x / (h * h);
    }
  }
  return out;
}

// Largest difference over the components, relative to each quantity's scale on the curve.
struct Errors {
  double p = 0, d1 = 0, d2 = 0;
};
void record(Errors& e, const CurveJet& fast, const ExactJet& exact, double scale) {
  for (int a = 0; a < 2; ++a) {
    e.p = std::max(e.p, std::fabs(fast.p[a] - to_double(exact.p[a])) / scale);
    e.d1 = std::max(e.d1, std::fabs(fast.d1[a] - to_double(exact.d1[a])) / scale);
    e.d2 = std::max(e.d2, std::fabs(fast.d2[a] - to_double(exact.d2[a])) / scale);
  }
}

}  // namespace

TEST_CASE("the double evaluator agrees with exact evaluation at knots, negative u and beyond the period") {
  for (int degree : {2, 3, 5}) {
    CAPTURE(degree);
    const BSplineCurve<double> curve = test_curve(degree);
    const RationalCurve exact = exact_copy(curve);
    const std::vector<RationalSpan> spans = power_spans(exact);
    const CurveEvaluator eval(curve);
    const double T = curve.period();
    std::vector<double> us;
    for (double t : curve.knots)
      for (double shift : {0.0, T, 2 * T, -T, -3 * T}) us.push_back(t + shift);  // knots, t_n among them
    for (double u : {0.6, 1.9, 3.0, 6.4999, -0.3, -7.1, -100.25, 13.37, 6.5000001, 1e3 + 0.125}) us.push_back(u);
    Errors in_period, shifted;
    for (double u : us) {
      CAPTURE(u);
      const CurveJet fast = eval.jet(u);
      const ExactJet ex = exact_jet(exact, spans, u);
      // Beyond [t_0, t_n) the wrap rounds u - k T once: an error of an ulp of |u| in the parameter.
      const bool inside = u >= curve.knots.front() && u < curve.knots.back();
      record(inside ? in_period : shifted, fast, ex, 1.0);
      const double w = eval.wrap(u);
      CHECK(w >= eval.t0());
      CHECK(w < eval.t0() + T);
      if (inside) CHECK(w == u);  // the rule leaves parameters of the period unchanged
    }
    MESSAGE("degree " << degree << " max error in the period: p " << in_period.p << ", C' " << in_period.d1 << ", C'' "
                      << in_period.d2 << "; outside it: p " << shifted.p << ", C' " << shifted.d1 << ", C'' " << shifted.d2);
    CHECK(in_period.p < 1e-14);
    CHECK(in_period.d1 < 1e-13);
    CHECK(in_period.d2 < 1e-12);
    CHECK(shifted.p < 1e-12);
    CHECK(shifted.d1 < 1e-11);
    CHECK(shifted.d2 < 1e-10);
  }
}

TEST_CASE("at a knot jet takes the span starting there, span_jet gives both one-sided limits") {
  const BSplineCurve<double> curve = test_curve(2);  // degree 2: C'' jumps at every knot
  const RationalCurve exact = exact_copy(curve);
  const std::vector<RationalSpan> spans = power_spans(exact);
  const CurveEvaluator eval(curve);
  for (std::size_t j = 0; j < eval.span_count(); ++j) {
    CAPTURE(j);
    const double knot = curve.knots[j];
    Errors right, left, start;
    record(right, eval.jet(knot), exact_jet(exact, spans, knot), 1.0);
    record(start, eval.span_jet(j, 0.0), exact_jet(exact, spans, knot), 1.0);
    record(left, eval.span_jet((j + eval.span_count() - 1) % eval.span_count(), 1.0), exact_jet(exact, spans, knot, true), 1.0);
    CHECK(right.d2 < 1e-10);
    CHECK(start.d2 < 1e-10);
    CHECK(left.d2 < 1e-10);
    CHECK(eval.span_of(knot) == j);
  }
  CHECK(eval.wrap(curve.knots.back()) == curve.knots.front());  // t_n is t_0
  CHECK(eval.cyclic_diff(6.25, 0.75) == doctest::Approx(0.5));
  CHECK(eval.cyclic_diff(0.75, 6.25) == doctest::Approx(-0.5));
}
