#include "robust/fit/periodic_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "reference/core/curve_eval.hpp"
#include "reference/core/output_file.hpp"

namespace gsm::fit {
namespace {

// Uniform cubic B-spline basis on one span, local parameter s in [0, 1): weights of P_{k-3..k}, the rows of the
// least-squares system (curves are evaluated by CurveEvaluator).
void basis(double s, double b[4]) {
  const double t = 1 - s;
  b[0] = t * t * t / 6;
  b[1] = (3 * s * s * s - 6 * s * s + 4) / 6;
  b[2] = (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6;
  b[3] = s * s * s / 6;
}

// Splits u into span k in [0, n) and local s, by CurveEvaluator's period rule on knots 0, 1, ..., n.
void locate(double u, int n, int& k, double& s) {
  // In [0, n) the floor is 0 (CurveEvaluator::wrap's argument): u as it is.
  const double w = u >= 0 && u < n ? u : u - n * std::floor(u / n);
  k = std::min(static_cast<int>(w), n - 1);
  s = w - k;
}

// A degree-3 uniform periodic curve (knots 0, 1, ..., n) on the given control points.
BSplineCurve<double> uniform_cubic(const std::vector<Vec2>& control) {
  BSplineCurve<double> curve;
  curve.degree = 3;
  curve.control_points = control;
  for (std::size_t i = 0; i <= control.size(); ++i) curve.knots.push_back(static_cast<double>(i));
  return curve;
}

// A degree-3 periodic curve on the given knots t_0..t_n and control points.
BSplineCurve<double> cubic_on_knots(const std::vector<Vec2>& control, const std::vector<double>& knots) {
  BSplineCurve<double> curve;
  curve.degree = 3;
  curve.control_points = control;
  curve.knots = knots;
  return curve;
}

// The parameter at position v in [0, n] counted in spans (span k covers [k, k + 1)): v itself on knots 0, 1, ..., n,
// bit for bit, so the uniform fits sample where they always did.
double parameter_at_span_position(const std::vector<double>& knots, double v) {
  const int k = std::min(static_cast<int>(v), static_cast<int>(knots.size()) - 2);
  return knots[k] + (v - k) * (knots[k + 1] - knots[k]);
}

// Span k of the periodic knots holding u, and the weights of P_{k-3..k} there (Cox-de Boor on the periodic
// extension of the knots).
void locate_on_knots(const BSplineCurve<double>& shape, double u, int& k, double b[4]) {
  const int n = static_cast<int>(shape.span_count());
  const double t0 = shape.knots.front(), period = shape.period();
  const double w = u - period * std::floor((u - t0) / period);
  k = std::clamp(static_cast<int>(std::upper_bound(shape.knots.begin(), shape.knots.end(), w) - shape.knots.begin()) - 1, 0,
                 n - 1);
  double left[4], right[4];
  b[0] = 1;
  for (int j = 1; j <= 3; ++j) {
    left[j] = w - shape.knot(k + 1 - j);
    right[j] = shape.knot(k + j) - w;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = b[r] / (right[r + 1] + left[j - r]);
      b[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    b[j] = saved;
  }
}

// i modulo n in [0, n); the fit's indices are at most a few off the range, where a division is not needed.
int cyclic_index(int i, int n) {
  if (i < 0 && i >= -n) return i + n;
  if (i >= n && i < 2 * n) return i - n;
  return i >= 0 && i < n ? i : ((i % n) + n) % n;
}

// Cholesky solve of a symmetric positive definite cyclic-banded matrix (half-bandwidth 3) with two right-hand
// sides. Stored as a skyline: row i keeps columns first(i)..i, first(i) = 0 for the last three rows (the wrap),
// so the factor has no fill outside this profile and the cost is O(n).
class CyclicBandCholesky {
 public:
  explicit CyclicBandCholesky(int n) : n_(n), first_(n), rows_(n) {
    for (int i = 0; i < n; ++i) {
      first_[i] = i >= n - 3 ? 0 : std::max(0, i - 3);
      rows_[i].assign(i - first_[i] + 1, 0.0);
    }
  }
  // Adds v to A(i, j) for cyclic indices; the symmetric entry is implied.
  void add(int i, int j, double v) {
    i = cyclic_index(i, n_), j = cyclic_index(j, n_);
    if (j > i) std::swap(i, j);
    rows_[i][j - first_[i]] += v;
  }
  double trace() const {
    double t = 0;
    for (int i = 0; i < n_; ++i) t += rows_[i].back();
    return t;
  }
  bool factor() {
    for (int i = 0; i < n_; ++i)
      for (int j = first_[i]; j <= i; ++j) {
        double sum = at(i, j);
        for (int k = std::max(first_[i], first_[j]); k < j; ++k) sum -= at(i, k) * at(j, k);
        if (i == j) {
          if (!(sum > 0)) return false;
          at(i, i) = std::sqrt(sum);
        } else {
          at(i, j) = sum / at(j, j);
        }
      }
    return true;
  }
  void solve(std::vector<Vec2>& x) const {
    for (int i = 0; i < n_; ++i) {
      for (int k = first_[i]; k < i; ++k)
        for (int c = 0; c < 2; ++c) x[i][c] -= at(i, k) * x[k][c];
      for (int c = 0; c < 2; ++c) x[i][c] /= at(i, i);
    }
    for (int i = n_ - 1; i >= 0; --i) {
      for (int c = 0; c < 2; ++c) x[i][c] /= at(i, i);
      for (int k = first_[i]; k < i; ++k)
        for (int c = 0; c < 2; ++c) x[k][c] -= at(i, k) * x[i][c];
    }
  }

 private:
  double& at(int i, int j) { return rows_[i][j - first_[i]]; }
  double at(int i, int j) const { return rows_[i][j - first_[i]]; }
  int n_;
  std::vector<int> first_;
  std::vector<std::vector<double>> rows_;
};

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

// Distance from a point to the nearest of a set of segments, by a uniform grid listing each segment in every cell
// its bounding box meets; cells are visited in rings of growing radius until no unvisited cell can be nearer.
class SegmentGrid {
 public:
  SegmentGrid(std::vector<std::array<Vec2, 2>> segments, const Vec2& lo, const Vec2& hi) : segments_(std::move(segments)) {
    lo_ = lo;
    // Cells about twice the mean segment length hold a few segments each, but no more cells than twice the segments
    // (a dense sample polygon has tiny segments, and allocating the cells would then cost more than the queries).
    const double w = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    double total = 0;
    for (const auto& [a, b] : segments_) total += std::hypot(b[0] - a[0], b[1] - a[1]);
    const double count = static_cast<double>(std::max<std::size_t>(1, segments_.size()));
    cell_ = std::max({2 * total / count, w / 1024, std::sqrt((hi[0] - lo[0]) * (hi[1] - lo[1]) / (2 * count))});
    if (!(cell_ > 0)) cell_ = 1;
    nx_ = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) / cell_)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) / cell_)) + 1);
    // Compressed rows: members_[first_[c] .. first_[c + 1]) are the segments listed in cell c.
    auto for_cells = [&](int s, auto&& visit) {
      const auto& [a, b] = segments_[s];
      for (int x = cx(std::min(a[0], b[0])); x <= cx(std::max(a[0], b[0])); ++x)
        for (int y = cy(std::min(a[1], b[1])); y <= cy(std::max(a[1], b[1])); ++y) visit(std::size_t(y) * nx_ + x);
    };
    first_.assign(std::size_t(nx_) * ny_ + 1, 0);
    for (int s = 0; s < static_cast<int>(segments_.size()); ++s) for_cells(s, [&](std::size_t c) { ++first_[c + 1]; });
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    members_.resize(first_.back());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (int s = 0; s < static_cast<int>(segments_.size()); ++s) for_cells(s, [&](std::size_t c) { members_[fill[c]++] = s; });
  }
  // Exact when the distance is <= cutoff; otherwise some value > cutoff.
  double distance(const Vec2& p, double cutoff) const {
    const int px = cx(p[0]), py = cy(p[1]);
    const double fx = p[0] - lo_[0] - px * cell_, fy = p[1] - lo_[1] - py * cell_;
    const double border = std::max(0.0, std::min({fx, cell_ - fx, fy, cell_ - fy}));
    double best2 = INFINITY;
    for (int r = 0; r <= std::max(nx_, ny_); ++r) {
      for (int y = std::max(0, py - r); y <= std::min(ny_ - 1, py + r); ++y) {
        const bool edge_row = y == py - r || y == py + r;
        for (int x = std::max(0, px - r); x <= std::min(nx_ - 1, px + r); x += edge_row ? 1 : std::max(1, 2 * r)) {
          if (!edge_row && x != px - r && x != px + r) continue;
          const std::size_t c = std::size_t(y) * nx_ + x;
          for (int k = first_[c]; k < first_[c + 1]; ++k) {
            const auto& seg = segments_[members_[k]];
            best2 = std::min(best2, point_segment2(p, seg[0], seg[1]));
          }
        }
      }
      // Every cell outside the rings visited so far is at least r cells, plus p's distance to its own cell's border,
      // away from p; a segment not yet measured lies wholly in such cells.
      const double reach = r * cell_ + border;
      if (best2 <= reach * reach || reach > cutoff) break;
    }
    return std::sqrt(best2);
  }

 private:
  static double point_segment2(const Vec2& p, const Vec2& a, const Vec2& b) {
    const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
    return ex * ex + ey * ey;
  }
  int cx(double x) const { return std::clamp(static_cast<int>((x - lo_[0]) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - lo_[1]) / cell_), 0, ny_ - 1); }
  std::vector<std::array<Vec2, 2>> segments_;
  std::vector<int> first_, members_;
  Vec2 lo_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
};

