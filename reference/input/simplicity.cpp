#include "reference/input/simplicity.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "reference/core/input_error.hpp"
#include "reference/certification/interval_curve.hpp"
#include "reference/certification/krawczyk.hpp"
#include "reference/certification/point_difference.hpp"

namespace gsm {

namespace {

// Why a curve is refused: a proven crossing, or two pieces not separated at the precision cap; u1, u2 are the
// unit-frame parameters of the two places.
struct Refusal {
  enum Kind { none, crossing, touching, undecided } kind = none;
  double u1 = 0, u2 = 0;
};

// Parameter boxes W1 x W2 in the global span parameter w (see interval_curve.hpp).
struct PairBox {
  Ivl w1, w2;
  int depth;
};

constexpr int depth_cap = 44;  // boxes of width 2^-44 in w per axis: a curve 1e-12 of its size thin is still told apart
// Two pieces that run within far less than their length of each other (a thin spike whose sides nearly touch) need
// boxes all along the gap, as many as its length over its width: over a thousand million for a spike 1e-5 wide, at
// about five million a second. The search gives up after this many, a few seconds; real fits need a few thousand.
constexpr long box_budget = 1L << 24;

// The curve parameter (unit frame) at the middle of w; under upward rounding (interval evaluation).
double parameter_at(const ExactTable& ex, const Ivl& w) {
  return mid(parameter_u<Ivl>(ex, mid_point(w), [](const Rational& q) { return ivl_of(q); }));
}
std::string parameter_text(const UnitFrame& frame, double u) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", frame.parameter_to_input(u));
  return buf;
}

// Hull of the two parameter intervals along the shorter way around the period, as one interval of w.
Ivl cyclic_hull(const Ivl& a, const Ivl& b, int n) {
  const Ivl direct = hull(a, b);
  // b shifted by -n next to a (a is in an earlier span than b)
  const Ivl wrapped = hull(a, b - Ivl(static_cast<double>(n)));
  return width(wrapped) < width(direct) ? wrapped : direct;
}

// Tangent cone: all pairwise inner products of C_u over H positive => C is injective on H.
bool tangent_cone_ok(const CurveTable<Ivl>& tab, const Ivl& H) {
  Ivl tx, ty;
  eval_tangent(tab, H, tx, ty);
  const Ivl dot = tx * tx + ty * ty;  // independent products on purpose: <a, b> for all a, b in the box
  return dot.inf() > 0;
}

// The certified search, all of it under upward rounding (the caller words the refusal outside).
Refusal find_refusal(const ExactTable& ex) {
  const UpwardRounding upward;
  const CurveTable<Ivl> tab = make_ivl_table(ex);
  const int n = tab.n;

  auto eval_F = [&](const Box<Ivl, 2>& X, Box<Ivl, 2>& F, IMat<Ivl, 2>* J) { eval_point_difference(tab, tab, X, F, J); };

  // Broad phase: span pairs whose position enclosures are disjoint are the ones the subdivision below drops at depth
  // 0 anyway; sweeping the spans by their x extent finds the others in O(n log n + pairs) instead of n^2 tests.
  std::vector<std::array<Ivl, 2>> span_box(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) eval_position(tab, Ivl(j, j + 1), span_box[j][0], span_box[j][1]);
  std::vector<int> by_x(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) by_x[j] = j;
  std::sort(by_x.begin(), by_x.end(), [&](int i, int j) { return span_box[i][0].inf() < span_box[j][0].inf(); });
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int k = i; k < n && span_box[by_x[k]][0].inf() <= span_box[by_x[i]][0].sup(); ++k) {
      const int a = std::min(by_x[i], by_x[k]), b = std::max(by_x[i], by_x[k]);
      if (!disjoint(span_box[a][1], span_box[b][1])) pairs.push_back({a, b});
    }
  std::sort(pairs.begin(), pairs.end());  // the order of the full double loop: the same first refusal

  std::vector<PairBox> stack;
  long boxes = 0;
  for (const auto& [a, b] : pairs) {
      stack.push_back({Ivl(a, a + 1), Ivl(b, b + 1), 0});
      while (!stack.empty()) {
        const PairBox box = stack.back();
        stack.pop_back();
        if (++boxes > box_budget) return {Refusal::undecided, parameter_at(ex, box.w1), parameter_at(ex, box.w2)};
        // Same-span boxes: keep only w1 <= w2 (the other half is the mirror image).
        if (box.w1.inf() >= box.w2.sup()) continue;
        const Ivl H = cyclic_hull(box.w1, box.w2, n);
        if (width(H) <= 2.0 && tangent_cone_ok(tab, H)) continue;
        Ivl x1, y1, x2, y2;
        eval_position(tab, box.w1, x1, y1);
        eval_position(tab, box.w2, x2, y2);
        if (disjoint(x1, x2) || disjoint(y1, y2)) continue;
        if (box.depth >= 2) {
          // Krawczyk on C(w1) - C(w2) = 0 over a slightly inflated box: proves a crossing.
          Box<Ivl, 2> X;
          const Ivl ws[2] = {box.w1, box.w2};
          for (int i = 0; i < 2; ++i) {
            const double m = mid(ws[i]), r = 0.55 * width(ws[i]);
            X[i] = Ivl(m - r, m + r);
          }
          if (!disjoint(X[0], X[1])) {
            // boxes touching the diagonal hold trivial solutions; Krawczyk cannot (and must not) succeed there
          } else {
            const auto k = krawczyk_step<Ivl, 2>(X, eval_F);
            if (k.status == KStatus::proven)
              return {Refusal::crossing, parameter_at(ex, k.K[0]), parameter_at(ex, k.K[1])};
          }
        }
        if (box.depth >= depth_cap) return {Refusal::touching, parameter_at(ex, box.w1), parameter_at(ex, box.w2)};
        const double m1 = mid(box.w1), m2 = mid(box.w2);
        const Ivl h1[2] = {Ivl(box.w1.inf(), m1), Ivl(m1, box.w1.sup())};
        const Ivl h2[2] = {Ivl(box.w2.inf(), m2), Ivl(m2, box.w2.sup())};
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) stack.push_back({h1[i], h2[j], box.depth + 1});
      }
    }
  return {};
}

}  // namespace

void require_simple(const std::vector<RationalSpan>& spans, const std::string& origin, const UnitFrame& frame) {
  const ExactTable ex = make_exact_table(spans, false);  // positions and tangents are all it evaluates
  const Refusal r = find_refusal(ex);
  if (r.kind == Refusal::crossing)
    throw InputError(origin + ": curve self-intersects near u = " + parameter_text(frame, r.u1) +
                     " and u = " + parameter_text(frame, r.u2));
  if (r.kind == Refusal::touching)
    throw InputError(origin + ": curve self-touches or nearly does near u = " + parameter_text(frame, r.u1) +
                     " and u = " + parameter_text(frame, r.u2));
  if (r.kind == Refusal::undecided)
    throw InputError(origin + ": curve comes so near itself near u = " + parameter_text(frame, r.u1) + " and u = " +
                     parameter_text(frame, r.u2) + " that its simplicity was not decided within " +
                     std::to_string(box_budget) + " parameter boxes");
}

}  // namespace gsm
