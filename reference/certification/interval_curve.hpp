#pragma once
// Interval evaluation of a closed piecewise-polynomial curve in a global span parameter w in R (periodic with
// period n = span count): span j = floor(w) mod n, local s = w - floor(w), u = t_j + s h_j.
//
// Derivatives with respect to u (C_u, C_uu) are used for tangents: C_u is continuous across knots (degree >= 2),
// so every function of (C, C_u) is continuous in w. Over an interval of w crossing knots, the evaluation splits
// at the knots and takes the hull of the pieces; values and w-derivatives (Dual) are then valid enclosures over
// the whole interval, which is what the mean-value form behind Krawczyk needs (a continuous, piecewise-C1 map
// whose Jacobian enclosure contains every piece's Jacobian).
#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "reference/numbers/interval.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm {

// Where the spans of one or several closed curves (a region's boundary) lie in the global span parameter w.
// Curve c's span j, stored at index first[c] + j of every table, covers w in [offset[c] + j, offset[c] + j + 1),
// and w is periodic per curve with period count[c]. Curves lie `stride` apart (stride >= 4 x the largest count), so
// the curve of any w within a curve's length of its spans is unambiguous: evaluation, hulls across a curve's seam
// and shifts by its period never reach another curve. One curve: offset 0, w periodic with period n, as always.
struct SpanLayout {
  std::vector<int> first{0}, count{0};
  std::vector<long> offset{0};
  long stride = 0;

  static SpanLayout of(const std::vector<int>& counts);
  int curves() const { return static_cast<int>(count.size()); }
  // The curve of the piece [k, k + 1) of w, and the storage index of its span.
  int curve_of_piece(long k) const {
    if (count.size() == 1) return 0;
    long c = (k + stride / 4) / stride - ((k + stride / 4) % stride < 0 ? 1 : 0);
    return static_cast<int>(std::clamp<long>(c, 0, curves() - 1));
  }
  int span_of(long k) const {
    const int c = curve_of_piece(k);
    const long n = count[static_cast<std::size_t>(c)], local = k - offset[static_cast<std::size_t>(c)];
    return first[static_cast<std::size_t>(c)] + static_cast<int>(((local % n) + n) % n);
  }
  // Whole periods of curve c between the piece k and its span's home position.
  long periods_of_piece(long k) const {
    const int c = curve_of_piece(k);
    const long n = count[static_cast<std::size_t>(c)], local = k - offset[static_cast<std::size_t>(c)];
    return (local - ((local % n) + n) % n) / n;
  }
  int curve_of(double w) const {
    if (count.size() == 1 || !std::isfinite(w)) return 0;
    return curve_of_piece(static_cast<long>(std::floor(w)));
  }
  int period_at(double w) const { return count[static_cast<std::size_t>(curve_of(w))]; }
  int curve_of_span(int stored) const {
    int c = 0;
    while (c + 1 < curves() && stored >= first[static_cast<std::size_t>(c + 1)]) ++c;
    return c;
  }
  // The w of the start of a stored span.
  double w_of_span(int stored) const {
    const int c = curve_of_span(stored);
    return static_cast<double>(offset[static_cast<std::size_t>(c)] + (stored - first[static_cast<std::size_t>(c)]));
  }
  // w reduced by whole periods of its curve into [offset, offset + count).
  double reduce(double w) const {
    const std::size_t c = static_cast<std::size_t>(curve_of(w));
    double m = std::fmod(w - static_cast<double>(offset[c]), static_cast<double>(count[c]));
    if (m < 0) m += count[c];
    return static_cast<double>(offset[c]) + m;
  }
  // The stored position of a w in curve c's home [offset, offset + count]: first[c] + (w - offset[c]), the
  // concatenated parameter of the stored spans (w itself for one curve).
  double stored_position(double w) const {
    const std::size_t c = static_cast<std::size_t>(curve_of(w));
    return w - static_cast<double>(offset[c] - first[c]);
  }
  bool same_curve(double a, double b) const { return count.size() == 1 || curve_of(a) == curve_of(b); }
};

