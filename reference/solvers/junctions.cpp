#include "reference/solvers/junctions.hpp"

#include "reference/core/explain_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

namespace gsm {

// The derivatives of a foot's center c(w, r) = C + r N̂ over W, per knot piece (hulled):
//   c_w = (1 - r κ) C_w,  c_r = N̂.
// Written with the factor (1 - r κ) instead of differentiating C + r N̂ term by term: on a nearly circular stretch
// the two terms cancel to O(ε) while each varies by O(width), so the term-by-term enclosure is useless there. κ is
// enclosed by its mean-value form on each piece (κ(m) + κ_s(S) (S - m)), which is O(ε width + width²) wide.
template <class I>
struct CenterDerivatives {
  I cwx, cwy, nx, ny;
};
template <class I>
CenterDerivatives<I> center_derivatives(const CurveTable<I>& tab, const I& W, const I& r) {
  using D = Dual<1, I>;
  bool first = true;
  CenterDerivatives<I> out;
  for_each_piece<I>(W, tab.layout, [&](int j, long, const I& S) {
    const D s = D::variable(S, 0);
    const D tx = horner(tab.du[j][0], s), ty = horner(tab.du[j][1], s);
    const D kappa = curvature(tx, ty, horner(tab.duu[j][0], s), horner(tab.duu[j][1], s));
    const I m = mid_point(S);
    const I kappa_mid = curvature(horner(tab.du[j][0], m), horner(tab.du[j][1], m), horner(tab.duu[j][0], m),
                                  horner(tab.duu[j][1], m));
    I k;  // both enclose κ(S); an empty intersection (only from non-finite values) keeps the natural one
    if (!intersect(kappa.v, kappa_mid + kappa.d[0] * (S - m), k)) k = kappa.v;
    const I factor = I(1.0) - r * k;
    const I len = sqrt(sqr(tx.v) + sqr(ty.v));
    const CenterDerivatives<I> c{factor * horner(tab.pos[j][0], s).d[0], factor * horner(tab.pos[j][1], s).d[0],
                                 -ty.v / len, tx.v / len};
    out = first ? c : CenterDerivatives<I>{hull(out.cwx, c.cwx), hull(out.cwy, c.cwy), hull(out.nx, c.nx),
                                           hull(out.ny, c.ny)};
    first = false;
  });
  return out;
}

template <class I>
void junction_system(const CurveTable<I>& tab, const Box<I, 4>& X, Box<I, 4>& F, IMat<I, 4>* J) {
  I fx[3], fy[3];
  for (int i = 0; i < 3; ++i) {
    const CurvePoint<I> p = eval_point(tab, X[i]);
    const I len = sqrt(sqr(p.tx) + sqr(p.ty));
    fx[i] = p.x - X[3] * p.ty / len;
    fy[i] = p.y + X[3] * p.tx / len;
  }
  F = {fx[0] - fx[1], fy[0] - fy[1], fx[0] - fx[2], fy[0] - fy[2]};
  if (!J) return;
  CenterDerivatives<I> d[3];
  for (int i = 0; i < 3; ++i) d[i] = center_derivatives(tab, X[i], X[3]);
  // Rows: x and y of c_0 - c_1, then of c_0 - c_2; columns w_0, w_1, w_2, r.
  const I zero(0.0);
  for (int pair = 0; pair < 2; ++pair) {
    const CenterDerivatives<I>& o = d[pair + 1];
    (*J)[2 * pair] = {d[0].cwx, pair == 0 ? -o.cwx : zero, pair == 1 ? -o.cwx : zero, d[0].nx - o.nx};
    (*J)[2 * pair + 1] = {d[0].cwy, pair == 0 ? -o.cwy : zero, pair == 1 ? -o.cwy : zero, d[0].ny - o.ny};
  }
}
template void junction_system<Ivl>(const CurveTable<Ivl>&, const Box<Ivl, 4>&, Box<Ivl, 4>&, IMat<Ivl, 4>*);
template void junction_system<Mp>(const CurveTable<Mp>&, const Box<Mp, 4>&, Box<Mp, 4>&, IMat<Mp, 4>*);

namespace {

// Foot data over an interval: point, tangent and unit inward normal.
template <class I>
struct FootBox {
  CurvePoint<I> p;
  I nx, ny;
};
template <class I>
FootBox<I> foot_box(const CurveTable<I>& tab, const I& W) {
  FootBox<I> f;
  f.p = eval_point(tab, W);
  const I len = sqrt(sqr(f.p.tx) + sqr(f.p.ty));
  f.nx = -f.p.ty / len;
  f.ny = f.p.tx / len;
  return f;
}

template <class I>
bool near_pair(const I& a, const I& b, const SpanLayout& layout) {
  return width(cyclic_hull(a, b, layout)) <= 1.0;
}

// Narrows R by the radius of the circle tangent at foot i through foot j (and vice versa); side test.
template <class I>
Exclusion pair_radius(const FootBox<I>& fi, const FootBox<I>& fj, I& R) {
  const I dx = fj.p.x - fi.p.x, dy = fj.p.y - fi.p.y;
  const I si = dx * fi.nx + dy * fi.ny, sj = -(dx * fj.nx + dy * fj.ny);
  if (upper(si) <= 0 || upper(sj) <= 0) return Exclusion::side;
  const I d2 = sqr(dx) + sqr(dy);
  const I two(2.0);
  // At a solution <d, N̂i> = |d|^2 / (2 r) >= |d|^2 / (2 max R) (and the same for foot j): on a nearly straight or
  // parallel stretch the feet lie too close to each other's tangent lines for any disk of an admissible radius.
  if (upper(R) > 0 && std::isfinite(upper(R)) && lower(d2) > 0) {
    const double least = lower(I(lower(d2)) / (two * I(upper(R))));
    if (upper(si) < least || upper(sj) < least) return Exclusion::radius;
  }
  if (lower(si) > 0 && !intersect(R, d2 / (two * si), R)) return Exclusion::radius;
  if (lower(sj) > 0 && !intersect(R, d2 / (two * sj), R)) return Exclusion::radius;
  return Exclusion::undecided;
}

// q strictly inside the disk tangent at foot f (center f + R N̂) for every R in the interval.
template <class I>
bool sample_inside(SolverContext& ctx, const FootBox<I>& f, const I& R) {
  // The disk of the smallest radius lies in all the others (same tangent point and side): try near its center.
  const double cx = mid(f.p.x) + lower(R) * mid(f.nx), cy = mid(f.p.y) + lower(R) * mid(f.ny);
  const auto& samples = Tables<I>::samples(ctx);
  for (int idx : nearest_samples(ctx, cx, cy, 3)) {
    const auto& q = samples[static_cast<std::size_t>(idx)];
    const I ex = q[0] - f.p.x, ey = q[1] - f.p.y;
    const I v = sqr(ex) + sqr(ey) - I(2.0) * R * (ex * f.nx + ey * f.ny);
    if (upper(v) < 0) return true;
  }
  return false;
}

// Radius cap of a maximal disk tangent at foot f: every sample q with <q - f, N̂> > 0 certainly gives
// r <= |q - f|^2 / (2 <q - f, N̂>) (else q would be strictly inside). Returns +inf when q gives nothing.
template <class I>
double cap_from_sample(const FootBox<I>& f, const I& qx, const I& qy) {
  const I ex = qx - f.p.x, ey = qy - f.p.y;
  const I s = ex * f.nx + ey * f.ny;
  if (!(lower(s) > 0)) return INFINITY;
  const double b = upper((sqr(ex) + sqr(ey)) / (I(2.0) * s));
  return std::isfinite(b) ? b : INFINITY;
}

// [lo, hi] as stored positions (the concatenated parameter of the stored spans, see SpanLayout) when it lies within
// one curve's spans without wrapping; false otherwise.
bool stored_range(const SpanLayout& layout, double lo, double hi, double& stored_lo, double& stored_hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !layout.same_curve(lo, hi)) return false;
  const std::size_t c = static_cast<std::size_t>(layout.curve_of(lo));
  stored_lo = layout.stored_position(lo);
  stored_hi = layout.stored_position(hi);
  return stored_lo >= layout.first[c] && stored_hi <= layout.first[c] + layout.count[c];
}

// Upper radius bound for feet in W from the per-cell caps: the largest cap of the cells W meets.
double cell_cap(const SolverContext& ctx, double w_lo, double w_hi) {
  double lo, hi;
  if (ctx.cell_rcap.empty() || !stored_range(ctx.ex.layout, w_lo, w_hi, lo, hi)) return ctx.rmax;
  const int cells = SolverContext::rcap_cells;
  const int total = ctx.ex.n * cells;
  const int a = std::clamp(static_cast<int>(std::floor(lo * cells)), 0, total - 1);
  const int b = std::clamp(static_cast<int>(std::floor(hi * cells)), 0, total - 1);
  if (b - a > 2 * cells) return ctx.rmax;  // wide boxes are few; a scan of their cells would cost more than it saves
  // hi exactly on a cell border belongs to cell b - 1 as well; including cell b is valid either way
  double cap = 0;
  for (int c = a; c <= b && cap < ctx.rmax; ++c) cap = std::max(cap, ctx.cell_rcap[static_cast<std::size_t>(c)]);
  return std::min(ctx.rmax, cap);
}

template <class I>
I as_type(const Ivl& a);
template <>
Ivl as_type<Ivl>(const Ivl& a) {
  return a;
}
template <>
Mp as_type<Mp>(const Ivl& a) {
  return Mp(a);
}

// Narrows R from above by the cell caps of the feet and by the cells' best samples re-evaluated on the box.
template <class I>
bool cap_radius(SolverContext& ctx, const FootBox<I>* f, const I* W, int k, I& R) {
  double cap = upper(R);
  const int cells = SolverContext::rcap_cells, keep = SolverContext::rcap_keep;
  const int total = ctx.ex.n * cells;
  for (int i = 0; i < k; ++i) {
    cap = std::min(cap, cell_cap(ctx, lower(W[i]), upper(W[i])));
    if (ctx.cell_rcap_sample.empty()) continue;
    // The cell of the midpoint, on the midpoint's own curve.
    const SpanLayout& layout = ctx.ex.layout;
    double m, same_m;
    if (!stored_range(layout, mid(W[i]), mid(W[i]), m, same_m)) continue;
    const std::size_t curve = static_cast<std::size_t>(layout.curve_of(mid(W[i])));
    if (!(m < layout.first[curve] + layout.count[curve])) continue;
    const int c = std::clamp(static_cast<int>(std::floor(m * cells)), 0, total - 1);
    for (int t = 0; t < keep; ++t) {
      const int q = ctx.cell_rcap_sample[static_cast<std::size_t>(c * keep + t)];
      if (q < 0) continue;
      const auto& s = ctx.rcap_samples[static_cast<std::size_t>(q)];
      cap = std::min(cap, cap_from_sample(f[i], as_type<I>(s[0]), as_type<I>(s[1])));
    }
  }
  if (cap < lower(R)) return false;
  if (cap < upper(R)) R = I(lower(R), cap);
  return true;
}

// The rcap samples bucketed on a uniform grid by their enclosures' midpoints, so each cell's cap looks only at
// samples that can beat its current best: cap_from_sample(f, q) >= |q0 - f0| / 2 for the true points f0 in the
// cell's foot box and q0 in the sample's enclosure (ρ = |d|^2 / (2 <d, N̂>) >= |d| / 2), so a sample farther from
// the foot than twice the third-best cap so far cannot enter the best three. Scanning every sample per cell made
// the caps O(n^2) in the number of spans (most of the time on 300-span slice curves).
struct SampleBuckets {
  double lo[2] = {0, 0}, size = 1, max_radius = 0;
  int cols = 1, rows = 1;
  std::vector<int> start;  // bucket b holds order[start[b] .. start[b + 1])
  std::vector<int> order;
  std::vector<std::array<double, 3>> centre;  // per sample: midpoint x, y and half-diagonal of its enclosure
  int clamp_col(double x) const { return std::clamp(static_cast<int>(std::floor((x - lo[0]) / size)), 0, cols - 1); }
  int clamp_row(double y) const { return std::clamp(static_cast<int>(std::floor((y - lo[1]) / size)), 0, rows - 1); }
};

SampleBuckets bucket_samples(const std::vector<std::array<Ivl, 2>>& samples) {
  SampleBuckets b;
  const int count = static_cast<int>(samples.size());
  double hi[2] = {-INFINITY, -INFINITY};
  b.lo[0] = b.lo[1] = INFINITY;
  for (const auto& q : samples) {
    const double x = mid(q[0]), y = mid(q[1]);
    // Rounded up generously: the bound only decides which samples to evaluate, and must not undercut.
    const double radius = 0.5 * std::hypot(width(q[0]), width(q[1])) * (1 + 1e-9) + 1e-300;
    b.centre.push_back({x, y, radius});
    b.max_radius = std::max(b.max_radius, radius);
    b.lo[0] = std::min(b.lo[0], x), b.lo[1] = std::min(b.lo[1], y);
    hi[0] = std::max(hi[0], x), hi[1] = std::max(hi[1], y);
  }
  const double extent = std::max(hi[0] - b.lo[0], hi[1] - b.lo[1]);
  if (!(extent > 0) || !std::isfinite(extent) || count < 16) {
    // One bucket: every sample evaluated, as in a plain scan.
    b.size = INFINITY;
    b.lo[0] = b.lo[1] = 0;
  } else {
    const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(count / 4.0))));
    b.size = extent / side;
    b.cols = std::max(1, static_cast<int>(std::ceil((hi[0] - b.lo[0]) / b.size)) + 1);
    b.rows = std::max(1, static_cast<int>(std::ceil((hi[1] - b.lo[1]) / b.size)) + 1);
  }
  std::vector<int> bucket_of(static_cast<std::size_t>(count));
  b.start.assign(static_cast<std::size_t>(b.cols * b.rows + 1), 0);
  for (int q = 0; q < count; ++q) {
    const auto& c = b.centre[static_cast<std::size_t>(q)];
    const bool placed = std::isfinite(b.size) && std::isfinite(c[0]) && std::isfinite(c[1]);
    const int k = placed ? b.clamp_row(c[1]) * b.cols + b.clamp_col(c[0]) : 0;
    bucket_of[static_cast<std::size_t>(q)] = k;
    ++b.start[static_cast<std::size_t>(k + 1)];
  }
  for (std::size_t k = 1; k < b.start.size(); ++k) b.start[k] += b.start[k - 1];
  b.order.assign(static_cast<std::size_t>(count), 0);
  std::vector<int> fill(b.start.begin(), b.start.end() - 1);
  for (int q = 0; q < count; ++q) b.order[static_cast<std::size_t>(fill[bucket_of[q]]++)] = q;
  return b;
}

