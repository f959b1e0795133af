#include "reference/input/region_checks.hpp"

#include <algorithm>

#include "reference/certification/interval_curve.hpp"
#include "reference/certification/krawczyk.hpp"
#include "reference/certification/point_difference.hpp"
#include "reference/numbers/qpoly.hpp"

namespace gsm {

namespace {

// Parameter boxes W_a x W_b in the two curves' global span parameters (see interval_curve.hpp).
struct PairBox {
  Ivl wa, wb;
  int depth;
};

// Boxes of width 2^-44 in w per axis, as for a curve's own simplicity: curves 1e-12 of their size apart are still
// told apart.
constexpr int depth_cap = 44;

double parameter_at(const ExactTable& ex, const Ivl& w) {
  return mid(parameter_u<Ivl>(ex, mid_point(w), [](const Rational& q) { return ivl_of(q); }));
}

}  // namespace

Contact find_contact(const std::vector<RationalSpan>& a, const std::vector<RationalSpan>& b) {
  const ExactTable exa = make_exact_table(a, false), exb = make_exact_table(b, false);
  const UpwardRounding upward;
  const CurveTable<Ivl> ta = make_ivl_table(exa), tb = make_ivl_table(exb);

  // C_a(w_a) - C_b(w_b) = 0: two different curves, so every solution is a common point (no trivial diagonal).
  auto eval_F = [&](const Box<Ivl, 2>& X, Box<Ivl, 2>& F, IMat<Ivl, 2>* J) { eval_point_difference(ta, tb, X, F, J); };

  // Broad phase: span pairs with disjoint position enclosures are dropped at once.
  std::vector<std::array<Ivl, 2>> box_a(static_cast<std::size_t>(ta.n)), box_b(static_cast<std::size_t>(tb.n));
  for (int j = 0; j < ta.n; ++j) eval_position(ta, Ivl(j, j + 1), box_a[j][0], box_a[j][1]);
  for (int j = 0; j < tb.n; ++j) eval_position(tb, Ivl(j, j + 1), box_b[j][0], box_b[j][1]);
  std::vector<PairBox> stack;
  for (int i = 0; i < ta.n; ++i)
    for (int j = 0; j < tb.n; ++j) {
      if (disjoint(box_a[i][0], box_b[j][0]) || disjoint(box_a[i][1], box_b[j][1])) continue;
      stack.push_back({Ivl(i, i + 1), Ivl(j, j + 1), 0});
      while (!stack.empty()) {
        const PairBox box = stack.back();
        stack.pop_back();
        Ivl x1, y1, x2, y2;
        eval_position(ta, box.wa, x1, y1);
        eval_position(tb, box.wb, x2, y2);
        if (disjoint(x1, x2) || disjoint(y1, y2)) continue;
        if (box.depth >= 2) {
          // Krawczyk over a slightly inflated box: proves a crossing.
          Box<Ivl, 2> X;
          const Ivl ws[2] = {box.wa, box.wb};
          for (int k = 0; k < 2; ++k) {
            const double m = mid(ws[k]), r = 0.55 * width(ws[k]);
            X[k] = Ivl(m - r, m + r);
          }
          const auto k = krawczyk_step<Ivl, 2>(X, eval_F);
          if (k.status == KStatus::proven)
            return {Contact::crossing, parameter_at(exa, k.K[0]), parameter_at(exb, k.K[1])};
        }
        if (box.depth >= depth_cap)
          return {Contact::touching, parameter_at(exa, box.wa), parameter_at(exb, box.wb)};
        const double m1 = mid(box.wa), m2 = mid(box.wb);
        const Ivl h1[2] = {Ivl(box.wa.inf(), m1), Ivl(m1, box.wa.sup())};
        const Ivl h2[2] = {Ivl(box.wb.inf(), m2), Ivl(m2, box.wb.sup())};
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q) stack.push_back({h1[p], h2[q], box.depth + 1});
      }
    }
  return {};
}

std::array<Rational, 2> point_on(const std::vector<RationalSpan>& spans, std::size_t j, const Rational& s) {
  std::array<Rational, 2> p;
  for (int a = 0; a < 2; ++a) p[a] = QPoly(spans[j].coeff[a])(s);
  return p;
}

std::optional<int> winding_number(const std::vector<RationalSpan>& spans, const std::array<Rational, 2>& p) {
  // Signed crossings of the ray {p + t (1, 0), t > 0}: where y - p_y changes sign from - to + the curve passes
  // upwards (+1), from + to - downwards (-1); touching roots change nothing. Each span owns its roots in [0, 1).
  const std::size_t n = spans.size();
  std::vector<QPoly> g(n), h(n);
  for (std::size_t j = 0; j < n; ++j) {
    g[j] = QPoly(spans[j].coeff[1]) - QPoly({p[1]});
    h[j] = QPoly(spans[j].coeff[0]) - QPoly({p[0]});
    if (g[j].is_zero()) return std::nullopt;  // a horizontal span on the ray's line
  }
  int winding = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const QPoly& gj = g[j];
    auto count = [&](int before, int after, int side) {
      if (before < 0 && after > 0) winding += side > 0 ? 1 : 0;
      if (before > 0 && after < 0) winding -= side > 0 ? 1 : 0;
    };
    // The knot at s = 0: the sign before it is the previous span's at its end.
    if (sign(gj(Rational(0))) == 0) {
      const int side = sign(h[j](Rational(0)));
      if (side == 0) return std::nullopt;  // p is this knot
      count(sign_left_of(g[(j + n - 1) % n], Rational(1)), sign_right_of(gj, Rational(0)), side);
    }
    if (gj.degree() < 1) continue;
    const QPoly sf = square_free(gj);
    for (IsolatingInterval root : isolate_roots(sf, Rational(0), Rational(1))) {
      const int before = root.lo == root.hi ? sign_left_of(gj, root.lo) : sign(gj(root.lo));
      const int after = root.lo == root.hi ? sign_right_of(gj, root.hi) : sign(gj(root.hi));
      if (before == after) continue;  // a touching root: no crossing whichever side it lies on
      int side;
      if (root.lo == root.hi) {
        side = sign(h[j](root.lo));
      } else if (h[j].is_zero()) {
        side = 0;
      } else {
        // Narrow the root until x - p_x has no root beside it; a common root means p is on the curve.
        const QPoly common = monic_gcd(sf, h[j]);
        if (common.degree() >= 1 && count_roots(common, root.lo, root.hi) > 0) return std::nullopt;
        while (count_roots(h[j], root.lo, root.hi) > 0) refine(sf, root, (root.hi - root.lo) / 2);
        side = sign(h[j](root.lo));
      }
      if (side == 0) return std::nullopt;
      count(before, after, side);
    }
  }
  return winding;
}

}  // namespace gsm
