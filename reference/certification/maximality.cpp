#include "reference/certification/maximality.hpp"

#include <cmath>

namespace gsm {

namespace {

// Stored span k's piece of w minus the zones (shifted by multiples of its curve's period n as needed).
std::vector<Ivl> free_segments(int k, const SpanLayout& layout, const std::vector<Ivl>& zones) {
  const double w = layout.w_of_span(k);
  const int n = layout.count[static_cast<std::size_t>(layout.curve_of_span(k))];
  std::vector<Ivl> segs{Ivl(w, w + 1)};
  for (const Ivl& z0 : zones)
    for (int shift = -2; shift <= 2; ++shift) {
      // Shifted copies rounded inward from the exact shift: a smaller zone only means more of the curve is checked.
      const double lo = shift == 0 ? z0.inf() : to_double_up(Rational(z0.inf()) + shift * n);
      const double hi = shift == 0 ? z0.sup() : to_double_down(Rational(z0.sup()) + shift * n);
      if (!(lo < hi)) continue;
      std::vector<Ivl> next;
      for (const Ivl& s : segs) {
        if (hi <= s.inf() || lo >= s.sup()) {
          next.push_back(s);
          continue;
        }
        if (s.inf() < lo) next.push_back({s.inf(), lo});
        if (hi < s.sup()) next.push_back({hi, s.sup()});
      }
      segs = std::move(next);
    }
  return segs;
}

// The subdivision of certify_outside; `at` receives the parameter of the piece that decided a verdict other than
// certified (printed by the caller, outside the upward-rounding scope).
Maximality search_outside(SolverContext& ctx, const Ivl& cx, const Ivl& cy, const Ivl& R2,
                          const std::vector<Ivl>& zones, double& at) {
  const UpwardRounding upward;
  const CurveTable<Ivl>& tab = ctx.ivl;
  const int n = tab.n;
  std::vector<Ivl> stack;
  long budget = ctx.limits.maximality_boxes;
  for (int k = 0; k < n; ++k)
    for (const Ivl& s : free_segments(k, tab.layout, zones)) stack.push_back(s);
  using D = Dual<1, Ivl>;
  while (!stack.empty()) {
    const Ivl W = stack.back();
    stack.pop_back();
    Ivl x, y;
    eval_position(tab, W, x, y);
    const Ivl d = sqr(x - cx) + sqr(y - cy) - R2;
    if (d.inf() > 0) continue;
    // Mean-value form around the middle point.
    const Ivl m = mid_point(W);
    Ivl xm, ym;
    eval_position(tab, m, xm, ym);
    const Ivl dm = sqr(xm - cx) + sqr(ym - cy) - R2;
    if (dm.sup() < 0) {
      at = m.inf();
      return Maximality::not_maximal;
    }
    D xd, yd;
    eval_position(tab, D::variable(W, 0), xd, yd);
    const D dd = sqr(xd - D(cx)) + sqr(yd - D(cy));
    const Ivl mv = dm + dd.d[0] * (W - m);
    if (mv.inf() > 0) continue;
    if (width(W) < ctx.limits.maximality_cap || --budget < 0) {
      at = m.inf();
      return Maximality::undecided;
    }
    Ivl a, b;
    bisect(W, a, b);
    stack.push_back(a);
    stack.push_back(b);
  }
  return Maximality::certified;
}

}  // namespace

MaximalityResult certify_outside(SolverContext& ctx, const Ivl& cx, const Ivl& cy, const Ivl& R2,
                                 const std::vector<Ivl>& zones) {
  double at = 0;
  const Maximality verdict = search_outside(ctx, cx, cy, R2, zones, at);
  char buf[160];
  if (verdict == Maximality::not_maximal)
    std::snprintf(buf, sizeof buf, "curve point strictly inside at w = %.6g", at);
  else if (verdict == Maximality::undecided)
    std::snprintf(buf, sizeof buf,
                  "a further contact point (or a near-contact not separable at the precision cap) near w = %.9g", at);
  else
    buf[0] = 0;
  return {verdict, buf};
}

bool convex_zone(SolverContext& ctx, const Ivl& foot, const Ivl& cx, const Ivl& cy, Ivl& zone) {
  const UpwardRounding upward;
  const CurveTable<Ivl>& tab = ctx.ivl;
  for (double delta = 0.5; delta > 1.0 / (1 << 20); delta *= 0.5) {
    const Ivl Z(foot.inf() - delta, foot.sup() + delta);
    bool ok = true;
    const int pieces = 16;
    // Sub-intervals [t_i, t_i+1] covering Z: neighbours share their end point exactly (t_i is monotone in i under
    // any rounding), so their union is Z.
    auto t = [&](int i) { return i == pieces ? Z.sup() : Z.inf() + (Z.sup() - Z.inf()) * i / pieces; };
    for (int i = 0; i < pieces && ok; ++i) {
      const Ivl sub(t(i), t(i + 1));
      const CurvePoint2<Ivl> p = eval_point2(tab, sub);
      const Ivl d2 = p.tx * p.tx + p.ty * p.ty + (p.x - cx) * p.ax + (p.y - cy) * p.ay;
      ok = d2.inf() > 0;
    }
    if (ok) {
      zone = Z;
      return true;
    }
  }
  return false;
}

MaximalityResult certify_contact_disk(SolverContext& ctx, const Ivl& cx, const Ivl& cy, const Ivl& R2,
                                      const std::vector<Ivl>& feet) {
  std::vector<Ivl> zones;
  for (const Ivl& f : feet) {
    Ivl z;
    if (!convex_zone(ctx, f, cx, cy, z)) {
      // Usually the disk is larger than osculating at that foot: the curve enters it right there.
      std::vector<Ivl> small;
      for (const Ivl& g : feet) small.push_back(Ivl(g.inf() - 1e-4, g.sup() + 1e-4));
      if (certify_outside(ctx, cx, cy, R2, small).status == Maximality::not_maximal)
        return {Maximality::not_maximal, "curve point strictly inside near a foot"};
      return {Maximality::undecided,
              "contact of higher order: the squared distance to the center is not certainly convex at a foot"};
    }
    zones.push_back(z);
  }
  return certify_outside(ctx, cx, cy, R2, zones);
}

namespace {
struct KappaPolys {
  QPoly cross, M, speed2;  // κ = cross / speed2^(3/2), speed2 = |C'|^2 ; sign(dκ/ds) = sign(M)
};
// The curvature polynomials of the span holding the piece [piece, piece + 1) of w.
KappaPolys kappa_polys(const ExactTable& ex, long piece) {
  const int j = ex.layout.span_of(piece);
  const QPoly x(ex.pos[j][0]), y(ex.pos[j][1]);
  const QPoly x1 = x.derivative(), y1 = y.derivative(), x2 = x1.derivative(), y2 = y1.derivative();
  const QPoly x3 = x2.derivative(), y3 = y2.derivative();
  KappaPolys k;
  k.cross = x1 * y2 - y1 * x2;
  k.speed2 = x1 * x1 + y1 * y1;
  k.M = (x1 * y3 - y1 * x3) * k.speed2 - Rational(3) * k.cross * (x1 * x2 + y1 * y2);
  return k;
}
int roots_in(const QPoly& p, const Rational& a, const Rational& b) {  // distinct roots in [a, b]
  if (p.is_zero()) return 1 << 20;
  if (p.degree() == 0) return 0;
  return count_roots(p, a, b);
}
// κ' has sign `want` on (s0, b] (right) resp. [b, s0) (left) and κ > 0 on the closed stretch. s0 is exact or
// isolated by [lo, hi] (exactly one root of M there).
bool side_ok(const KappaPolys& k, const Rational& lo, const Rational& hi, const Rational& b, bool right) {
  if (k.M.is_zero()) return false;
  const Rational& near = right ? hi : lo;
  const Rational a0 = right ? lo : b, b0 = right ? b : hi;
  if (roots_in(k.cross, a0, b0) != 0 || sign(k.cross(a0)) <= 0) return false;
  const int want = right ? -1 : 1;
  if (lo == hi) {
    const int sg = right ? sign_right_of(k.M, lo) : sign_left_of(k.M, lo);
    if (sg != want) return false;
    const int at = k.M(lo) == 0 ? 1 : 0;
    return (right ? roots_in(k.M, lo, b) : roots_in(k.M, b, lo)) - at == 0;
  }
  if (sign(k.M(near)) != want) return false;
  return (right ? roots_in(k.M, hi, b) : roots_in(k.M, b, lo)) == 0;
}
// The farthest local end b (the span's far end first, then halving towards the start) of a monotone stretch.
bool find_side(const KappaPolys& k, const Rational& lo, const Rational& hi, bool right, Rational& b) {
  Rational end = right ? Rational(1) : Rational(0);
  for (int it = 0; it < 40; ++it) {
    if (side_ok(k, lo, hi, end, right)) {
      b = end;
      return true;
    }
    end = right ? (end + hi) / 2 : (end + lo) / 2;
  }
  return false;
}
// Crossing a knot away from the foot, from `here` at local s_here into `next` at s_next: κ > 0 on both sides and
// κ(next) <= κ(here), compared exactly as cross^2 / speed2^3.
bool curvature_not_increasing(const KappaPolys& here, const Rational& s_here, const KappaPolys& next,
                              const Rational& s_next) {
  const Rational c_here = here.cross(s_here), c_next = next.cross(s_next);
  if (sign(c_here) <= 0 || sign(c_next) <= 0) return false;
  const Rational v_here = here.speed2(s_here), v_next = next.speed2(s_next);
  return c_next * c_next * v_here * v_here * v_here <= c_here * c_here * v_next * v_next * v_next;
}
// The far end (global parameter) of the stretch beside an end point, isolated by [lo, hi] in `span`, on which
// the curvature strictly decreases away from it. The stretch continues across knots while κ does not increase
// there: Tait–Kneser's nesting |c(w) - c(u)| < R(w) - R(u) survives a jump of κ in that direction, since the
// centre of curvature then jumps along the normal by exactly the jump of the radius.
bool monotone_stretch(const ExactTable& ex, int span, Rational lo, Rational hi, bool right, Rational& w) {
  const int step = right ? 1 : -1;
  const Rational near_end = right ? Rational(1) : Rational(0), far_end = right ? Rational(0) : Rational(1);
  long j = static_cast<long>(ex.layout.w_of_span(span));  // pieces of w, on the span's own curve
  const int n = ex.layout.count[static_cast<std::size_t>(ex.layout.curve_of_span(span))];
  if (lo == near_end && hi == near_end) {  // the foot is the knot itself: start in the neighbouring span
    j += step;
    lo = hi = far_end;
  }
  KappaPolys k = kappa_polys(ex, j);
  Rational b;
  if (!find_side(k, lo, hi, right, b)) return false;
  for (int crossed = 0; b == near_end && crossed < n / 2; ++crossed) {
    const KappaPolys next = kappa_polys(ex, j + step);
    Rational next_b;
    if (!curvature_not_increasing(k, near_end, next, far_end) || !find_side(next, far_end, far_end, right, next_b))
      break;
    j += step;
    k = next;
    b = next_b;
  }
  w = Rational(j) + b;
  return true;
}
}  // namespace

bool end_point_zone(const ExactTable& ex, int span, const IsolatingInterval& s, Rational& w_lo, Rational& w_hi,
                    std::string& reason) {
  if (s.lo != s.hi && roots_in(kappa_polys(ex, static_cast<long>(ex.layout.w_of_span(span))).M, s.lo, s.hi) != 1) {
    reason = "curvature extremum not isolated";
    return false;
  }
  if (!monotone_stretch(ex, span, s.lo, s.hi, true, w_hi) || !monotone_stretch(ex, span, s.lo, s.hi, false, w_lo)) {
    reason = "curvature not certainly strictly decreasing away from the end point (contact of higher order?)";
    return false;
  }
  return true;
}

}  // namespace gsm