void compute_cell_caps(SolverContext& ctx) {
  const int cells = SolverContext::rcap_cells, keep = SolverContext::rcap_keep;
  const int per = SolverContext::rcap_samples_per_span;
  const int total = ctx.ex.n * cells;
  ctx.rcap_samples.clear();
  for (int j = 0; j < ctx.ex.n; ++j)
    for (int m = 0; m < per; ++m) {
      // An enclosure of the curve point at the exact double parameter w_j + m / per.
      // (index j * per + m; a non-finite enclosure never certifies anything: its comparisons fail)
      Ivl x, y;
      eval_position(ctx.ivl, Ivl(ctx.ex.layout.w_of_span(j) + static_cast<double>(m) / per), x, y);
      ctx.rcap_samples.push_back({x, y});
    }
  const SampleBuckets buckets = bucket_samples(ctx.rcap_samples);
  ctx.cell_rcap.assign(static_cast<std::size_t>(total), ctx.rmax);
  ctx.cell_rcap_sample.assign(static_cast<std::size_t>(total * keep), -1);
  std::vector<std::pair<double, int>> best;
  for (int c = 0; c < total; ++c) {
    const double w_span = ctx.ex.layout.w_of_span(c / cells);
    const Ivl W(w_span + static_cast<double>(c % cells) / cells, w_span + static_cast<double>(c % cells + 1) / cells);
    const FootBox<Ivl> f = foot_box(ctx.ivl, W);
    best.clear();
    // The three least caps so far; a sample whose lower bound exceeds the third cannot change the selection.
    double least[3] = {ctx.rmax, ctx.rmax, ctx.rmax};
    const double fx = mid(f.p.x), fy = mid(f.p.y);
    const double foot_radius = 0.5 * std::hypot(width(f.p.x), width(f.p.y)) * (1 + 1e-9);
    const bool usable = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(foot_radius);
    auto lower_bound = [&](double distance, double radius) {
      return 0.5 * (distance * (1 - 1e-9) - foot_radius - radius);
    };
    auto visit = [&](int bucket) {
      const auto first = static_cast<std::size_t>(bucket);
      for (int k = buckets.start[first]; k < buckets.start[first + 1]; ++k) {
        const int q = buckets.order[static_cast<std::size_t>(k)];
        const auto& qc = buckets.centre[static_cast<std::size_t>(q)];
        if (usable && lower_bound(std::hypot(qc[0] - fx, qc[1] - fy), qc[2]) > least[2]) continue;
        const double b = cap_from_sample(f, ctx.rcap_samples[static_cast<std::size_t>(q)][0],
                                         ctx.rcap_samples[static_cast<std::size_t>(q)][1]);
        if (!(b < ctx.rmax)) continue;
        best.push_back({b, q});
        if (b < least[2]) {
          least[2] = b;
          if (least[2] < least[1]) std::swap(least[1], least[2]);
          if (least[1] < least[0]) std::swap(least[0], least[1]);
        }
      }
    };
    if (!usable || !std::isfinite(buckets.size)) {
      for (int bucket = 0; bucket < buckets.cols * buckets.rows; ++bucket) visit(bucket);
    } else {
      // Rings of buckets around the foot's: every sample of ring r is at least (r - 1) * size from the foot.
      const int c0 = buckets.clamp_col(fx), r0 = buckets.clamp_row(fy);
      const int rings = std::max(buckets.cols, buckets.rows);
      for (int ring = 0; ring <= rings; ++ring) {
        if (ring > 0 && lower_bound((ring - 1) * buckets.size, buckets.max_radius) > least[2]) break;
        for (int row = r0 - ring; row <= r0 + ring; ++row) {
          if (row < 0 || row >= buckets.rows) continue;
          const bool edge_row = row == r0 - ring || row == r0 + ring;
          for (int col = c0 - ring; col <= c0 + ring; col += edge_row ? 1 : 2 * std::max(ring, 1)) {
            if (col >= 0 && col < buckets.cols) visit(row * buckets.cols + col);
            if (ring == 0) break;
          }
        }
      }
    }
    const std::size_t kk = std::min<std::size_t>(best.size(), keep);
    std::partial_sort(best.begin(), best.begin() + static_cast<long>(kk), best.end());
    for (std::size_t t = 0; t < kk; ++t) ctx.cell_rcap_sample[static_cast<std::size_t>(c * keep) + t] = best[t].second;
    if (kk > 0) ctx.cell_rcap[static_cast<std::size_t>(c)] = best[0].first;
  }
}

