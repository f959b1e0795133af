#pragma once
// The one double-precision evaluator of a closed B-spline (fast path, tracing, mid-structure, fit, render): position
// and derivatives with respect to u from the spans' power forms, at any real parameter.
//
// Period rule: u is wrapped into [t_0, t_n) as w = u - T floor((u - t_0) / T), T = t_n - t_0, and w = t_0 where
// rounding lands it on t_n; a parameter already in [t_0, t_n) is used unchanged (the floor is 0), so wrapping is
// exact there. w is evaluated on the span [t_j, t_{j+1}) holding it: at a knot, the span starting there (the
// right-hand limit). span_jet gives either one-sided limit.
#include <cstddef>
#include <vector>

#include "reference/core/curve.hpp"
#include "reference/core/vec2.hpp"

namespace gsm {

struct CurveJet {
  Vec2 p, d1, d2;  // C, C', C'' with respect to u
};

class CurveEvaluator {
 public:
  explicit CurveEvaluator(const BSplineCurve<double>& curve);
  CurveJet jet(double u) const;
  Vec2 point(double u) const { return jet(u).p; }
  // On span j at local parameter s in [0, 1] (u = t_j + s (t_{j+1} - t_j)); s = 0 and 1 are its one-sided limits.
  CurveJet span_jet(std::size_t j, double s) const;

  int degree() const { return degree_; }
  std::size_t span_count() const { return spans_.size(); }
  const PowerSpan<double>& span(std::size_t j) const { return spans_[j]; }
  double knot(std::size_t j) const { return knots_[j]; }
  double t0() const { return t0_; }
  double period() const { return period_; }
  double wrap(double u) const;                    // into [t0, t0 + period), as above
  std::size_t span_of(double w) const;            // the span holding a wrapped parameter
  double cyclic_diff(double a, double b) const;   // b - a taken modulo the period, in (-period/2, period/2]

 private:
  // A cubic span's start, width, squared width and power coefficients in one place: the evaluator's hot path (a
  // sixth of gsm run's CPU) reads one record instead of a span and two vectors on the heap.
  struct Cubic {
    double t0, h, h2;
    double c[2][4];
  };
  int degree_;
  std::vector<PowerSpan<double>> spans_;
  std::vector<Cubic> cubics_;  // empty unless every span is cubic
  std::vector<double> knots_;
  double t0_, period_;
  bool unit_knots_;  // knots t_0 + j (fitted curves): the span is found by a floor, not a search
};

}  // namespace gsm