std::vector<std::array<Vec2, 2>> closed_segments(const std::vector<Vec2>& p) {
  std::vector<std::array<Vec2, 2>> s(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) s[i] = {p[i], p[(i + 1) % p.size()]};
  return s;
}

// The closed polygon's vertices plus points on each segment so that no two consecutive points are farther apart
// than `spacing`.
std::vector<Vec2> densify(const std::vector<Vec2>& p, double spacing) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / spacing)));
    for (int k = 0; k < pieces; ++k) out.push_back({a[0] + (b[0] - a[0]) * k / pieces, a[1] + (b[1] - a[1]) * k / pieces});
  }
  return out;
}

double directed_distance(const std::vector<Vec2>& from_dense, const std::vector<Vec2>& to, const Vec2& lo, const Vec2& hi,
                         double cutoff) {
  const SegmentGrid grid(closed_segments(to), lo, hi);
  double worst = 0;
  // A rejected fit is usually off by far more than the cutoff somewhere: a first pass over every 16th sample finds
  // that place at a sixteenth of the cost. The maximum over all samples is the same either way.
  if (std::isfinite(cutoff))
    for (std::size_t i = 0; i < from_dense.size(); i += 16)
      if ((worst = std::max(worst, grid.distance(from_dense[i], cutoff))) > cutoff) return worst;
  for (const auto& q : from_dense) {
    worst = std::max(worst, grid.distance(q, cutoff));
    if (worst > cutoff) break;
  }
  return worst;
}