template <class I>
struct CurveTable {
  int n = 0, p = 0;
  SpanLayout layout;
  // Per span, per axis, power coefficients in s of C, C_u = C_s / h and C_uu = C_ss / h^2.
  std::vector<std::array<std::vector<I>, 2>> pos, du, duu;
  // Per span, in s: cross = x'y'' - y'x'' (sign of κ), M = numerator of dκ/ds (sign of κ'), Ms = dM/ds.
  std::vector<std::vector<I>> kcross, kM, kMs;
  // Exact signs: kjump[j] = sign(κ_j(0+) - κ_{j-1}(1-)) (the curvature jump at knot j: non-zero only when the
  // curve is not C2 there, e.g. degree 2); kM_in[j] = signs of M_j on (0, δ) and on (1 - δ, 1).
  std::vector<int> kjump;
  std::vector<std::array<int, 2>> kM_in;
  std::shared_ptr<const std::vector<std::vector<Rational>>> kM_exact;  // the same M, exact (for sign decisions)
  // Exact root data per span, as outward-rounded double enclosures of isolated roots in the open (0, 1):
  // kM_changes: the roots where M changes sign; kcross_roots: every root of cross (κ = 0); kcross_in[j]: sign of
  // cross on (0, δ) (0 when cross vanishes identically).
  std::vector<std::vector<std::array<double, 2>>> kM_changes, kcross_roots;
  std::vector<int> kcross_in;
};

// Exact rational per-span polynomials (the same three), from which the interval tables are rounded.
struct ExactTable {
  int n = 0, p = 0;
  SpanLayout layout;
  std::vector<Rational> t0, h;
  std::vector<Rational> curve_period;  // per curve
  std::vector<std::array<std::vector<Rational>, 2>> pos, du, duu;
  std::vector<std::vector<Rational>> kcross, kM, kMs;
  std::vector<int> kjump;
  std::vector<std::array<int, 2>> kM_in;
  std::vector<std::vector<std::array<double, 2>>> kM_changes, kcross_roots;
  std::vector<int> kcross_in;
};
// `curvature`: also the curvature polynomials, knot jumps and isolated roots of κ' and κ per span (exact Sturm
// isolation, the costly part on high degrees). Without it every curvature member is empty and the table serves
// position and derivative evaluation only (simplicity, where the curvature work was most of the loading time).
// `curve_counts`: the span counts of the curves the spans are the concatenation of (empty: one curve).
ExactTable make_exact_table(const std::vector<RationalSpan>& spans, bool curvature = true,
                            const std::vector<int>& curve_counts = {});
CurveTable<Ivl> make_ivl_table(const ExactTable& exact);
CurveTable<Mp> make_mp_table(const ExactTable& exact);  // at the thread's MpPrecision

template <class T, class I>
T horner(const std::vector<I>& c, const T& s) {
  T r(c.back());
  for (std::size_t k = c.size() - 1; k-- > 0;) r = r * s + c[k];
  return r;
}

template <class T>
struct CurvePoint {
  T x, y;    // C
  T tx, ty;  // C_u
};
template <class T>
struct CurvePoint2 {
  T x, y, tx, ty, ax, ay;  // C, C_u, C_uu
};

template <class T>
CurvePoint<T> hull(const CurvePoint<T>& a, const CurvePoint<T>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.tx, b.tx), hull(a.ty, b.ty)};
}
template <class T>
CurvePoint2<T> hull(const CurvePoint2<T>& a, const CurvePoint2<T>& b) {
  return {hull(a.x, b.x), hull(a.y, b.y), hull(a.tx, b.tx), hull(a.ty, b.ty), hull(a.ax, b.ax), hull(a.ay, b.ay)};
}

// Calls piece(j, s) for every span piece of the interval value of w (s = w - k restricted to [k, k+1]).
// Every curve evaluation goes through here: with double intervals it refuses to run outside an UpwardRounding scope.
template <class I, class T, class Piece>
void for_each_piece(const T& w, const SpanLayout& layout, Piece&& piece) {
  if constexpr (std::is_same_v<I, Ivl>) require_upward_rounding();
  const I& v = value(w);
  const double lo = lower(v), hi = upper(v);
  long k0 = static_cast<long>(std::floor(lo));
  long k1 = static_cast<long>(std::ceil(hi)) - 1;
  if (k1 < k0) k1 = k0;  // a point exactly on an integer
  for (long k = k0; k <= k1; ++k) {
    I part = v;
    if (k1 > k0) {
      I cell(static_cast<double>(k));
      cell = hull(cell, I(static_cast<double>(k + 1)));
      if (!intersect(v, cell, part)) continue;
    }
    const T s = with_value(w, part - I(static_cast<double>(k)));
    piece(layout.span_of(k), k, s);
  }
}

