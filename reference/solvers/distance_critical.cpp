#include "reference/solvers/distance_critical.hpp"

#include "reference/core/explain_log.hpp"

#include <type_traits>

namespace gsm {

template <class I>
void dc_system(const CurveTable<I>& tab, const Box<I, 2>& X, Box<I, 2>& F, IMat<I, 2>* J) {
  if (!J) {
    const CurvePoint<I> a = eval_point(tab, X[0]), b = eval_point(tab, X[1]);
    const I dx = a.x - b.x, dy = a.y - b.y;
    F = {dx * a.tx + dy * a.ty, dx * b.tx + dy * b.ty};
    return;
  }
  using D = Dual<2, I>;
  const CurvePoint<D> a = eval_point(tab, D::variable(X[0], 0)), b = eval_point(tab, D::variable(X[1], 1));
  const D dx = a.x - b.x, dy = a.y - b.y;
  const D f1 = dx * a.tx + dy * a.ty, f2 = dx * b.tx + dy * b.ty;
  F = {f1.v, f2.v};
  (*J)[0] = {f1.d[0], f1.d[1]};
  (*J)[1] = {f2.d[0], f2.d[1]};
}
template void dc_system<Ivl>(const CurveTable<Ivl>&, const Box<Ivl, 2>&, Box<Ivl, 2>&, IMat<Ivl, 2>*);
template void dc_system<Mp>(const CurveTable<Mp>&, const Box<Mp, 2>&, Box<Mp, 2>&, IMat<Mp, 2>*);

namespace {

enum class Why { keep, equations, side, inside, cone };

template <class I>
Why dc_exclude(SolverContext& ctx, const I& W1, const I& W2) {
  const CurveTable<I>& tab = Tables<I>::curve(ctx);
  const int n = tab.n;
  // Near the diagonal: <C(w2) - C(w1), C_u(wi)> = (w2 - w1) * (a mean of <C_u(xi), C_u(wi)> over the hull).
  const I H = cyclic_hull(W1, W2, n);
  if (width(H) <= 1.0) {
    I hx, hy, t1x, t1y, t2x, t2y;
    eval_tangent(tab, H, hx, hy);
    eval_tangent(tab, W1, t1x, t1y);
    eval_tangent(tab, W2, t2x, t2y);
    if (!has_zero(hx * t1x + hy * t1y) || !has_zero(hx * t2x + hy * t2y)) return Why::cone;
  }
  const CurvePoint<I> p1 = eval_point(tab, W1), p2 = eval_point(tab, W2);
  const I dx = p2.x - p1.x, dy = p2.y - p1.y;
  // Inward normal N = (-ty, tx): the disk must lie on the inner side at both feet.
  if (upper(dy * p1.tx - dx * p1.ty) <= 0) return Why::side;
  if (upper(dx * p2.ty - dy * p2.tx) <= 0) return Why::side;
  if (!has_zero(dx * p1.tx + dy * p1.ty)) return Why::equations;
  if (!has_zero(dx * p2.tx + dy * p2.ty)) return Why::equations;
  // The DC disk has diameter C1C2: q is strictly inside iff <q - C1, q - C2> < 0.
  const double cx = 0.5 * (mid(p1.x) + mid(p2.x)), cy = 0.5 * (mid(p1.y) + mid(p2.y));
  const auto& samples = Tables<I>::samples(ctx);
  for (int idx : nearest_samples(ctx, cx, cy, 3)) {
    const auto& q = samples[static_cast<std::size_t>(idx)];
    const I v = (q[0] - p1.x) * (q[0] - p2.x) + (q[1] - p1.y) * (q[1] - p2.y);
    if (upper(v) < 0) return Why::inside;
  }
  return Why::keep;
}

template <class I>
void log_dc_box(SolverContext& ctx, const I& W1, const I& W2, ExplainOutcome o, const char* reason) {
  const CurveTable<I>& tab = Tables<I>::curve(ctx);
  I x1, y1, x2, y2;
  eval_position(tab, W1, x1, y1);
  eval_position(tab, W2, x2, y2);
  const I cx = (x1 + x2) * I(0.5), cy = (y1 + y2) * I(0.5);
  ExplainRecord r;
  r.stage = "distance-critical search";
  r.outcome = o;
  r.reason = reason;
  r.center = {mid(cx), mid(cy)};
  r.center_halfwidth = 0.5 * std::max(width(cx), width(cy));
  r.radius = 0.5 * std::hypot(mid(x2) - mid(x1), mid(y2) - mid(y1));
  r.feet = {mid(W1), mid(W2)};
  ctx.explain->add(std::move(r), true);
}

const char* dc_why_text(Why w) {
  switch (w) {
    case Why::equations: return "0 not in F: the chord is not perpendicular to both tangents";
    case Why::side: return "disk on the wrong side (outside the curve at a foot)";
    case Why::inside: return "curve point certainly inside the disk (sample point)";
    case Why::cone: return "tangent cone: two close feet cannot be distance-critical";
    case Why::keep: break;
  }
  return "kept";
}

template <class I>
double cap_width(const ExactLimits& limits) {
  return std::is_same_v<I, Ivl> ? limits.dc_double_cap : limits.dc_mpfi_cap;
}

template <class I>
std::vector<Ivl> as_ivl(const Box<I, 2>& b) {
  return {to_ivl(b[0]), to_ivl(b[1])};
}

const char* const degenerate_reason =
    "distance-critical point not isolated at the precision cap (non-isolated roots, e.g. parallel straight or "
    "concentric circular pieces, or two solutions not separable)";

// Returns false when the search of this start box ended in a degenerate box.
template <class I>
bool dc_search(SolverContext& ctx, const Box<I, 2>& start, int start_depth, bool same_span, SearchResult& out,
               long& budget) {
  struct Item {
    Box<I, 2> w;
    int depth;
  };
  std::vector<Item> stack{{start, start_depth}};
  ExactStats& st = ctx.stats;
  const int n = ctx.ex.n;
  while (!stack.empty()) {
    Item it = std::move(stack.back());
    stack.pop_back();
    ++st.boxes;
    if (--budget < 0) return false;
    const I& W1 = it.w[0];
    const I& W2 = it.w[1];
    if (same_span && lower(W1) >= upper(W2)) {
      ++st.excluded_order;
      continue;
    }
    {
      const std::vector<Ivl> b = as_ivl(it.w);
      bool covered = false;
      for (const auto& r : out.roots)
        if (covered_by(b, r, n)) covered = true;
      if (covered) {
        ++st.duplicate_roots;
        continue;
      }
    }
    const Why why = dc_exclude<I>(ctx, W1, W2);
    if (why != Why::keep) {
      if (why == Why::equations) ++st.excluded_equations;
      else if (why == Why::side) ++st.excluded_side;
      else if (why == Why::inside) ++st.excluded_inside;
      else ++st.excluded_tangent_cone;
      if (ctx.explain) log_dc_box<I>(ctx, W1, W2, ExplainOutcome::rejected, dc_why_text(why));
      continue;
    }
    if (it.depth >= 1) {
      Box<I, 2> X;
      for (int i = 0; i < 2; ++i) X[i] = it.w[i] + (it.w[i] - mid_point(it.w[i])) * I(0.1);
      ++st.krawczyk_attempts;
      const auto& tab = Tables<I>::curve(ctx);
      const auto k = krawczyk_step<I, 2>(
          X, [&](const Box<I, 2>& B, Box<I, 2>& F, IMat<I, 2>* J) { dc_system<I>(tab, B, F, J); });
      if (k.status == KStatus::proven) {
        ++st.krawczyk_proofs;
        if (ctx.explain)
          log_dc_box<I>(ctx, W1, W2, ExplainOutcome::certified, "Krawczyk: K(X) inside X, exactly one root");
        add_root(out.roots, make_root(2, std::vector<I>{k.K[0], k.K[1]}, std::vector<I>{X[0], X[1]}), n, st);
        continue;
      }
      if (k.status == KStatus::excluded) {
        ++st.excluded_krawczyk;
        if (ctx.explain) log_dc_box<I>(ctx, W1, W2, ExplainOutcome::rejected, "Krawczyk: K(X) misses X, no root");
        continue;
      }
    }
    if (std::max(width(W1), width(W2)) < cap_width<I>(ctx.limits)) {
      if constexpr (std::is_same_v<I, Ivl>) {
        {
          ++st.mpfi_fallbacks;
          const mpfr_prec_t saved = mp_precision();
          mp_precision() = static_cast<mpfr_prec_t>(ctx.limits.fallback_bits);
          const Box<Mp, 2> b{Mp(W1), Mp(W2)};
          const bool ok = dc_search<Mp>(ctx, b, it.depth, same_span, out, budget);
          mp_precision() = saved;
          if (ok) continue;
          if (budget < 0) return false;
        }
        ++st.degenerate_boxes;
        out.degenerate.push_back({as_ivl(it.w), degenerate_reason});
        if (static_cast<long>(out.degenerate.size()) > ctx.limits.dc_degenerate_boxes) return false;
        continue;
      } else {
        return false;  // the caller records the whole double box as degenerate
      }
    }
    I a1, b1, a2, b2;
    bisect(W1, a1, b1);
    bisect(W2, a2, b2);
    stack.push_back({{a1, a2}, it.depth + 1});
    stack.push_back({{a1, b2}, it.depth + 1});
    stack.push_back({{b1, a2}, it.depth + 1});
    stack.push_back({{b1, b2}, it.depth + 1});
  }
  return true;
}

}  // namespace

SearchResult find_distance_critical(SolverContext& ctx, const std::vector<std::pair<int, int>>& span_pairs) {
  // The whole search under upward rounding (Ivl); its plain doubles only steer (midpoints, widths, log entries).
  const UpwardRounding upward;
  SearchResult out;
  for (const auto& [a, b] : span_pairs) {
    long budget = ctx.limits.dc_boxes_per_pair;
    const Box<Ivl, 2> start{Ivl(a, a + 1), Ivl(b, b + 1)};
    if (!dc_search<Ivl>(ctx, start, 0, a == b, out, budget))
      out.degenerate.push_back({{start[0], start[1]}, degenerate_reason});
  }
  return out;
}

}  // namespace gsm