// Uniform-parameter samples of the curve with chords <= spacing (and at least 16 per span): at most two
// refinements of the sample count, each measured on the samples it replaces.
std::vector<Vec2> curve_polygon(const BSplineCurve<double>& curve, double spacing) {
  const int n = static_cast<int>(curve.control_points.size());
  const CurveEvaluator eval(curve);
  int per_span = 16;
  std::vector<Vec2> samples;
  for (int round = 0;; ++round) {
    samples.resize(std::size_t(per_span) * n);
    for (std::size_t i = 0; i < samples.size(); ++i)
      samples[i] = eval.point(parameter_at_span_position(curve.knots, double(i) / per_span));
    if (round == 2) break;
    const Vec2 end = eval.point(curve.knots.back());
    double longest = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vec2& c = i + 1 < samples.size() ? samples[i + 1] : end;
      longest = std::max(longest, std::hypot(c[0] - samples[i][0], c[1] - samples[i][1]));
    }
    if (longest <= spacing) break;
    per_span = std::min(4096, static_cast<int>(std::ceil(per_span * longest / spacing * 1.25)));
  }
  return samples;
}

struct Attempt {
  std::vector<Vec2> control;
};

// Least squares with bending penalty at a fixed control count, alternating with reparameterization, on the knots
// of `shape` (its control points are not used). The bending term is on the control polygon, P_{i-1} - 2 P_i + P_{i+1}:
// with refined spans it weighs each span alike rather than penalizing the small ones' tight turns.
Attempt fit_fixed(const std::vector<Vec2>& pts, std::vector<double> u, const BSplineCurve<double>& shape, double smoothing,
                  int iterations) {
  const int m = static_cast<int>(pts.size()), n = static_cast<int>(shape.span_count());
  bool uniform = true;
  for (int i = 0; i <= n; ++i) uniform = uniform && shape.knots[i] == i;
  // The uniform basis of the first fits, as it always was; any other knots by Cox-de Boor.
  auto rows = [&](double uj, int& k, double b[4]) {
    if (!uniform) return locate_on_knots(shape, uj, k, b);
    double s;
    locate(uj, n, k, s);
    basis(s, b);
  };
  Attempt at;
  for (int iter = 0; iter <= iterations; ++iter) {
    CyclicBandCholesky A(n);
    std::vector<Vec2> rhs(n, Vec2{0, 0});
    double b[4];
    for (int j = 0; j < m; ++j) {
      int k;
      rows(u[j], k, b);
      for (int a = 0; a < 4; ++a) {
        for (int c = 0; c <= a; ++c) A.add(k - 3 + a, k - 3 + c, b[a] * b[c] / m);
        for (int x = 0; x < 2; ++x) rhs[cyclic_index(k - 3 + a, n)][x] += b[a] * pts[j][x] / m;
      }
    }
    // Bending: w * sum_i |P_{i-1} - 2 P_i + P_{i+1}|^2, with w relative to the mean diagonal of the data term so
    // the weight is independent of scale, point count and control count.
    const double w = smoothing * A.trace() / n;
    const double stencil[3] = {1, -2, 1};
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c <= a; ++c) A.add(i - 1 + a, i - 1 + c, w * stencil[a] * stencil[c]);
    if (!A.factor()) break;
    A.solve(rhs);
    at.control = rhs;
    if (iter == iterations) break;
    // Project every point onto the curve by Newton on (C(u) - p) . C'(u), starting at its current parameter.
    const CurveEvaluator eval(cubic_on_knots(at.control, shape.knots));
    for (int j = 0; j < m; ++j) {
      double best_u = u[j];
      CurveJet jet = eval.jet(best_u);
      Vec2 c = jet.p, d = jet.d1;
      // Squared distances: hypot was a fifth of the fit's time.
      double best = (c[0] - pts[j][0]) * (c[0] - pts[j][0]) + (c[1] - pts[j][1]) * (c[1] - pts[j][1]);
      double uu = best_u;
      for (int it = 0; it < 6; ++it) {
        const Vec2 e{c[0] - pts[j][0], c[1] - pts[j][1]};
        const double g = e[0] * d[0] + e[1] * d[1], h = d[0] * d[0] + d[1] * d[1];
        if (!(h > 0)) break;
        const double before = uu;
        uu -= std::clamp(g / h, -0.5, 0.5);
        // At a fixed point every later step repeats this one: nothing would change.
        if (uu == before) break;
        jet = eval.jet(uu);
        c = jet.p, d = jet.d1;
        const double dd = (c[0] - pts[j][0]) * (c[0] - pts[j][0]) + (c[1] - pts[j][1]) * (c[1] - pts[j][1]);
        if (dd < best) best = dd, best_u = uu;
      }
      u[j] = best_u;
    }
  }
  return at;
}