// A maximal disk of radius r tangent at a foot needs r κ(foot) <= 1 there (a foot where the curve turns more tightly
// than the disk would put nearby curve points strictly inside). True when that fails for every r in R.
template <class I>
bool too_curved(const CurveTable<I>& tab, const I& W, const I& R) {
  if (!(lower(R) > 0)) return false;
  return lower(I(lower(R)) * curvature(eval_point2(tab, W))) > 1.0;
}

// Three close feet (a short, possibly wiggly stretch): a curve point strictly inside the smallest candidate disk
// tangent at one of the feet excludes the box; tries the dense samples of the stretch spanned by the feet.
template <class I>
bool stretch_inside(SolverContext& ctx, const Box<I, 3>& W, const FootBox<I>* f, const I& R) {
  const SpanLayout& layout = ctx.ex.layout;
  const int per = SolverContext::rcap_samples_per_span;
  if (ctx.rcap_samples.empty() || !(lower(R) > 0)) return false;
  const I H = cyclic_hull(cyclic_hull(W[0], W[1], layout), W[2], layout);
  if (!(width(H) <= 3.0)) return false;
  // The samples of H's curve, k counted from its first span's start (rcap_samples hold per samples per span).
  const std::size_t curve = static_cast<std::size_t>(layout.curve_of(mid(H)));
  const long origin = layout.offset[curve] * per, first = static_cast<long>(layout.first[curve]) * per;
  const long k0 = static_cast<long>(std::floor(lower(H) * per)) - 1 - origin;
  const long k1 = static_cast<long>(std::ceil(upper(H) * per)) + 1 - origin;
  const long stride = std::max<long>(1, (k1 - k0) / 24);
  const long total = static_cast<long>(layout.count[curve]) * per;
  for (long k = k0; k <= k1; k += stride) {
    const auto& q = ctx.rcap_samples[static_cast<std::size_t>(first + ((k % total) + total) % total)];
    const I qx = as_type<I>(q[0]), qy = as_type<I>(q[1]);
    for (int i = 0; i < 3; ++i) {
      const I ex = qx - f[i].p.x, ey = qy - f[i].p.y;
      const I v = sqr(ex) + sqr(ey) - I(2.0) * R * (ex * f[i].nx + ey * f[i].ny);
      if (upper(v) < 0) return true;
    }
  }
  return false;
}

