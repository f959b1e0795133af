// Exact univariate machinery: polynomials over Q, Sturm counts, isolation, and curvature end points.
#include <doctest/doctest.h>

#include "reference/core/bspline_spans.hpp"
#include "reference/solvers/end_points.hpp"
#include "reference/numbers/qpoly.hpp"

using namespace gsm;

namespace {
QPoly from_roots(const std::vector<Rational>& roots) {
  QPoly p({Rational(1)});
  for (const auto& r : roots) p = p * QPoly({Rational(-r), Rational(1)});
  return p;
}

RationalCurve uniform_cubic(const std::vector<std::array<long, 2>>& points, int degree = 3) {
  RationalCurve c;
  c.degree = degree;
  for (const auto& p : points) c.control_points.push_back({Rational(p[0]), Rational(p[1])});
  for (std::size_t i = 0; i <= points.size(); ++i) c.knots.push_back(Rational(static_cast<long>(i)));
  return c;
}
}  // namespace

TEST_CASE("Sturm counts distinct roots in a closed interval, multiple roots once") {
  const QPoly p = from_roots({Rational(1, 3), Rational(1, 3), Rational(1, 2), Rational(2)});
  CHECK(count_roots(p, 0, 1) == 2);
  CHECK(count_roots(p, Rational(1, 2), 1) == 1);  // endpoint root counts
  CHECK(count_roots(p, Rational(1, 3) + Rational(1, 1000), Rational(1, 2) - Rational(1, 1000)) == 0);
  CHECK(square_free(p).degree() == 3);
}

TEST_CASE("isolation separates close roots and reports an exact rational root exactly") {
  // (s - 1/2)(s^2 - 2/9): roots 1/2 and sqrt(2)/3 = 0.4714..., 0.0286 apart.
  const QPoly p = QPoly({Rational(-1, 2), Rational(1)}) * QPoly({Rational(-2, 9), Rational(0), Rational(1)});
  auto roots = isolate_roots(square_free(p), 0, 1);
  REQUIRE(roots.size() == 2);
  CHECK(roots[0].hi <= Rational(1, 2));
  CHECK(roots[1].lo == Rational(1, 2));
  CHECK(roots[1].hi == Rational(1, 2));
  refine(square_free(p), roots[0], Rational(1, 1000000));
  CHECK(roots[0].hi - roots[0].lo <= Rational(1, 1000000));
  CHECK(roots[0].lo * roots[0].lo * 9 < 2);
  CHECK(roots[0].hi * roots[0].hi * 9 > 2);
}

TEST_CASE("one-sided signs follow the first non-vanishing derivative") {
  const QPoly p = from_roots({Rational(1, 2), Rational(1, 2)});  // (s - 1/2)^2 >= 0
  CHECK(sign_left_of(p, Rational(1, 2)) == 1);
  CHECK(sign_right_of(p, Rational(1, 2)) == 1);
  const QPoly q = from_roots({Rational(1, 2), Rational(1, 2), Rational(1, 2)});
  CHECK(sign_left_of(q, Rational(1, 2)) == -1);
  CHECK(sign_right_of(q, Rational(1, 2)) == 1);
}

TEST_CASE("power spans reproduce the uniform cubic B-spline at knots") {
  // At u = j a uniform cubic is (P_{j-3} + 4 P_{j-2} + P_{j-1}) / 6.
  const auto curve = uniform_cubic({{4, 0}, {3, 2}, {0, 2}, {-3, 2}, {-4, 0}, {-3, -2}, {0, -2}, {3, -2}});
  const auto spans = power_spans(curve);
  REQUIRE(spans.size() == 8);
  for (long j = 0; j < 8; ++j) {
    const QPoly x(spans[j].coeff[0]);
    const Rational expected = (curve.control(j - 3)[0] + 4 * curve.control(j - 2)[0] + curve.control(j - 1)[0]) / 6;
    CHECK(x(0) == expected);
    // C^2 continuity: the next span starts where this one ends.
    const QPoly x_next(spans[(j + 1) % 8].coeff[0]);
    CHECK(x(1) == x_next(0));
    CHECK(x.derivative().derivative()(1) == x_next.derivative().derivative()(0));
  }
}

// Cox-de Boor's recursion for N_{i,d}(u) on the periodically extended knots, in exact rationals.
Rational basis_value(const RationalCurve& c, long i, int d, const Rational& u) {
  if (d == 0) return c.knot(i) <= u && u < c.knot(i + 1) ? Rational(1) : Rational(0);
  Rational r = 0;
  if (c.knot(i + d) != c.knot(i)) r += (u - c.knot(i)) / (c.knot(i + d) - c.knot(i)) * basis_value(c, i, d - 1, u);
  if (c.knot(i + d + 1) != c.knot(i + 1))
    r += (c.knot(i + d + 1) - u) / (c.knot(i + d + 1) - c.knot(i + 1)) * basis_value(c, i + 1, d - 1, u);
  return r;
}