// Fills in the measures of fit.curve against the polygon and whether they make it converged.
// The box around two point sets, for a grid that measures one against the other.
std::array<Vec2, 2> bounding_box(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Vec2 lo = a.empty() ? b[0] : a[0], hi = lo;
  for (const std::vector<Vec2>* set : {&a, &b})
    for (const auto& p : *set)
      for (int x = 0; x < 2; ++x) lo[x] = std::min(lo[x], p[x]), hi[x] = std::max(hi[x], p[x]);
  return {lo, hi};
}

// 16 points per span at equal parameter steps, and the smallest speed among them.
struct SpanSamples {
  std::vector<Vec2> points;
  double min_speed = INFINITY;
};
SpanSamples span_samples(const BSplineCurve<double>& curve) {
  const CurveEvaluator eval(curve);
  SpanSamples out;
  out.points.resize(16 * curve.span_count());
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const CurveJet jet = eval.jet(parameter_at_span_position(curve.knots, static_cast<double>(i) / 16));
    out.points[i] = jet.p;
    out.min_speed = std::min(out.min_speed, norm(jet.d1));
  }
  return out;
}

// hausdorff_distance, with `coarse` (points of the curve) measured first when the cutoff is finite: a rejected fit is
// usually off by far more than the cutoff, which they find before the dense polygon is sampled (most of the fit's
// attempts; each point's distance is a lower bound, as the dense pass's first samples would be).
double hausdorff_after(const BSplineCurve<double>& curve, const std::vector<Vec2>& closed_polyline, double spacing,
                       double cutoff, const std::vector<Vec2>& coarse) {
  if (std::isfinite(cutoff) && !coarse.empty()) {
    const auto [lo, hi] = bounding_box(coarse, closed_polyline);
    const SegmentGrid grid(closed_segments(closed_polyline), lo, hi);
    for (const Vec2& q : coarse)
      if (const double d = grid.distance(q, cutoff); d > cutoff) return d;
  }
  const std::vector<Vec2> polygon = curve_polygon(curve, spacing);
  const auto [lo, hi] = bounding_box(polygon, closed_polyline);
  const double there = directed_distance(polygon, closed_polyline, lo, hi, cutoff);
  if (there > cutoff) return there;
  return std::max(there, directed_distance(densify(closed_polyline, spacing), polygon, lo, hi, cutoff));
}