// Near the diagonal: f(wj) - f(wi) = integral of df/dw, df/du = C_u + r N̂_u; 0 must be in its enclosure.
template <class I>
bool divided_difference_excludes(const CurveTable<I>& tab, const I& Wa, const I& Wb, const I& R) {
  const I H = cyclic_hull(Wa, Wb, tab.layout);
  const CurvePoint2<I> q = eval_point2(tab, H);
  const I sp2 = sqr(q.tx) + sqr(q.ty);
  const I len = sqrt(sp2);
  const I dot = q.tx * q.ax + q.ty * q.ay;
  const I len3 = sp2 * len;
  // N̂ = (-ty, tx) / |T|;  N̂_u = (-ay, ax) / |T| - (-ty, tx) <T, A> / |T|^3
  const I nux = -q.ay / len + q.ty * dot / len3;
  const I nuy = q.ax / len - q.tx * dot / len3;
  return !has_zero(q.tx + R * nux) || !has_zero(q.ty + R * nuy);
}

// Two feet wi != wj in H with f(wi) = f(wj), f = C + r N̂: for a fixed direction e, g = <f, e> has equal values,
// so 0 = g_u(ξ) = |C_u| (1 - r κ(ξ)) <T̂(ξ), e> for some ξ in H (N̂_u = -κ |C_u| T̂). When <T̂, e> > 0 on H this
// forces r = 1 / κ(ξ): R narrows to 1 / κ(H). Returns false when R becomes empty.
template <class I>
bool osculating_radius(const CurveTable<I>& tab, const I& H, I& R) {
  const CurvePoint2<I> q = eval_point2(tab, H);
  const double ex = mid(q.tx), ey = mid(q.ty);
  if (!(lower(q.tx * I(ex) + q.ty * I(ey)) > 0)) return true;  // tangent turns too much: no information
  const I kappa = curvature(q);
  if (upper(kappa) <= 0) return false;  // r κ(ξ) = 1 needs κ > 0
  if (lower(kappa) <= 0) {
    // Only κ(ξ) <= max κ is known: r >= 1 / max κ.
    const double rmin = lower(I(1.0) / I(upper(kappa)));
    if (rmin > upper(R)) return false;
    return intersect(R, I(rmin, upper(R)), R);
  }
  return intersect(R, I(1.0) / kappa, R);
}

constexpr double vertex_test_spans = 4.0;

// Feet w_a < w_b of one maximal disk on a stretch H where the tangent turns by less than π (<C_w, e> > 0 for a fixed
// e): g = <C + r N̂, e> is equal at both, and g_w = (1 - r κ) <C_w, e>, so 1 - r κ < 0 somewhere between them (1 - r κ
// cannot vanish on an interval: no polynomial arc is circular), while r κ <= 1 at each foot (maximality). So κ rises
// above its values at the feet and falls again: H holds a curvature maximum between every two consecutive feet.
// True when H certainly holds fewer than feet - 1 separate maxima, so no maximal disk has that many feet in H.
template <class I>
bool too_few_vertices(const CurveTable<I>& tab, const I& H, int feet) {
  if (!(width(H) <= vertex_test_spans)) return false;  // longer stretches rarely turn by less than π
  I tx, ty;
  eval_tangent(tab, H, tx, ty);
  const double ex = mid(tx), ey = mid(ty);
  if (!(lower(tx * I(ex) + ty * I(ey)) > 0)) return false;
  SlopeSigns signs;
  return kappa_slope_signs(tab, H, false, signs) && !has_maxima(signs, feet - 1);
}

// Centered forms of the two radii of a foot pair: ρ_ij = |d|^2 / (2 <d, N̂_i>) (the circle tangent at foot i
// through foot j) and ρ_ji, both equal to r at a solution. g(m) + ∇g(box) (W - m) encloses g over the box (mean
// value theorem; ρ is continuous and piecewise C1 in w where <d, N̂> stays away from 0). Narrows R and returns
// false when ρ_ij - ρ_ji cannot vanish or R becomes empty.
template <class D>
struct PairRadii {
  D rij, rji;
};
template <class D>
bool radii_of(const CurvePoint<D>& a, const CurvePoint<D>& b, PairRadii<D>& out) {
  using I = std::decay_t<decltype(value(a.x))>;
  const D dx = b.x - a.x, dy = b.y - a.y;
  const D si = dy * a.tx - dx * a.ty, sj = dx * b.ty - dy * b.tx;  // <d, N_i> |T_i|, -<d, N_j> |T_j|
  if (!(lower(value(si)) > 0) || !(lower(value(sj)) > 0)) return false;
  const D d2 = sqr(dx) + sqr(dy);
  const D li = sqrt(sqr(a.tx) + sqr(a.ty)), lj = sqrt(sqr(b.tx) + sqr(b.ty));
  out.rij = d2 * li / (si * I(2.0));
  out.rji = d2 * lj / (sj * I(2.0));
  return true;
}
template <int N, class I>
I centered(const Dual<N, I>& over_box, const I& at_mid, const std::array<I, N>& W, const std::array<I, N>& m) {
  I acc = at_mid;
  for (int k = 0; k < N; ++k) acc = acc + over_box.d[k] * (W[k] - m[k]);
  I out;
  if (!intersect(acc, over_box.v, out)) return acc;  // cannot happen for true enclosures; keep the valid one
  return out;
}
// feet_box: the feet evaluated as dual variables over the box; feet_mid: at the midpoints (plain values as duals).
template <int N, class I>
Exclusion centered_pair(const CurvePoint<Dual<N, I>>& ai, const CurvePoint<Dual<N, I>>& aj,
                  const CurvePoint<Dual<N, I>>& mi, const CurvePoint<Dual<N, I>>& mj, const std::array<I, N>& W,
                  const std::array<I, N>& m, I& R) {
  PairRadii<Dual<N, I>> box, mid;
  if (!radii_of(ai, aj, box) || !radii_of(mi, mj, mid)) return Exclusion::undecided;
  const I rij = centered<N, I>(box.rij, mid.rij.v, W, m), rji = centered<N, I>(box.rji, mid.rji.v, W, m);
  const Dual<N, I> g = box.rij - box.rji;
  const I gc = centered<N, I>(g, mid.rij.v - mid.rji.v, W, m);
  if (!has_zero(gc)) return Exclusion::radius;
  if (!intersect(R, rij, R) || !intersect(R, rji, R)) return Exclusion::radius;
  return Exclusion::undecided;
}
// Second-order Taylor numbers: value, gradient and Hessian over N variables, every part an interval enclosure.
// Evaluated over a box they enclose the Hessian of the expression there (hulled over knot pieces, like Dual).
// The Taylor models' sqr, sqrt, hull, value and with_value below would hide the interval types' own (found by ADL
// only for Mp, which lives in gsm; Ivl is CGAL's).
using gsm::hull;
using gsm::sqr;
using gsm::sqrt;
using gsm::value;
using gsm::with_value;

template <int N, class I>
struct Taylor2 {
  I v;
  std::array<I, N> g;
  std::array<I, N * N> h;  // symmetric, h[k * N + l]
  Taylor2() : v(0.0) { clear(); }
  Taylor2(const I& c) : v(c) { clear(); }  // NOLINT: a constant
  Taylor2(double c) : v(c) { clear(); }    // NOLINT
  static Taylor2 variable(const I& value, int k) {
    Taylor2 r(value);
    r.g[static_cast<std::size_t>(k)] = I(1.0);
    return r;
  }