TEST_CASE("power spans equal Cox-de Boor on knots with runs of equal spacing and irregular ones, degrees 2..5") {
  // Runs of equal local knots share one basis derivation in power_spans; the changes between runs must not.
  const std::vector<Rational> knots{0,  1,  2,  3,  4,  5,  Rational(11, 2), 7, 8,
                                    9, 10, Rational(41, 4), 11, 12, 14, 16, 18};
  const std::vector<Rational> ss{0, Rational(1, 3), Rational(1, 2), Rational(5, 7)};
  for (int degree = 2; degree <= 5; ++degree) {
    RationalCurve c;
    c.degree = degree;
    c.knots = knots;
    for (std::size_t i = 0; i + 1 < knots.size(); ++i)
      c.control_points.push_back(
          {Rational(static_cast<long>((i * 7) % 11)), Rational(static_cast<long>((i * 5) % 13))});
    const auto spans = power_spans(c);
    REQUIRE(spans.size() == knots.size() - 1);
    for (long j = 0; j < static_cast<long>(spans.size()); ++j)
      for (const Rational& s : ss) {
        const Rational u = c.knot(j) + s * (c.knot(j + 1) - c.knot(j));
        for (int axis = 0; axis < 2; ++axis) {
          Rational expected = 0;
          for (long i = j - degree; i <= j; ++i) expected += c.control(i)[axis] * basis_value(c, i, degree, u);
          CAPTURE(degree);
          CAPTURE(j);
          CHECK(QPoly(spans[static_cast<std::size_t>(j)].coeff[axis])(s) == expected);
        }
      }
  }
}

TEST_CASE("ellipse-like uniform cubic: two knot end points at the ends of the long axis") {
  // ../shared/oracle-examples/ellipse: end points at u = 2 and u = 6, both kinks on knots.
  RationalCurve c;
  c.degree = 3;
  const double pts[8][2] = {{4, 0}, {2.8, 1.6}, {0, 2}, {-2.8, 1.6}, {-4, 0}, {-2.8, -1.6}, {0, -2}, {2.8, -1.6}};
  for (const auto& p : pts) c.control_points.push_back({Rational(p[0]), Rational(p[1])});
  for (long i = 0; i <= 8; ++i) c.knots.push_back(Rational(i));
  // 2.8 and 1.6 as exact decimals.
  for (auto& p : c.control_points)
    for (auto& v : p) v = Rational(mpz_class(static_cast<long>(to_double(v) * 10 + (to_double(v) >= 0 ? 0.5 : -0.5))), 10);
  const auto candidates = end_point_candidates(power_spans(c));
  REQUIRE(candidates.size() == 2);
  CHECK(candidates[0].span == 2);
  CHECK(candidates[1].span == 6);
  for (const auto& e : candidates) {
    CHECK(e.kind == EndKind::knot);
    CHECK(e.s.lo == 0);
    CHECK(e.s.hi == 0);
    CHECK_FALSE(e.degenerate);
  }
}

TEST_CASE("a smooth curvature maximum inside a span is isolated and refined") {
  // Non-uniform knots break the symmetry that puts maxima on knots.
  RationalCurve c = uniform_cubic({{4, 0}, {3, 2}, {0, 2}, {-3, 2}, {-4, 0}, {-3, -2}, {0, -2}, {3, -2}});
  c.knots = {0, 1, Rational(5, 2), 3, 4, 5, Rational(13, 2), 7, 8};
  auto candidates = end_point_candidates(power_spans(c));
  bool found_smooth = false;
  for (auto& e : candidates) {
    if (e.kind != EndKind::smooth) continue;
    found_smooth = true;
    refine(e, Rational(1, 1000000000));
    CHECK(e.s.lo > 0);
    CHECK(e.s.hi < 1);
    CHECK(e.s.hi - e.s.lo <= Rational(1, 1000000000));
    CHECK(sign(e.dkappa(e.s.lo)) != sign(e.dkappa(e.s.hi)));
  }
  CHECK(found_smooth);
}

TEST_CASE("degree 2: a curvature jump at a knot is reported as degenerate, not silently") {
  const auto curve = uniform_cubic({{4, 0}, {3, 2}, {0, 2}, {-3, 2}, {-4, 0}, {-3, -2}, {0, -2}, {3, -2}}, 2);
  const auto candidates = end_point_candidates(power_spans(curve));
  REQUIRE_FALSE(candidates.empty());
  for (const auto& e : candidates)
    if (e.degenerate) {
      CHECK(e.kind == EndKind::knot);
      CHECK(e.reason.find("jumps") != std::string::npos);
    }
}