void assess(FitResult& fit, const std::vector<Vec2>& pts, double length) {
  fit.control_points = static_cast<int>(fit.curve.span_count());
  // 16 points per span for the simplicity and speed checks, and the distance check's first pass.
  SpanSamples samples = span_samples(fit.curve);
  fit.min_speed = samples.min_speed;
  // Beyond the tolerance the exact figure matters only for the last attempt (recomputed by the caller).
  fit.max_error = hausdorff_after(fit.curve, pts, fit.tolerance / 4, fit.tolerance, samples.points);
  fit.simple = !first_crossing({std::move(samples.points)});
  fit.converged = fit.max_error <= fit.tolerance && fit.simple && fit.min_speed > 1e-12 * length;
}

// The spans of `curve` where it fails: samples farther than the tolerance from the polygon, the spans nearest to
// polygon points farther than it from the curve, spans of (almost) zero speed and the two spans of the first
// self-crossing found.
std::vector<int> failing_spans(const BSplineCurve<double>& curve, const std::vector<Vec2>& pts, double tolerance,
                               double min_speed) {
  const int n = static_cast<int>(curve.span_count());
  const std::vector<Vec2> samples = curve_polygon(curve, tolerance / 4);
  const int per_span = static_cast<int>(samples.size()) / n;
  const auto [lo, hi] = bounding_box(samples, pts);
  std::vector<char> failing(n, 0);
  const SegmentGrid to_polygon(closed_segments(pts), lo, hi);
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (to_polygon.distance(samples[i], tolerance) > tolerance) failing[i / per_span] = 1;
  const SegmentGrid to_curve(closed_segments(samples), lo, hi);
  for (const Vec2& q : densify(pts, tolerance / 4))
    if (to_curve.distance(q, tolerance) > tolerance) {
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < samples.size(); ++i)
        if (norm(samples[i] - q) < norm(samples[nearest] - q)) nearest = i;
      failing[nearest / per_span] = 1;
    }
  const CurveEvaluator eval(curve);
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!(norm(eval.jet(parameter_at_span_position(curve.knots, double(i) / per_span)).d1) > min_speed))
      failing[i / per_span] = 1;
  if (const auto crossing = first_crossing({samples}))
    for (const PolylineEdge& e : *crossing) failing[e.index / per_span] = 1;
  // A cubic span's shape depends on its neighbours' control points: refine them along.
  std::vector<int> spans;
  for (int k = 0; k < n; ++k)
    if (failing[(k + n - 1) % n] || failing[k] || failing[(k + 1) % n]) spans.push_back(k);
  return spans;
}