 private:
  void clear() {
    g.fill(I(0.0));
    h.fill(I(0.0));
  }
};
template <int N, class I>
Taylor2<N, I> operator+(const Taylor2<N, I>& a, const Taylor2<N, I>& b) {
  Taylor2<N, I> r;
  r.v = a.v + b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] + b.g[k];
  for (int k = 0; k < N * N; ++k) r.h[k] = a.h[k] + b.h[k];
  return r;
}
template <int N, class I>
Taylor2<N, I> operator-(const Taylor2<N, I>& a, const Taylor2<N, I>& b) {
  Taylor2<N, I> r;
  r.v = a.v - b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] - b.g[k];
  for (int k = 0; k < N * N; ++k) r.h[k] = a.h[k] - b.h[k];
  return r;
}
template <int N, class I>
Taylor2<N, I> operator-(const Taylor2<N, I>& a) {
  return Taylor2<N, I>(0.0) - a;
}
template <int N, class I>
Taylor2<N, I> operator+(const Taylor2<N, I>& a, const I& c) {
  Taylor2<N, I> r = a;
  r.v = a.v + c;
  return r;
}
template <int N, class I>
Taylor2<N, I> operator*(const Taylor2<N, I>& a, const I& c) {
  Taylor2<N, I> r;
  r.v = a.v * c;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] * c;
  for (int k = 0; k < N * N; ++k) r.h[k] = a.h[k] * c;
  return r;
}
template <int N, class I>
Taylor2<N, I> operator*(const Taylor2<N, I>& a, const Taylor2<N, I>& b) {
  Taylor2<N, I> r;
  r.v = a.v * b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] * b.v + a.v * b.g[k];
  for (int k = 0; k < N; ++k)
    for (int l = k; l < N; ++l) {
      r.h[k * N + l] = a.h[k * N + l] * b.v + a.g[k] * b.g[l] + a.g[l] * b.g[k] + a.v * b.h[k * N + l];
      r.h[l * N + k] = r.h[k * N + l];
    }
  return r;
}
// f(a) from enclosures of f, f' and f'' at a's value: (f o a)'' = f'(a) a'' + f''(a) a' a'^T.
template <int N, class I>
Taylor2<N, I> compose(const Taylor2<N, I>& a, const I& f0, const I& f1, const I& f2) {
  Taylor2<N, I> r;
  r.v = f0;
  for (int k = 0; k < N; ++k) r.g[k] = f1 * a.g[k];
  for (int k = 0; k < N; ++k)
    for (int l = k; l < N; ++l) {
      r.h[k * N + l] = f1 * a.h[k * N + l] + f2 * a.g[k] * a.g[l];
      r.h[l * N + k] = r.h[k * N + l];
    }
  return r;
}
template <int N, class I>
Taylor2<N, I> operator/(const Taylor2<N, I>& a, const Taylor2<N, I>& b) {
  const I inv = I(1.0) / b.v;
  return a * compose(b, inv, -sqr(inv), I(2.0) * sqr(inv) * inv);
}
template <int N, class I>
Taylor2<N, I> sqr(const Taylor2<N, I>& a) {
  return compose(a, sqr(a.v), I(2.0) * a.v, I(2.0));
}
template <int N, class I>
Taylor2<N, I> sqrt(const Taylor2<N, I>& a) {
  const I root = sqrt(a.v), d1 = I(1.0) / (I(2.0) * root);
  return compose(a, root, d1, -d1 / (I(2.0) * a.v));
}
template <int N, class I>
Taylor2<N, I> hull(const Taylor2<N, I>& a, const Taylor2<N, I>& b) {
  Taylor2<N, I> r;
  r.v = hull(a.v, b.v);
  for (int k = 0; k < N; ++k) r.g[k] = hull(a.g[k], b.g[k]);
  for (int k = 0; k < N * N; ++k) r.h[k] = hull(a.h[k], b.h[k]);
  return r;
}
template <int N, class I>
const I& value(const Taylor2<N, I>& a) {
  return a.v;
}
template <int N, class I>
Taylor2<N, I> with_value(const Taylor2<N, I>& a, const I& v) {
  Taylor2<N, I> r = a;
  r.v = v;
  return r;
}
// A one-variable Taylor number as variable k of two.
template <class I>
Taylor2<2, I> as_variable(const Taylor2<1, I>& a, int k) {
  Taylor2<2, I> r(a.v);
  r.g[static_cast<std::size_t>(k)] = a.g[0];
  r.h[static_cast<std::size_t>(k * 3)] = a.h[0];
  return r;
}
template <class I>
Dual<2, I> as_variable(const Dual<1, I>& a, int k) {
  Dual<2, I> r(a.v);
  r.d[static_cast<std::size_t>(k)] = a.d[0];
  return r;
}
template <class T>
auto as_variable(const CurvePoint<T>& p, int k) -> CurvePoint<decltype(as_variable(p.x, k))> {
  return {as_variable(p.x, k), as_variable(p.y, k), as_variable(p.tx, k), as_variable(p.ty, k)};
}

// f(m) + ∇f(m) d + ½ d^T H d for d = W - m in the box (H the Hessian enclosure over the box, from `over`).
template <class I>
I taylor_form(const Taylor2<2, I>& over, const Dual<2, I>& at_mid, const I& di, const I& dj) {
  const I quadratic = I(0.5) * (over.h[0] * sqr(di) + over.h[3] * sqr(dj)) + over.h[1] * di * dj;
  return at_mid.v + at_mid.d[0] * di + at_mid.d[1] * dj + quadratic;
}

// Second-order Taylor forms of the pair radii ρ_ij, ρ_ji and of g = ρ_ij - ρ_ji over a pair of foot intervals. On a
// nearly circular stretch the radii nearly agree everywhere and barely vary, but the interval gradient of the
// first-order forms is as wide as the box times the O(1) second derivatives of terms that cancel, so those forms
// exclude only boxes of width O(sqrt(|g|)); here only the third derivatives widen H, and boxes of width
// O(|g|^(1/3)) go. Taylor's theorem with integral remainder needs the radii C1 with bounded second derivatives:
// true for degree >= 3, where C and C_u are C1 across knots (the caller checks). fi, fj: the feet over their
// intervals; mi, mj: at the midpoints (value and gradient). False when a foot may lie behind the other's tangent
// line in the box.
template <class I>
bool second_order_forms(const CurvePoint<Taylor2<1, I>>& fi, const CurvePoint<Taylor2<1, I>>& fj,
                        const CurvePoint<Dual<1, I>>& mi, const CurvePoint<Dual<1, I>>& mj, const I& Wi, const I& Wj,
                        PairRadiiForms<I>& out) {
  PairRadii<Taylor2<2, I>> box;
  PairRadii<Dual<2, I>> mid;
  if (!radii_of(as_variable(fi, 0), as_variable(fj, 1), box) || !radii_of(as_variable(mi, 0), as_variable(mj, 1), mid))
    return false;
  const I di = Wi - mid_point(Wi), dj = Wj - mid_point(Wj);
  out.difference = taylor_form(box.rij - box.rji, mid.rij - mid.rji, di, dj);
  out.rij = taylor_form(box.rij, mid.rij, di, dj);
  out.rji = taylor_form(box.rji, mid.rji, di, dj);
  return true;
}
// Narrows R by the second-order forms; false when ρ_ij - ρ_ji cannot vanish or R becomes empty.
template <class I>
bool second_order_pair(const CurvePoint<Taylor2<1, I>>& fi, const CurvePoint<Taylor2<1, I>>& fj,
                       const CurvePoint<Dual<1, I>>& mi, const CurvePoint<Dual<1, I>>& mj, const I& Wi, const I& Wj,
                       I& R) {
  PairRadiiForms<I> forms;
  if (!second_order_forms(fi, fj, mi, mj, Wi, Wj, forms)) return true;
  if (!has_zero(forms.difference)) return false;
  return intersect(R, forms.rij, R) && intersect(R, forms.rji, R);
}

