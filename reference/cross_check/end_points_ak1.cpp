// End points by CGAL's Algebraic_kernel_d_1: every real root of each span's dκ/ds numerator, exactly, and the
// one-sided signs of dκ/du at the knots. The numerator is derived here from the span's power form with CGAL's
// polynomial arithmetic (dκ/ds = (2 cross' |C'|^2 - 3 cross (|C'|^2)') / (2 |C'|^5), the quotient rule on
// κ = cross |C'|^-3), not taken from the subdivision solver's tables.
#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>

#include <algorithm>

#include "reference/cross_check/cross_check.hpp"
#include "reference/cross_check/integer_polynomials.hpp"
#include "reference/certification/maximality.hpp"

namespace gsm {

namespace {

using Kernel = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using Poly = Kernel::Polynomial_1;
using Real = Kernel::Algebraic_real_1;
using Bound = Kernel::Bound;

Rational to_rational(const Bound& b) { return Rational(b.mpq()); }

Poly polynomial(const std::vector<CGAL::Gmpz>& coefficients) { return Poly(coefficients.begin(), coefficients.end()); }

// The span's curvature polynomials in s, with integer coefficients (the span scaled by a positive integer, which
// changes neither the roots nor the signs).
struct SpanCurvature {
  Poly cross, numerator;        // cross = x'y'' - y'x'' (sign of κ); numerator: sign of dκ/ds
  std::vector<Real> roots;      // every real root of the numerator, sorted (empty when it vanishes identically)
  // Exact κ-deciding values at the span ends (unscaled), for the comparison across a knot.
  std::array<Rational, 2> cross_at, speed2_at;
};

SpanCurvature span_curvature(const Kernel& kernel, const RationalSpan& span) {
  const auto xy = integer_coordinates(span, common_denominator({span}));
  const Poly x = polynomial(xy[0]), y = polynomial(xy[1]);
  const Poly x1 = CGAL::differentiate(x), y1 = CGAL::differentiate(y);
  const Poly x2 = CGAL::differentiate(x1), y2 = CGAL::differentiate(y1);
  SpanCurvature c;
  c.cross = x1 * y2 - y1 * x2;
  const Poly speed2 = x1 * x1 + y1 * y1;
  c.numerator = Poly(2) * CGAL::differentiate(c.cross) * speed2 - Poly(3) * c.cross * CGAL::differentiate(speed2);
  if (!CGAL::is_zero(c.numerator)) {
    std::vector<std::pair<Real, unsigned>> with_multiplicity;
    kernel.solve_1_object()(c.numerator, std::back_inserter(with_multiplicity));
    for (const auto& [root, multiplicity] : with_multiplicity) c.roots.push_back(root);
  }
  // κ is invariant under the positive scaling, but comparing two spans' κ needs the unscaled values.
  for (int end = 0; end < 2; ++end) {
    const Rational s(end);
    auto derivative_at = [&](const std::vector<Rational>& p, int order) {
      Rational v = 0, power = 1;
      for (std::size_t k = static_cast<std::size_t>(order); k < p.size(); ++k) {
        Rational falling = 1;
        for (int i = 0; i < order; ++i) falling *= static_cast<long>(k) - i;
        v += falling * p[k] * power;
        power *= s;
      }
      return v;
    };
    const Rational dx = derivative_at(span.coeff[0], 1), dy = derivative_at(span.coeff[1], 1);
    const Rational ddx = derivative_at(span.coeff[0], 2), ddy = derivative_at(span.coeff[1], 2);
    c.cross_at[static_cast<std::size_t>(end)] = dx * ddy - dy * ddx;
    c.speed2_at[static_cast<std::size_t>(end)] = dx * dx + dy * dy;
  }
  return c;
}

int sign_of(CGAL::Sign s) { return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0); }

// Sign of p on (x - δ, x) (left) or (x, x + δ) (right) for small δ > 0: p at a rational between x and the
// nearest root of p on that side (roots: all real roots of p, sorted).
int one_sided_sign(const Kernel& kernel, const Poly& p, const std::vector<Real>& roots, const Real& x, bool right) {
  if (CGAL::is_zero(p)) return 0;
  const auto compare = kernel.compare_1_object();
  const Real* neighbour = nullptr;
  for (const Real& r : roots) {
    if (right && compare(r, x) == CGAL::LARGER) {
      neighbour = &r;
      break;
    }
    if (!right && compare(r, x) == CGAL::SMALLER) neighbour = &r;
  }
  Bound sample;
  if (neighbour) {
    sample = right ? kernel.bound_between_1_object()(x, *neighbour) : kernel.bound_between_1_object()(*neighbour, x);
  } else {
    const auto approx = kernel.approximate_absolute_1_object()(x, 4);
    sample = right ? approx.second + Bound(1) : approx.first - Bound(1);
  }
  return sign_of(kernel.sign_at_1_object()(p, kernel.construct_algebraic_real_1_object()(sample)));
}

// κ_left(1) <=> κ_right(0) exactly, from κ^2 = cross^2 / speed2^3 and the signs: -1, 0, 1.
int compare_knot_curvature(const SpanCurvature& left, const SpanCurvature& right) {
  const Rational& cl = left.cross_at[1];
  const Rational& cr = right.cross_at[0];
  const int sl = sgn(cl), sr = sgn(cr);
  if (sl != sr) return sl < sr ? -1 : 1;
  if (sl == 0) return 0;
  const Rational vl = left.speed2_at[1], vr = right.speed2_at[0];
  const int magnitude = sgn(cl * cl * vr * vr * vr - cr * cr * vl * vl * vl);
  return sl > 0 ? magnitude : -magnitude;
}

// The same maximality certificate the subdivision solver gives its end points: the Tait–Kneser zone around the
// foot, no curve point inside the osculating disk elsewhere.
void decide_maximality(SolverContext& ctx, AlgebraicSolution& solution, bool degenerate) {
  const AlgebraicFoot& foot = solution.feet[0];
  const int j = foot.span;
  // The osculating disk's enclosure under upward rounding; the certificates open their own scopes.
  struct Disk {
    Ivl cx, cy, rho2, near_foot;
  };
  const Disk disk = [&] {
    const UpwardRounding upward;
    const CurveTable<Ivl>& tab = ctx.ivl;
    const Ivl s(to_double_down(foot.s.lo), to_double_up(foot.s.hi));
    const Ivl x = horner(tab.pos[j][0], s), y = horner(tab.pos[j][1], s);
    const Ivl tx = horner(tab.du[j][0], s), ty = horner(tab.du[j][1], s);
    const Ivl ax = horner(tab.duu[j][0], s), ay = horner(tab.duu[j][1], s);
    const Ivl speed2 = sqr(tx) + sqr(ty), cross = tx * ay - ty * ax;
    const Ivl k = speed2 / cross;
    return Disk{x - ty * k, y + tx * k, sqr(speed2) * speed2 / sqr(cross), Ivl(j) + s + Ivl(-1e-3, 1e-3)};
  }();
  const Ivl &cx = disk.cx, &cy = disk.cy, &rho2 = disk.rho2;
  Rational w_lo, w_hi;
  std::string why;
  if (degenerate || !end_point_zone(ctx.ex, j, foot.s, w_lo, w_hi, why)) {
    const MaximalityResult m = certify_outside(ctx, cx, cy, rho2, {disk.near_foot});
    solution.verdict = m.status == Maximality::not_maximal ? AlgebraicVerdict::rejected : AlgebraicVerdict::undecided;
    if (!degenerate) solution.reason = m.status == Maximality::not_maximal ? "osculating disk not maximal" : why;
    return;
  }
  const MaximalityResult m = certify_outside(ctx, cx, cy, rho2, {Ivl(to_double_up(w_lo), to_double_down(w_hi))});
  if (m.status == Maximality::certified) {
    solution.verdict = AlgebraicVerdict::maximal;
  } else if (m.status == Maximality::not_maximal) {
    solution.verdict = AlgebraicVerdict::rejected;
    solution.reason = "osculating disk not maximal: " + m.reason;
  } else {
    solution.verdict = AlgebraicVerdict::undecided;
    solution.reason = m.reason;
  }
}

IsolatingInterval approximation(const Kernel& kernel, const Real& r, int bits) {
  const auto a = kernel.approximate_absolute_1_object()(r, bits);
  return {to_rational(a.first), to_rational(a.second)};
}

}  // namespace