template <class I, class T>
CurvePoint<T> eval_point(const CurveTable<I>& tab, const T& w) {
  bool first = true;
  CurvePoint<T> out;
  for_each_piece<I>(w, tab.layout, [&](int j, long, const T& s) {
    CurvePoint<T> c{horner(tab.pos[j][0], s), horner(tab.pos[j][1], s), horner(tab.du[j][0], s),
                    horner(tab.du[j][1], s)};
    out = first ? c : hull(out, c);
    first = false;
  });
  return out;
}

// Signed curvature κ = (x'y'' - y'x'') / |C'|^3 from C_u and C_uu (any interval or dual type).
template <class T>
T curvature(const T& tx, const T& ty, const T& ax, const T& ay) {
  const T sp2 = sqr(tx) + sqr(ty);
  return (tx * ay - ty * ax) / (sp2 * sqrt(sp2));
}
template <class T>
T curvature(const CurvePoint2<T>& q) {
  return curvature(q.tx, q.ty, q.ax, q.ay);
}

template <class I, class T>
CurvePoint2<T> eval_point2(const CurveTable<I>& tab, const T& w) {
  bool first = true;
  CurvePoint2<T> out;
  for_each_piece<I>(w, tab.layout, [&](int j, long, const T& s) {
    CurvePoint2<T> c{horner(tab.pos[j][0], s), horner(tab.pos[j][1], s), horner(tab.du[j][0], s),
                     horner(tab.du[j][1], s),  horner(tab.duu[j][0], s), horner(tab.duu[j][1], s)};
    out = first ? c : hull(out, c);
    first = false;
  });
  return out;
}

// Position only (cheaper).
template <class I, class T>
void eval_position(const CurveTable<I>& tab, const T& w, T& x, T& y) {
  bool first = true;
  for_each_piece<I>(w, tab.layout, [&](int j, long, const T& s) {
    T a = horner(tab.pos[j][0], s), b = horner(tab.pos[j][1], s);
    if (first) {
      x = a;
      y = b;
    } else {
      x = hull(x, a);
      y = hull(y, b);
    }
    first = false;
  });
}

// Tangent C_u only.
template <class I, class T>
void eval_tangent(const CurveTable<I>& tab, const T& w, T& tx, T& ty) {
  bool first = true;
  for_each_piece<I>(w, tab.layout, [&](int j, long, const T& s) {
    T a = horner(tab.du[j][0], s), b = horner(tab.du[j][1], s);
    if (first) {
      tx = a;
      ty = b;
    } else {
      tx = hull(tx, a);
      ty = hull(ty, b);
    }
    first = false;
  });
}

// A scalar per-span polynomial table over an interval of w (hull over the pieces).
template <class I, class T>
T eval_scalar(const std::vector<std::vector<I>>& table, const SpanLayout& layout, const T& w) {
  bool first = true;
  T out;
  for_each_piece<I>(w, layout, [&](int j, long, const T& s) {
    T v = horner(table[j], s);
    out = first ? v : hull(out, v);
    first = false;
  });
  return out;
}