// The data points (on the polygon, at arc positions `arc`) moved apart where two parts of the polygon more than the
// tolerance apart along it come nearer than half the tolerance to each other (the sides of a needle, a part next
// to a split): each moves away from the nearest point of the other part by half the shortfall, at most a quarter of
// the tolerance. A curve fitted to them keeps its sides apart where the polygon's almost touch.
std::vector<Vec2> separate_close_parts(const std::vector<Vec2>& data, const std::vector<double>& arc,
                                       const std::vector<Vec2>& pts, double length, double tolerance) {
  const int m = static_cast<int>(pts.size());
  std::vector<double> vertex_arc(m + 1, 0.0);
  for (int i = 0; i < m; ++i) vertex_arc[i + 1] = vertex_arc[i] + norm(pts[(i + 1) % m] - pts[i]);
  const double wanted = tolerance / 2;
  std::vector<Vec2> out = data;
  for (std::size_t j = 0; j < data.size(); ++j) {
    const Vec2& q = data[j];
    double nearest = wanted;
    Vec2 from{0, 0};
    for (int i = 0; i < m; ++i) {
      const Vec2 &a = pts[i], d = pts[(i + 1) % m] - pts[i];
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t = len2 > 0 ? std::clamp(((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      const Vec2 p{a[0] + t * d[0], a[1] + t * d[1]};
      const double along = std::abs(vertex_arc[i] + t * (vertex_arc[i + 1] - vertex_arc[i]) - arc[j]);
      if (std::min(along, length - along) <= tolerance) continue;
      const double dist = norm(q - p);
      if (dist < nearest && dist > 0) nearest = dist, from = p;
    }
    if (nearest < wanted) {
      const double push = (wanted - nearest) / 2 / nearest;
      out[j] = {q[0] + (q[0] - from[0]) * push, q[1] + (q[1] - from[1]) * push};
    }
  }
  return out;
}

// The fallback when no uniform fit converges (a needle narrower than the tolerance, parts of the polygon nearer to
// each other than it): from uniform knots, halve the spans where the fit fails and fit again on the refined knots,
// until it converges or the spans would exceed `cap`. Knots stay dyadic rationals of small denominator, cheap for
// the exact path.
std::optional<FitResult> fit_refining_knots(const std::vector<Vec2>& pts, double length, double tolerance,
                                            const FitOptions& options, int cap) {
  // An outline that crosses itself bounds no region: resolving its crossings would fit another shape.
  if (first_crossing({pts})) return std::nullopt;
  const std::vector<Vec2>& target = pts;
  const double target_length = length;
  // separate_close_parts moves data points by at most a quarter of the tolerance it is given; a curve within this
  // tolerance of them is within the whole of the polygon, which is what assess measures.
  const double target_tolerance = tolerance * 3 / 4;
  FitResult fit;
  fit.tolerance = tolerance;
  std::vector<double> knots;
  const int start = std::max(8, cap / 4);
  for (int i = 0; i <= start; ++i) knots.push_back(i);
  // Spans down to 1/64 of the first: the data, 4 points on the shortest span all around, stay below 26k points.
  constexpr double max_halvings = 64;
  for (;;) {
    const int n = static_cast<int>(knots.size()) - 1;
    double shortest = INFINITY;
    for (int k = 0; k < n; ++k) shortest = std::min(shortest, knots[k + 1] - knots[k]);
    // Arc length per knot unit is length / start: at least 4 data points on the shortest span.
    const std::vector<Vec2> data = densify(target, target_length / start * shortest / 4);
    std::vector<double> u(data.size()), arc(data.size(), 0.0);
    for (std::size_t j = 0; j < data.size(); ++j) {
      u[j] = start * arc[j] / target_length;
      if (j + 1 < data.size()) arc[j + 1] = arc[j] + norm(data[j + 1] - data[j]);
    }
    const std::vector<Vec2> targets = separate_close_parts(data, arc, target, target_length, target_tolerance);
    const BSplineCurve<double> shape = cubic_on_knots(std::vector<Vec2>(n), knots);
    const Attempt at = fit_fixed(targets, u, shape, options.smoothing, options.parameter_iterations);
    if (at.control.empty()) return std::nullopt;
    fit.curve = cubic_on_knots(at.control, knots);
    assess(fit, pts, length);
    if (fit.converged) return fit;
    std::vector<int> spans;
    for (int k : failing_spans(fit.curve, target, target_tolerance, 1e-12 * length))
      if (knots[k + 1] - knots[k] > 1.0 / max_halvings) spans.push_back(k);
    if (spans.empty() || n + static_cast<int>(spans.size()) > cap) return std::nullopt;
    std::vector<double> refined;
    for (int k = 0, next = 0; k < n; ++k) {
      refined.push_back(knots[k]);
      if (next < static_cast<int>(spans.size()) && spans[next] == k) {
        refined.push_back((knots[k] + knots[k + 1]) / 2);
        ++next;
      }
    }
    refined.push_back(knots[n]);
    knots = std::move(refined);
  }
}

}  // namespace

std::optional<std::array<PolylineEdge, 2>> first_crossing(const std::vector<std::vector<Vec2>>& loops) {
  struct Edge {
    PolylineEdge id;
    double lo, hi;
  };
  std::vector<Edge> edges;
  for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
    const auto& p = loops[l];
    for (int i = 0; i < static_cast<int>(p.size()); ++i) {
      const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
      edges.push_back({{l, i}, std::min(a[0], b[0]), std::max(a[0], b[0])});
    }
  }
  // Sweep in x: only edges whose x ranges overlap are compared.
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.lo < b.lo; });
  auto end = [&](const PolylineEdge& e, int k) -> const Vec2& {
    const auto& p = loops[e.loop];
    return p[(e.index + k) % p.size()];
  };
  for (std::size_t a = 0; a < edges.size(); ++a)
    for (std::size_t b = a + 1; b < edges.size() && edges[b].lo <= edges[a].hi; ++b) {
      const PolylineEdge &e = edges[a].id, &f = edges[b].id;
      const int m = static_cast<int>(loops[e.loop].size());
      if (e.loop == f.loop && ((e.index + 1) % m == f.index || (f.index + 1) % m == e.index)) continue;
      if (segments_cross(end(e, 0), end(e, 1), end(f, 0), end(f, 1))) return std::array<PolylineEdge, 2>{e, f};
    }
  return std::nullopt;
}