AlgebraicSolutions algebraic_end_points(const LoadedCurve& unit, SolverContext& ctx) {
  const Kernel kernel;
  const auto compare = kernel.compare_1_object();
  const Real zero = kernel.construct_algebraic_real_1_object()(0), one = kernel.construct_algebraic_real_1_object()(1);
  std::vector<SpanCurvature> spans;
  for (const auto& span : unit.spans) spans.push_back(span_curvature(kernel, span));
  AlgebraicSolutions out;
  const std::size_t n = spans.size();
  for (std::size_t j = 0; j < n; ++j) {
    const SpanCurvature& here = spans[j];
    const SpanCurvature& before = spans[(j + n - 1) % n];

    // The knot t_j: κ from both sides and the sign of dκ/du just before and just after it.
    const int jump = compare_knot_curvature(before, here);
    const int rising_before = one_sided_sign(kernel, before.numerator, before.roots, one, false);
    const int falling_after = one_sided_sign(kernel, here.numerator, here.roots, zero, true);
    const bool maximum = (jump < 0 || rising_before > 0) && (jump > 0 || falling_after < 0);
    if (maximum) {
      AlgebraicSolution s;
      s.type = PointType::end;
      // Reached from the left (κ jumps down across the knot): the foot is s = 1 of the span before.
      s.feet = {jump > 0 ? AlgebraicFoot{static_cast<int>((j + n - 1) % n), {Rational(1), Rational(1)}}
                         : AlgebraicFoot{static_cast<int>(j), {Rational(0), Rational(0)}}};
      s.refine = [](std::vector<AlgebraicFoot>&, int) {};  // an exact rational foot
      const int kappa_sign = sgn(jump < 0 ? here.cross_at[0] : before.cross_at[1]);
      if (kappa_sign <= 0) {
        s.verdict = AlgebraicVerdict::rejected;
        s.reason = "curvature maximum on a knot with κ <= 0";
      } else if (jump != 0) {
        s.verdict = AlgebraicVerdict::undecided;
        s.reason = "curvature jumps at the knot (degree 2)";
        decide_maximality(ctx, s, true);
      } else {
        decide_maximality(ctx, s, false);
      }
      out.solutions.push_back(std::move(s));
    }

    // Inside the span: every root of the numerator in (0, 1).
    if (CGAL::is_zero(here.numerator)) {
      if (!CGAL::is_zero(here.cross))
        out.undecided_parts.push_back("span " + std::to_string(j) + ": constant non-zero curvature over the span");
      continue;
    }
    for (const Real& root : here.roots) {
      if (compare(root, zero) != CGAL::LARGER || compare(root, one) != CGAL::SMALLER) continue;
      AlgebraicSolution s;
      s.type = PointType::end;
      s.feet = {{static_cast<int>(j), approximation(kernel, root, 80)}};
      s.refine = [kernel, root](std::vector<AlgebraicFoot>& feet, int bits) {
        feet[0].s = approximation(kernel, root, bits);
      };
      const int before_sign = one_sided_sign(kernel, here.numerator, here.roots, root, false);
      const int after_sign = one_sided_sign(kernel, here.numerator, here.roots, root, true);
      const int kappa_sign = sign_of(kernel.sign_at_1_object()(here.cross, root));
      if (!(before_sign > 0 && after_sign < 0)) {
        s.verdict = AlgebraicVerdict::rejected;
        s.reason = "root of dκ/ds that is not a curvature maximum";
      } else if (kappa_sign <= 0) {
        s.verdict = AlgebraicVerdict::rejected;
        s.reason = "curvature maximum with κ <= 0";
      } else {
        decide_maximality(ctx, s, false);
      }
      out.solutions.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace gsm