template <int N, class I>
CurvePoint<Dual<N, I>> const_point(const CurvePoint<I>& p) {
  return {Dual<N, I>(p.x), Dual<N, I>(p.y), Dual<N, I>(p.tx), Dual<N, I>(p.ty)};
}

// ------------------------------------------------------------------------- pair pre-pass
template <class I>
Exclusion pair_exclude(SolverContext& ctx, const I& W1, const I& W2) {
  const CurveTable<I>& tab = Tables<I>::curve(ctx);
  const FootBox<I> f1 = foot_box(tab, W1), f2 = foot_box(tab, W2);
  I R(0.0, ctx.rmax);
  {
    const FootBox<I> ff[2] = {f1, f2};
    const I WW[2] = {W1, W2};
    if (!cap_radius<I>(ctx, ff, WW, 2, R)) return Exclusion::inside;
  }
  const Exclusion w = pair_radius(f1, f2, R);
  if (w != Exclusion::undecided) return w;
  const I H = cyclic_hull(W1, W2, tab.layout);
  if (near_pair(W1, W2, tab.layout) && !osculating_radius(tab, H, R)) return Exclusion::radius;
  if (too_few_vertices(tab, H, 2)) return Exclusion::vertex;
  {
    using D = Dual<2, I>;
    const std::array<I, 2> W{W1, W2}, m{mid_point(W1), mid_point(W2)};
    const auto a = eval_point(tab, D::variable(W1, 0)), b = eval_point(tab, D::variable(W2, 1));
    const auto ma = const_point<2, I>(eval_point(tab, m[0])), mb = const_point<2, I>(eval_point(tab, m[1]));
    const Exclusion c = centered_pair<2, I>(a, b, ma, mb, W, m, R);
    if (c != Exclusion::undecided) return c;
  }
  if (sample_inside(ctx, f1, R) || sample_inside(ctx, f2, R)) return Exclusion::inside;
  if (too_curved<I>(tab, W1, R) || too_curved<I>(tab, W2, R)) return Exclusion::inside;
  return Exclusion::undecided;
}

const char* why_text(Exclusion w) {
  switch (w) {
    case Exclusion::equations: return "0 not in F: the centers seen from two feet cannot coincide";
    case Exclusion::side: return "disk on the wrong side (a foot lies behind the other foot's tangent line)";
    case Exclusion::inside: return "curve point certainly inside the disk (sample point)";
    case Exclusion::radius: return "radii seen from the feet cannot agree (pair radii, osculating radius)";
    case Exclusion::cone: return "tangent cone: two close feet admit no common disk";
    case Exclusion::monotone: return "feet on a stretch of monotone curvature (Tait–Kneser: nested osculating circles)";
    case Exclusion::vertex:
      return "feet on a stretch turning by less than pi without a curvature maximum between every two of them";
    case Exclusion::undecided: break;
  }
  return "kept";
}

// ------------------------------------------------------------------------- triple search
// One box of the search: the three foot intervals, the feet over them, and the radius interval R the tests narrow
// (every test below is valid for any box; the divided-difference ones only help near the diagonal).
template <class I>
struct TripleBox {
  Box<I, 3> W;
  const CurveTable<I>& tab;
  SolverContext& ctx;
  FootBox<I> f[3];
  I R;
  TripleBox(const Box<I, 3>& w, const CurveTable<I>& t, SolverContext& c) : W(w), tab(t), ctx(c), R(0.0, c.rmax) {
    for (int i = 0; i < 3; ++i) f[i] = foot_box(tab, W[i]);
  }
  bool near(int i, int j) const { return near_pair(W[i], W[j], tab.layout); }
};

// The per-cell radius caps and their best samples bound R from above.
struct RadiusCaps {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    const I WW[3] = {b.W[0], b.W[1], b.W[2]};
    return cap_radius<I>(b.ctx, b.f, WW, 3, b.R) ? Exclusion::undecided : Exclusion::inside;
  }
};

// Per foot pair: the side test, the radii of the circles tangent at one foot through the other, and near the
// diagonal the osculating radius.
struct PairRadiiTest {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const Exclusion w = pair_radius(b.f[i], b.f[j], b.R);
        if (w != Exclusion::undecided) return w;
        if (b.near(i, j) && !osculating_radius(b.tab, cyclic_hull(b.W[i], b.W[j], b.tab.layout), b.R))
          return Exclusion::radius;
      }
    return Exclusion::undecided;
  }
};

// Per foot pair: near the diagonal the divided difference and monotone curvature, then the curvature maxima the
// stretch between the feet needs, and the centers seen from the two feet.
struct PairContacts {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    const SpanLayout& layout = b.tab.layout;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const I H = cyclic_hull(b.W[i], b.W[j], layout);
        if (b.near(i, j)) {
          if (divided_difference_excludes(b.tab, b.W[i], b.W[j], b.R)) return Exclusion::cone;
          // No maximal disk touches a stretch of strictly monotone curvature (κ > 0) twice (Tait–Kneser: the
          // osculating circles there are nested, the disk lies in the smaller one and would have to reach the larger).
          if (kappa_sign_changes(b.tab, H) == 0) return Exclusion::monotone;
        }
        if (too_few_vertices(b.tab, H, 2)) return Exclusion::vertex;
        const FootBox<I>&fi = b.f[i], &fj = b.f[j];
        const I ex = fi.p.x + b.R * fi.nx - fj.p.x - b.R * fj.nx;
        const I ey = fi.p.y + b.R * fi.ny - fj.p.y - b.R * fj.ny;
        if (!has_zero(ex) || !has_zero(ey)) return Exclusion::equations;
      }
    return Exclusion::undecided;
  }
};

// Centered forms of the pair radii (much tighter than the natural extension on small boxes): first order for
// degree 2, second order from degree 3 on (measured: adding the first-order ones there excluded no further box on
// the near-circle fixture and cost 40 % of the time).
struct CenteredPairRadii {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    const Box<I, 3>& W = b.W;
    if (b.tab.p < 3) {
      using D = Dual<3, I>;
      const std::array<I, 3> m{mid_point(W[0]), mid_point(W[1]), mid_point(W[2])};
      CurvePoint<D> a[3], mp[3];
      for (int i = 0; i < 3; ++i) {
        a[i] = eval_point(b.tab, D::variable(W[i], i));
        mp[i] = const_point<3, I>(eval_point(b.tab, m[i]));
      }
      for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
          if (b.near(i, j) && has_zero(W[i] - W[j])) continue;
          const Exclusion c = centered_pair<3, I>(a[i], a[j], mp[i], mp[j], W, m, b.R);
          if (c != Exclusion::undecided) return c;
        }
      return Exclusion::undecided;
    }
    using T = Taylor2<1, I>;
    using D = Dual<1, I>;
    CurvePoint<T> over[3];
    CurvePoint<D> at_mid[3];
    for (int i = 0; i < 3; ++i) {
      over[i] = eval_point(b.tab, T::variable(W[i], 0));
      at_mid[i] = eval_point(b.tab, D::variable(mid_point(W[i]), 0));
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        if (b.near(i, j) && has_zero(W[i] - W[j])) continue;
        if (!second_order_pair(over[i], over[j], at_mid[i], at_mid[j], W[i], W[j], b.R)) return Exclusion::radius;
      }
    return Exclusion::undecided;
  }
};

