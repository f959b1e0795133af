#include "reference/solvers/distance_critical.hpp"

#include "reference/core/explain_log.hpp"

#include <optional>
#include <tuple>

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

// One box of the search: the foot intervals and, once a test needs them, the feet's points and tangents.
template <class I>
struct DcBox {
  Box<I, 2> W;
  const CurveTable<I>& tab;
  SolverContext& ctx;
  std::optional<std::array<CurvePoint<I>, 2>> points;
  const CurvePoint<I>& foot(int i) {
    if (!points) points = std::array<CurvePoint<I>, 2>{eval_point(tab, W[0]), eval_point(tab, W[1])};
    return (*points)[static_cast<std::size_t>(i)];
  }
};

// Near the diagonal: <C(w2) - C(w1), C_u(wi)> = (w2 - w1) * (a mean of <C_u(xi), C_u(wi)> over the hull).
struct TangentCone {
  template <class I>
  Exclusion operator()(DcBox<I>& b) const {
    const I H = cyclic_hull(b.W[0], b.W[1], b.tab.layout);
    if (!(width(H) <= 1.0)) return Exclusion::undecided;
    I hx, hy, t1x, t1y, t2x, t2y;
    eval_tangent(b.tab, H, hx, hy);
    eval_tangent(b.tab, b.W[0], t1x, t1y);
    eval_tangent(b.tab, b.W[1], t2x, t2y);
    const bool excluded = !has_zero(hx * t1x + hy * t1y) || !has_zero(hx * t2x + hy * t2y);
    return excluded ? Exclusion::cone : Exclusion::undecided;
  }
};

// Inward normal N = (-ty, tx): the disk must lie on the inner side at both feet.
struct InnerSide {
  template <class I>
  Exclusion operator()(DcBox<I>& b) const {
    const CurvePoint<I>&p1 = b.foot(0), &p2 = b.foot(1);
    const I dx = p2.x - p1.x, dy = p2.y - p1.y;
    const bool excluded = upper(dy * p1.tx - dx * p1.ty) <= 0 || upper(dx * p2.ty - dy * p2.tx) <= 0;
    return excluded ? Exclusion::side : Exclusion::undecided;
  }
};

// The chord must be perpendicular to both tangents.
struct Perpendicular {
  template <class I>
  Exclusion operator()(DcBox<I>& b) const {
    const CurvePoint<I>&p1 = b.foot(0), &p2 = b.foot(1);
    const I dx = p2.x - p1.x, dy = p2.y - p1.y;
    const bool excluded = !has_zero(dx * p1.tx + dy * p1.ty) || !has_zero(dx * p2.tx + dy * p2.ty);
    return excluded ? Exclusion::equations : Exclusion::undecided;
  }
};

// The DC disk has diameter C1C2: a sample point q is strictly inside iff <q - C1, q - C2> < 0.
struct SampleInside {
  template <class I>
  Exclusion operator()(DcBox<I>& b) const {
    const CurvePoint<I>&p1 = b.foot(0), &p2 = b.foot(1);
    const double cx = 0.5 * (mid(p1.x) + mid(p2.x)), cy = 0.5 * (mid(p1.y) + mid(p2.y));
    const auto& samples = Tables<I>::samples(b.ctx);
    for (int idx : nearest_samples(b.ctx, cx, cy, 3)) {
      const auto& q = samples[static_cast<std::size_t>(idx)];
      const I v = (q[0] - p1.x) * (q[0] - p2.x) + (q[1] - p1.y) * (q[1] - p2.y);
      if (upper(v) < 0) return Exclusion::inside;
    }
    return Exclusion::undecided;
  }
};

const char* const degenerate_reason =
    "distance-critical point not isolated at the precision cap (non-isolated roots, e.g. parallel straight or "
    "concentric circular pieces, or two solutions not separable)";

// The distance-critical search as a problem of the subdivision driver: two feet, the DC system in the feet.
struct DistanceCritical {
  static constexpr int feet = 2, unknowns = 2, krawczyk_depth = 1;
  static constexpr double contraction = 0;
  static constexpr const char* stage = "distance-critical search";
  const char* undecided_reason = degenerate_reason;
  const char* budget_reason = degenerate_reason;
  SolverContext& ctx;
  std::tuple<TangentCone, InnerSide, Perpendicular, SampleInside> tests;

  explicit DistanceCritical(SolverContext& c) : ctx(c) {}

  template <class I>
  using State = DcBox<I>;
  template <class I>
  State<I> state(const Box<I, 2>& W) {
    return {W, Tables<I>::curve(ctx), ctx, std::nullopt};
  }
  template <class I>
  bool krawczyk_ready(const State<I>&) const {
    return true;
  }
  template <class I>
  Box<I, 2> unknowns_box(const State<I>& b) const {
    return b.W;
  }
  template <class I>
  void system(const Box<I, 2>& X, Box<I, 2>& F, IMat<I, 2>* J) {
    dc_system<I>(Tables<I>::curve(ctx), X, F, J);
  }
  template <class I>
  void log(const State<I>& b, ExplainOutcome o, const char* reason) {
    I x1, y1, x2, y2;
    eval_position(b.tab, b.W[0], x1, y1);
    eval_position(b.tab, b.W[1], x2, y2);
    const I cx = (x1 + x2) * I(0.5), cy = (y1 + y2) * I(0.5);
    ExplainRecord r;
    r.stage = stage;
    r.outcome = o;
    r.reason = reason;
    r.center = {mid(cx), mid(cy)};
    r.center_halfwidth = 0.5 * std::max(width(cx), width(cy));
    r.radius = 0.5 * std::hypot(mid(x2) - mid(x1), mid(y2) - mid(y1));
    r.feet = {mid(b.W[0]), mid(b.W[1])};
    ctx.explain->add(std::move(r), true);
  }
  const char* text(Exclusion w) const {
    switch (w) {
      case Exclusion::equations: return "0 not in F: the chord is not perpendicular to both tangents";
      case Exclusion::side: return "disk on the wrong side (outside the curve at a foot)";
      case Exclusion::inside: return "curve point certainly inside the disk (sample point)";
      case Exclusion::cone: return "tangent cone: two close feet cannot be distance-critical";
      default: break;
    }
    return "kept";
  }
};

}  // namespace

SearchResult find_distance_critical(SolverContext& ctx, const std::vector<std::pair<int, int>>& span_pairs) {
  // The whole search under upward rounding (Ivl); its plain doubles only steer (midpoints, widths, log entries).
  const UpwardRounding upward;
  SearchResult out;
  DistanceCritical problem(ctx);
  const ExactLimits& l = ctx.limits;
  const SubdivisionLimits limits{named(l, l.dc_double_cap), named(l, l.dc_mpfi_cap), named(l, l.fallback_bits),
                                 named(l, l.dc_degenerate_boxes)};
  Subdivision<DistanceCritical> driver(problem, limits, ctx.ex.layout, ctx.stats, ctx.explain, out);
  for (const auto& [a, b] : span_pairs) {
    Budget budget = named_budget(l, l.dc_boxes_per_pair);
    const double wa = ctx.ex.layout.w_of_span(a), wb = ctx.ex.layout.w_of_span(b);
    driver.search({Ivl(wa, wa + 1), Ivl(wb, wb + 1)}, 0, {a == b}, budget);
  }
  return out;
}

}  // namespace gsm