FitResult fit_periodic_cubic(const std::vector<Vec2>& closed_polyline, const FitOptions& options) {
  std::vector<Vec2> pts;
  for (const auto& p : closed_polyline) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) throw UnfittablePolyline("a non-finite coordinate");
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  }
  while (pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();
  if (pts.size() < 3) throw UnfittablePolyline("fewer than 3 distinct points");
  double area = 0, lo[2] = {pts[0][0], pts[0][1]}, hi[2] = {pts[0][0], pts[0][1]};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    area += cross({0, 0}, pts[i], pts[(i + 1) % pts.size()]);
    for (int x = 0; x < 2; ++x) lo[x] = std::min(lo[x], pts[i][x]), hi[x] = std::max(hi[x], pts[i][x]);
  }
  if (!(area != 0)) throw UnfittablePolyline("the outline encloses zero area");
  if (area < 0) std::reverse(pts.begin(), pts.end());
  const int m = static_cast<int>(pts.size());
  double length = 0;
  for (int j = 0; j < m; ++j) length += std::hypot(pts[(j + 1) % m][0] - pts[j][0], pts[(j + 1) % m][1] - pts[j][1]);

  FitResult result;
  result.tolerance = options.tolerance > 0 ? options.tolerance
                                           : options.relative_tolerance * std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  // At least 8 control points keeps the cyclic band (half-width 3) from overlapping itself.
  const int first = std::max(options.min_control_points, 8);
  const int cap = std::max(first, options.max_control_points);
  double smoothing = options.smoothing;
  for (int n = first;;) {
    // Vertices plus arc-length resampling: at least 4 data points per span, whatever n is.
    const std::vector<Vec2> data = densify(pts, length / (4.0 * n));
    std::vector<double> u(data.size());
    double arc = 0;
    for (std::size_t j = 0; j < data.size(); ++j) {
      u[j] = n * arc / length;
      const Vec2& next = data[(j + 1) % data.size()];
      arc += std::hypot(next[0] - data[j][0], next[1] - data[j][1]);
    }
    const Attempt at = fit_fixed(data, u, uniform_cubic(std::vector<Vec2>(n)), smoothing, options.parameter_iterations);
    if (!at.control.empty()) {
      result.curve = uniform_cubic(at.control);
      assess(result, pts, length);
      if (result.converged) break;
      // Within tolerance but looped: more control points would wiggle more, so smooth harder at this count.
      if (result.max_error <= result.tolerance && smoothing < 1e3 * options.smoothing + 1e-6) {
        smoothing = std::max(10 * smoothing, 1e-6);
        continue;
      }
    }
    if (n >= cap) break;
    n = std::min(cap, static_cast<int>(std::ceil(n * 1.5)));
  }
  if (!result.converged)
    if (std::optional<FitResult> refined = fit_refining_knots(pts, length, result.tolerance, options, cap)) return *refined;
  if (!result.converged && !result.curve.control_points.empty())
    result.max_error = hausdorff_distance(result.curve, pts, result.tolerance / 4);
  return result;
}

double hausdorff_distance(const BSplineCurve<double>& curve, const std::vector<Vec2>& closed_polyline,
                          double spacing, double cutoff) {
  return std::isfinite(cutoff) ? hausdorff_after(curve, closed_polyline, spacing, cutoff, span_samples(curve).points)
                               : hausdorff_after(curve, closed_polyline, spacing, cutoff, {});
}

std::vector<Vec2> sample_curve_polygon(const BSplineCurve<double>& curve, double spacing) {
  return curve_polygon(curve, spacing);
}

nlohmann::json curve_json(const FitResult& fit) {
  nlohmann::json j;
  j["degree"] = fit.curve.degree;
  j["control_points"] = fit.curve.control_points;
  j["knots"] = fit.curve.knots;
  j["fit_error"] = fit.max_error;
  return j;
}

void write_curve_json(const std::string& path, const FitResult& fit) {
  nlohmann::json j = curve_json(fit);
  j["schema"] = "gsm.curve/1";
  // nlohmann writes doubles in the shortest form that reads back to the same value.
  write_file_atomically(path, j.dump() + "\n");
}

}  // namespace gsm::fit