// All three feet on a stretch with at most one curvature extremum: two of them share a monotone side; and the
// curvature maxima three feet need.
struct TripleCurvature {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    const SpanLayout& layout = b.tab.layout;
    const I H = cyclic_hull(cyclic_hull(b.W[0], b.W[1], layout), b.W[2], layout);
    if (b.near(0, 1) && b.near(1, 2) && b.near(0, 2) && width(H) <= 1.5 && kappa_sign_changes(b.tab, H) >= 0)
      return Exclusion::monotone;
    return too_few_vertices(b.tab, H, 3) ? Exclusion::vertex : Exclusion::undecided;
  }
};

// A curve point certainly inside every candidate disk: sample points near the disk, dense samples of a short
// stretch spanned by the feet, or a foot where the curve turns more tightly than the disk.
struct InsideDisk {
  template <class I>
  Exclusion operator()(TripleBox<I>& b) const {
    for (int i = 0; i < 3; ++i)
      if (sample_inside(b.ctx, b.f[i], b.R)) return Exclusion::inside;
    if (stretch_inside<I>(b.ctx, b.W, b.f, b.R)) return Exclusion::inside;
    for (int i = 0; i < 3; ++i)
      if (too_curved<I>(b.tab, b.W[i], b.R)) return Exclusion::inside;
    return Exclusion::undecided;
  }
};

const char* const degenerate_reason =
    "junction not isolated at the precision cap (a fourth contact point, non-isolated roots or two solutions not "
    "separable)";

// The work of the whole junction search: each box examined counts once for itself and once for every junction root
// known then (the driver compares each undecided box with all of them). A nearly circular stretch beside a thin spike
// (fixtures/bad-curves/near-circle-thin-spike-junctions-undecided.curve.json) certifies hundreds of non-maximal
// roots, so its boxes grow dearer as the search goes: 4.9 million boxes and 630 roots after 160 s, far from done.
// Measured on the corpus (fixtures/curves, fixtures/slice-curves, 45 MPEG-7 fits), the most any curve needs is
// 2.9 million (butterfly-1); the search gives up after over ten times that, in seconds, and reports every span
// triple it has not finished undecided.
constexpr long work_budget = 1L << 25;
constexpr const char* work_budget_name = "junction search work budget";
const std::string work_budget_spent = "junction search work budget spent (" + std::to_string(work_budget) +
                                      " box tests, a box counting 1 + the junction roots then known)";

// Where the work budget left junctions undecided: the first span triple not finished and how many followed it.
std::string work_budget_reason(const std::vector<Ivl>& first, std::size_t later) {
  char where[160];
  std::snprintf(where, sizeof where, "w in [%.9g, %.9g] x [%.9g, %.9g] x [%.9g, %.9g]", first[0].inf(), first[0].sup(),
                first[1].inf(), first[1].sup(), first[2].inf(), first[2].sup());
  return work_budget_spent + ": junctions with feet on the span triple " + where + " and on the " +
         std::to_string(later) + " span triples searched after it are not decided";
}

// The junction search as a problem of the subdivision driver: three feet, the junction system in the feet and the
// radius; an undecided Krawczyk step that shrinks the box to below 0.7 of its width is searched on the shrunk box.
struct Junctions {
  static constexpr int feet = 3, unknowns = 4, krawczyk_depth = 2;
  static constexpr double contraction = 0.7;
  static constexpr const char* stage = "junction search";
  const char* undecided_reason = degenerate_reason;
  const char* budget_reason =
      "junction search budget exhausted on this span triple (nearly circular stretch?): junctions with feet there "
      "are not decided";
  SolverContext& ctx;
  std::tuple<RadiusCaps, PairRadiiTest, PairContacts, CenteredPairRadii, TripleCurvature, InsideDisk> tests;

  explicit Junctions(SolverContext& c) : ctx(c) {}

  template <class I>
  using State = TripleBox<I>;
  template <class I>
  State<I> state(const Box<I, 3>& W) {
    return State<I>(W, Tables<I>::curve(ctx), ctx);
  }
  template <class I>
  bool krawczyk_ready(const State<I>& b) const {
    return upper(b.R) < ctx.rmax && lower(b.R) > 0;
  }
  template <class I>
  Box<I, 4> unknowns_box(const State<I>& b) const {
    return {b.W[0], b.W[1], b.W[2], b.R};
  }
  template <class I>
  void system(const Box<I, 4>& X, Box<I, 4>& F, IMat<I, 4>* J) {
    junction_system<I>(Tables<I>::curve(ctx), X, F, J);
  }
  // Search-box record for the candidate log: the center enclosure seen from the first foot.
  template <class I>
  void log(const State<I>& b, ExplainOutcome o, const char* reason) {
    if (!(upper(b.R) < ctx.rmax)) return;
    const FootBox<I>& f = b.f[0];
    const I cx = f.p.x + b.R * f.nx, cy = f.p.y + b.R * f.ny;
    ExplainRecord r;
    r.stage = stage;
    r.outcome = o;
    r.reason = reason;
    r.center = {mid(cx), mid(cy)};
    r.center_halfwidth = 0.5 * std::max(width(cx), width(cy));
    r.radius = mid(b.R);
    for (int i = 0; i < 3; ++i) r.feet.push_back(mid(b.W[i]));
    ctx.explain->add(std::move(r), true);
  }
  const char* text(Exclusion w) const { return why_text(w); }
};

}  // namespace

template <class I>
bool pair_radii_second_order(const CurveTable<I>& tab, const I& Wi, const I& Wj, PairRadiiForms<I>& out) {
  if (tab.p < 3) return false;
  using T = Taylor2<1, I>;
  using D = Dual<1, I>;
  return second_order_forms(eval_point(tab, T::variable(Wi, 0)), eval_point(tab, T::variable(Wj, 0)),
                            eval_point(tab, D::variable(mid_point(Wi), 0)),
                            eval_point(tab, D::variable(mid_point(Wj), 0)), Wi, Wj, out);
}
template bool pair_radii_second_order<Ivl>(const CurveTable<Ivl>&, const Ivl&, const Ivl&, PairRadiiForms<Ivl>&);
template bool pair_radii_second_order<Mp>(const CurveTable<Mp>&, const Mp&, const Mp&, PairRadiiForms<Mp>&);