// The signs of κ' along the stretch H in order, equal neighbours merged (so they alternate); a curvature jump at a
// knot counts like a stretch of κ' of its sign. Each knot piece is either of constant sign or strictly monotone κ'.
struct SlopeSigns {
  int sign[64];
  int count = 0;
};
// False when the pattern cannot be certified; with `convex`, also when κ > 0 on H cannot be certified.
template <class I>
bool kappa_slope_signs(const CurveTable<I>& tab, const I& H, bool convex, SlopeSigns& out) {
  int* signs = out.sign;
  int& count = out.count;
  count = 0;
  bool ok = true, first = true;
  auto push = [&](int sg) {
    if (count >= 60) {
      ok = false;
      return;
    }
    if (count == 0 || signs[count - 1] != sg) signs[count++] = sg;
  };
  const bool exact = !tab.kM_changes.empty();
  for_each_piece<I>(H, tab.layout, [&](int j, long, const I& S) {
    if (!ok) return;
    // Entering span j across its knot: a curvature jump counts like a stretch of κ' of its sign.
    if (!first && !tab.kjump.empty() && tab.kjump[j] != 0) push(tab.kjump[j]);
    first = false;
    if (exact) {
      // Exact root data: κ > 0 on [a, b] and the sign pattern of κ' there.
      const double a = lower(S), b = upper(S);
      if (convex) {
        for (const auto& r : tab.kcross_roots[j])
          if (!(r[1] < a || r[0] > b)) {
            ok = false;  // κ = 0 in [a, b] (or not separable from it)
            return;
          }
        // No root of cross in [a, b]: its sign there is the sign at any point.
        if (!(lower(horner(tab.kcross[j], mid_point(S))) > 0)) {
          ok = false;
          return;
        }
      }
      int sg = tab.kM_in[j][0];
      if (sg == 0) {
        ok = false;
        return;
      }
      for (const auto& r : tab.kM_changes[j]) {
        if (r[1] <= a) {
          sg = -sg;  // a sign change before a
          continue;
        }
        if (r[0] < a) {
          ok = false;  // straddles a
          return;
        }
        if (r[0] >= b) break;
        if (r[1] > b) {
          ok = false;  // straddles b
          return;
        }
        push(sg);  // a sign change strictly inside (a, b)
        sg = -sg;
      }
      push(sg);
      return;
    }
    if (convex && lower(horner(tab.kcross[j], S)) <= 0) {
      ok = false;
      return;
    }
    const I m = horner(tab.kM[j], S);
    if (!has_zero(m)) {
      push(lower(m) > 0 ? 1 : -1);
      return;
    }
    if (has_zero(horner(tab.kMs[j], S))) {
      ok = false;
      return;
    }
    const I ml = horner(tab.kM[j], I(lower(S))), mh = horner(tab.kM[j], I(upper(S)));
    if (has_zero(ml) || has_zero(mh)) {
      ok = false;
      return;
    }
    push(lower(ml) > 0 ? 1 : -1);
    push(lower(mh) > 0 ? 1 : -1);
  });
  return ok && count > 0;
}

// At most one critical point of the curvature on the stretch H, and κ > 0 there. Returns the number of sign changes
// of κ' (0 or 1), or -1 when this cannot be certified.
template <class I>
int kappa_sign_changes(const CurveTable<I>& tab, const I& H) {
  SlopeSigns signs;
  if (!kappa_slope_signs(tab, H, true, signs)) return -1;
  return signs.count - 1 <= 1 ? signs.count - 1 : -1;
}

// True when the certified sign sequence of κ' on H contains `maxima` rises each followed by a fall (+ - + - ...
// as a subsequence, 2 * maxima signs): H holds at least that many separate interior curvature maxima.
inline bool has_maxima(const SlopeSigns& s, int maxima) {
  const int from = s.sign[0] > 0 ? 0 : 1;
  return s.count - from >= 2 * maxima;
}

// The curve parameter u of a global parameter w, as an interval (exact table for t0, h).
template <class I>
I parameter_u(const ExactTable& ex, const I& w, I (*from_rational)(const Rational&)) {
  bool first = true;
  I out;
  for_each_piece<I>(w, ex.layout, [&](int j, long k, const I& s) {
    // u = t0_j + s h_j, plus whole periods of the curve for pieces outside its spans.
    const long q = ex.layout.periods_of_piece(k);
    const Rational& period = ex.curve_period[static_cast<std::size_t>(ex.layout.curve_of_piece(k))];
    I u = from_rational(ex.t0[j] + Rational(q) * period) + s * from_rational(ex.h[j]);
    out = first ? u : hull(out, u);
    first = false;
  });
  return out;
}

}  // namespace gsm
