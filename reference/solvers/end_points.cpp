#include "reference/solvers/end_points.hpp"

namespace gsm {

namespace {

// The polynomials of one span that decide curvature: κ = cross / |C'|^3 and dκ/ds = g / |C'|^5 (s-scaling
// cancels in κ and only scales dκ/ds by a positive factor, so signs carry over to u).
struct CurvaturePolys {
  QPoly speed2, cross, g;
};

CurvaturePolys curvature_polys(const RationalSpan& span) {
  const QPoly x(span.coeff[0]), y(span.coeff[1]);
  const QPoly x1 = x.derivative(), y1 = y.derivative(), x2 = x1.derivative(), y2 = y1.derivative();
  const QPoly x3 = x2.derivative(), y3 = y2.derivative();
  CurvaturePolys c;
  c.speed2 = x1 * x1 + y1 * y1;
  c.cross = x1 * y2 - y1 * x2;
  c.g = (x1 * y3 - y1 * x3) * c.speed2 - Rational(3) * c.cross * (x1 * x2 + y1 * y2);
  return c;
}

// Exact comparison of κ at the end of span `left` (s = 1) with κ at the start of span `right` (s = 0).
// κ^2 = cross^2 / speed2^3 is rational, so signs and squares decide. Returns -1, 0, 1 for κ_left <=> κ_right.
int compare_knot_curvatures(const CurvaturePolys& left, const CurvaturePolys& right) {
  const Rational cl = left.cross(1), cr = right.cross(0);
  const int sl = sign(cl), sr = sign(cr);
  if (sl != sr) return sl < sr ? -1 : 1;
  if (sl == 0) return 0;
  const Rational vl = left.speed2(1), vr = right.speed2(0);
  const Rational kl2 = cl * cl / (vl * vl * vl), kr2 = cr * cr / (vr * vr * vr);
  const int magnitude = kl2 < kr2 ? -1 : (kl2 > kr2 ? 1 : 0);
  return sl > 0 ? magnitude : -magnitude;
}

// Sign of κ at the root isolated by `root` of the square-free g: narrow until cross has no root in it.
int curvature_sign_at(const QPoly& g_sf, const QPoly& cross, IsolatingInterval root) {
  if (cross.is_zero()) return 0;
  if (root.lo == root.hi) return sign(cross(root.lo));
  const QPoly common = monic_gcd(g_sf, cross);
  if (common.degree() >= 1 && count_roots(common, root.lo, root.hi) > 0) return 0;  // κ = 0 exactly at the root
  while (count_roots(cross, root.lo, root.hi) > 0) refine(g_sf, root, (root.hi - root.lo) / 2);
  return sign(cross(root.lo));
}

}  // namespace

std::vector<EndPointCandidate> end_point_candidates(const std::vector<RationalSpan>& spans) {
  std::vector<CurvaturePolys> polys;
  for (const auto& span : spans) polys.push_back(curvature_polys(span));
  std::vector<EndPointCandidate> out;
  const std::size_t n = spans.size();
  for (std::size_t j = 0; j < n; ++j) {
    const CurvaturePolys& here = polys[j];
    const CurvaturePolys& before = polys[(j + n - 1) % n];

    // On the knot t_j (s = 0 of span j): one-sided limits of κ and of the sign of dκ/du.
    const int jump = compare_knot_curvatures(before, here);
    const int rises_into = sign_left_of(before.g, Rational(1));  // dκ/du on (t_j - δ, t_j)
    const int falls_from = sign_right_of(here.g, Rational(0));   // dκ/du on (t_j, t_j + δ)
    const bool left_ok = jump < 0 || (jump >= 0 && rises_into > 0);   // κ left of the knot stays below its top
    const bool right_ok = jump > 0 || (jump <= 0 && falls_from < 0);
    const bool positive = sign(jump < 0 ? here.cross(0) : before.cross(1)) > 0;
    if (left_ok && right_ok && positive) {
      EndPointCandidate c;
      // The top of the curvature belongs to the side it is reached from: the circle is that side's osculating one.
      c.span = jump > 0 ? (j + n - 1) % n : j;
      c.s = jump > 0 ? IsolatingInterval{Rational(1), Rational(1)} : IsolatingInterval{Rational(0), Rational(0)};
      const bool smooth = jump == 0 && before.g(1) == 0 && here.g(0) == 0;
      c.kind = smooth ? EndKind::smooth : EndKind::knot;
      if (jump != 0) {
        c.degenerate = true;
        c.reason = "curvature jumps at the knot (degree 2): the medial axis may keep a foot on the knot over a stretch";
      }
      out.push_back(std::move(c));
    }

    // Inside span j: sign changes + to - of dκ/ds with κ > 0.
    if (here.g.is_zero()) {
      if (!here.cross.is_zero()) {
        EndPointCandidate c;
        c.span = j;
        c.s = {Rational(0), Rational(1)};
        c.degenerate = true;
        c.reason = "constant non-zero curvature over a whole span: non-isolated curvature maxima";
        out.push_back(std::move(c));
      }
      continue;
    }
    const QPoly g_sf = square_free(here.g);
    for (const auto& root : isolate_roots(g_sf, Rational(0), Rational(1))) {
      const int before_sign = root.lo == root.hi ? sign_left_of(here.g, root.lo) : sign(here.g(root.lo));
      const int after_sign = root.lo == root.hi ? sign_right_of(here.g, root.hi) : sign(here.g(root.hi));
      if (!(before_sign > 0 && after_sign < 0)) continue;
      if (curvature_sign_at(g_sf, here.cross, root) <= 0) continue;
      EndPointCandidate c;
      c.span = j;
      c.s = root;
      c.dkappa = g_sf;
      c.kind = EndKind::smooth;
      out.push_back(std::move(c));
    }
  }
  return out;
}

void refine(EndPointCandidate& candidate, const Rational& width) {
  if (candidate.dkappa.is_zero()) return;
  refine(candidate.dkappa, candidate.s, width);
}

}  // namespace gsm