PairPass bitangent_pairs(SolverContext& ctx) {
  // The whole pre-pass under upward rounding (Ivl); its plain doubles only steer (cells, caps' sample choice).
  const UpwardRounding upward;
  PairPass pp;
  const int n = ctx.ex.n;
  const int cells = PairPass::cells;
  pp.n = n;
  if (ctx.cell_rcap.empty()) compute_cell_caps(ctx);
  pp.admit.assign(static_cast<std::size_t>(n * n), 0);
  pp.live.assign(static_cast<std::size_t>(n * n), {});
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      ++ctx.stats.pairs_total;
      std::vector<char> live(static_cast<std::size_t>(cells * cells), 0);
      bool ok = false;
      struct Item {
        int c1, c2, depth;  // cell indices at this depth
      };
      std::vector<Item> stack{{0, 0, 0}};
      while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        const double size = 1.0 / (1 << it.depth);
        const double wa = ctx.ex.layout.w_of_span(a), wb = ctx.ex.layout.w_of_span(b);
        const Ivl w1(wa + it.c1 * size, wa + (it.c1 + 1) * size), w2(wb + it.c2 * size, wb + (it.c2 + 1) * size);
        if (a == b && w1.inf() >= w2.sup()) continue;  // mirror image
        ++ctx.stats.boxes;
        const Exclusion w = pair_exclude<Ivl>(ctx, w1, w2);
        if (w != Exclusion::undecided) {
          count_exclusion(ctx.stats, w);
          continue;
        }
        if (it.depth == PairPass::depth) {
          ok = true;
          live[static_cast<std::size_t>(it.c1 * cells + it.c2)] = 1;
          continue;
        }
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) stack.push_back({2 * it.c1 + i, 2 * it.c2 + j, it.depth + 1});
      }
      if (ok) {
        ++ctx.stats.pairs_admitted;
        pp.admit[static_cast<std::size_t>(a * n + b)] = pp.admit[static_cast<std::size_t>(b * n + a)] = 1;
        pp.admitted.push_back({a, b});
        pp.live[static_cast<std::size_t>(a * n + b)] = std::move(live);
      }
    }
  return pp;
}

SearchResult find_junctions(SolverContext& ctx, const PairPass& pairs) {
  // The whole search under upward rounding (Ivl); its plain doubles only steer (midpoints, widths, log entries).
  const UpwardRounding upward;
  SearchResult out;
  const int n = ctx.ex.n;
  const int cells = PairPass::cells;
  const double size = 1.0 / cells;
  const long boxes_at_start = ctx.stats.boxes;
  const ExactLimits& l = ctx.limits;
  Junctions problem(ctx);
  const SubdivisionLimits limits{named(l, l.junction_double_cap), named(l, l.junction_mpfi_cap),
                                 named(l, l.fallback_bits), named(l, l.junction_degenerate_boxes)};
  Subdivision<Junctions> driver(problem, limits, ctx.ex.layout, ctx.stats, ctx.explain, out);
  const char* const triple_budget_reason = problem.budget_reason;
  long work = 0;
  std::vector<std::size_t> unfinished;  // the whole span triples the work budget left undecided, in out.degenerate
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b)
      for (int c = b; c < n; ++c) {
        ++ctx.stats.triples_total;
        if (!pairs.admits(a, b) || !pairs.admits(b, c) || !pairs.admits(a, c)) continue;
        ++ctx.stats.triples_considered;
        const double wa = ctx.ex.layout.w_of_span(a), wb = ctx.ex.layout.w_of_span(b), wc = ctx.ex.layout.w_of_span(c);
        const DegenerateBox whole_triple{{Ivl(wa, wa + 1), Ivl(wb, wb + 1), Ivl(wc, wc + 1)}, "", work_budget_name};
        if (work >= work_budget) {
          unfinished.push_back(out.degenerate.size());
          out.degenerate.push_back(whole_triple);
          continue;
        }
        // Per-triple budget; once the whole search has spent a lot, later triples get a small one (an undecided
        // triple is reported degenerate, never dropped).
        const long spent = ctx.stats.boxes - boxes_at_start;
        Budget budget = named_budget(l, spent < l.junction_boxes_early ? l.junction_boxes_per_triple
                                                                       : l.junction_boxes_per_late_triple);
        const std::size_t degenerate_before = out.degenerate.size();
        bool stopped = false, out_of_work = false;
        // Seeds: cell triples whose three cell pairs all survived the pair pass.
        for (int c1 = 0; c1 < cells && !stopped; ++c1)
          for (int c2 = 0; c2 < cells && !stopped; ++c2) {
            if (!pairs.cell_live(a, c1, b, c2)) continue;
            for (int c3 = 0; c3 < cells && !stopped; ++c3) {
              if (!pairs.cell_live(a, c1, c, c3) || !pairs.cell_live(b, c2, c, c3)) continue;
              const Box<Ivl, 3> start{Ivl(wa + c1 * size, wa + (c1 + 1) * size), Ivl(wb + c2 * size, wb + (c2 + 1) * size),
                                      Ivl(wc + c3 * size, wc + (c3 + 1) * size)};
              // The boxes the work left affords at the present number of roots (an upper bound on what they cost:
              // roots only accumulate), when fewer than the triple's own budget has left.
              const long weight = 1 + static_cast<long>(out.roots.size());
              const long affordable = (work_budget - work + weight - 1) / weight;
              const bool work_binds = affordable < budget.left;
              Budget seed_budget = work_binds ? Budget{work_budget_name, affordable} : budget;
              problem.budget_reason = work_binds ? work_budget_spent.c_str() : triple_budget_reason;
              const long boxes_before = ctx.stats.boxes;
              stopped = driver.search(start, PairPass::depth, {a == b, b == c}, seed_budget).stopped_by != nullptr;
              const long examined = ctx.stats.boxes - boxes_before;
              work += examined * (1 + static_cast<long>(out.roots.size()));
              if (work_binds) budget.left -= examined;
              else budget = seed_budget;
              out_of_work = stopped && work >= work_budget;
            }
          }
        // A triple left undecided beyond what its boxes say is undecided as a whole, the whole triple in place of its
        // boxes (its certified roots stand): its own budget stopped a seed, so the seeds after it were not searched, or
        // it left more undecided boxes than are kept (solve_exact merges connected ones). Dropping either had lost
        // junctions without a word.
        const std::size_t kept = degenerate_before + static_cast<std::size_t>(l.junction_degenerate_per_triple);
        if (!out_of_work && (stopped || out.degenerate.size() > kept)) {
          // The stopping seed's box (recorded last) names the limit that stopped it.
          const DegenerateBox cause = stopped ? out.degenerate.back() : out.degenerate[degenerate_before];
          out.degenerate.resize(degenerate_before);
          out.degenerate.push_back({whole_triple.w, cause.reason,
                                    stopped ? cause.limit : l.name_of(l.junction_degenerate_per_triple)});
        }
        // The work ran out inside this triple: the whole triple is undecided (its certified roots stand), recorded
        // in place of the seed box the driver recorded.
        if (out_of_work) {
          if (!out.degenerate.empty() && out.degenerate.back().limit == work_budget_name) out.degenerate.pop_back();
          unfinished.push_back(out.degenerate.size());
          out.degenerate.push_back(whole_triple);
        }
      }
  if (!unfinished.empty()) {
    const std::string reason = work_budget_reason(out.degenerate[unfinished.front()].w, unfinished.size() - 1);
    for (const std::size_t k : unfinished) out.degenerate[k].reason = reason;
  }
  return out;
}

}  // namespace gsm
