#include "robust/medial/medial_trace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"

namespace gsm {

namespace {

using X = std::array<double, 3>;  // u1, u2, r

// The curves u1 and u2 lie on (indices into the tracer's curves): fixed along a medial curve, whose feet move
// continuously on disjoint curves.
struct On {
  std::size_t a = 0, b = 0;
};

struct OrientedFoot {
  std::size_t curve = 0;
  double u = 0;  // in the oriented curve's parameter
};

// A medial curve's end at a transition point: the point and the foot from which the curve's forward-moving foot
// leaves it (the arc after that foot, in the oriented direction, is the one the medial curve sweeps). Tells apart
// a region's medial curves between the same two points (a cycle of two points around a hole).
using Half = std::pair<std::size_t, std::size_t>;

struct Local {
  Vec2 c1, c2, n1, n2;  // curve points and inward unit normals at the feet
  Vec2 a1, a2, a3;      // columns of dF/d(u1, u2, r)
  Vec2 f;               // F
  Vec2 center;
};

class Tracer {
 public:
  // `oriented`: the curves, each with the region on its left (more than one: a region with holes).
  Tracer(const std::vector<const BSplineCurve<double>*>& oriented, const MedialResult& points,
         std::vector<std::vector<OrientedFoot>> feet, double diagonal, const TraceOptions& options)
      : points_(points), diagonal_(diagonal), options_(options), feet_(std::move(feet)), region_(oriented.size() > 1) {
    // Dense boundary samples of every curve for the inscribed-disk check that catches a junction passed unnoticed.
    for (const BSplineCurve<double>* curve : oriented) {
      const BSplineCurve<double>& ccw = *curve;
      const CurveEvaluator& eval = evals_.emplace_back(ccw);
      double min_span = 1e300;
      for (std::size_t k = 0; k + 1 < ccw.knots.size(); ++k) min_span = std::min(min_span, ccw.knots[k + 1] - ccw.knots[k]);
      min_span_.push_back(min_span);
      const std::size_t first = samples_.size();
      const int n = static_cast<int>(ccw.span_count()) * 48;
      for (int k = 0; k < n; ++k) samples_.push_back(eval.jet(eval.t0() + eval.period() * k / n).p);
      for (std::size_t begin = first; begin < samples_.size(); begin += 48) {
        Chunk c{{}, 0, begin, std::min(begin + 48, samples_.size())};
        Vec2 lo = samples_[begin], hi = lo;
        for (std::size_t k = begin; k < c.end; ++k)
          for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], samples_[k][a]), hi[a] = std::max(hi[a], samples_[k][a]);
        c.centre = 0.5 * (lo + hi);
        for (std::size_t k = begin; k < c.end; ++k) c.radius = std::max(c.radius, norm(samples_[k] - c.centre));
        c.radius = c.radius * (1 + 1e-9) + 1e-12 * diagonal_;  // far above the rounding of the distances it bounds
        chunks_.push_back(c);
      }
    }
  }

  double period(std::size_t curve) const { return evals_[curve].period(); }

  Local local(const X& x, const On& on) const {
    Local l;
    const CurveJet j1 = evals_[on.a].jet(x[0]), j2 = evals_[on.b].jet(x[1]);
    const double s1 = norm(j1.d1), s2 = norm(j2.d1);
    const Vec2 t1 = (1 / s1) * j1.d1, t2 = (1 / s2) * j2.d1;
    const double k1 = cross(j1.d1, j1.d2) / (s1 * s1 * s1), k2 = cross(j2.d1, j2.d2) / (s2 * s2 * s2);
    l.c1 = j1.p;
    l.c2 = j2.p;
    l.n1 = {-t1[1], t1[0]};
    l.n2 = {-t2[1], t2[0]};
    l.a1 = (s1 * (1 - x[2] * k1)) * t1;
    l.a2 = (-s2 * (1 - x[2] * k2)) * t2;
    l.a3 = l.n1 - l.n2;
    l.center = l.c1 + x[2] * l.n1;
    l.f = l.center - (l.c2 + x[2] * l.n2);
    return l;
  }

  static X tangent(const Local& l) {
    // Null vector of the 2x3 Jacobian: the cross product of its rows.
    const std::array<double, 3> rx{l.a1[0], l.a2[0], l.a3[0]}, ry{l.a1[1], l.a2[1], l.a3[1]};
    X t{rx[1] * ry[2] - rx[2] * ry[1], rx[2] * ry[0] - rx[0] * ry[2], rx[0] * ry[1] - rx[1] * ry[0]};
    const double m = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    return {t[0] / m, t[1] / m, t[2] / m};
  }

  // Newton on F = 0 with the pseudo-arclength condition t . (x - pred) = 0. Returns the solution with its local
  // frame, which the caller steps on from: local() is most of the tracer's time.
  std::optional<std::pair<X, Local>> correct(X x, const X& t, const On& on) const {
    const X pred = x;
    X d{};
    for (int it = 0;; ++it) {
      Local l = local(x, on);
      if (it > 0 && norm(l.f) < 1e-12 * diagonal_ &&
          std::abs(d[0]) + std::abs(d[1]) < 1e-10 * std::max(period(on.a), period(on.b)))
        return std::make_pair(x, std::move(l));
      if (it == 12) {
        if (norm(l.f) < 1e-10 * diagonal_) return std::make_pair(x, std::move(l));
        return std::nullopt;
      }
      const double g = t[0] * (x[0] - pred[0]) + t[1] * (x[1] - pred[1]) + t[2] * (x[2] - pred[2]);
      const double A[3][3] = {{l.a1[0], l.a2[0], l.a3[0]}, {l.a1[1], l.a2[1], l.a3[1]}, {t[0], t[1], t[2]}};
      const double b[3] = {-l.f[0], -l.f[1], -g};
      const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
      if (!(std::abs(det) > 1e-300)) return std::nullopt;
      for (int c = 0; c < 3; ++c) {
        double M[3][3];
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k) M[r][k] = k == c ? b[r] : A[r][k];
        d[c] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
               det;
      }
      for (int c = 0; c < 3; ++c) x[c] += d[c];
      if (!(std::abs(x[2]) < 1e3 * diagonal_)) return std::nullopt;
    }
  }

  double cyclic(double a, double b, std::size_t curve) const {
    const double d = std::fmod(std::abs(a - b), period(curve));
    return std::min(d, period(curve) - d);
  }

  // The foot of point i on `curve` nearest to u (its index in the point's feet), or -1 when none lies on it.
  int nearest_foot(std::size_t i, std::size_t curve, double u) const {
    int best = -1;
    double best_distance = 1e300;
    for (std::size_t k = 0; k < feet_[i].size(); ++k)
      if (feet_[i][k].curve == curve && cyclic(u, feet_[i][k].u, curve) < best_distance) {
        best = static_cast<int>(k);
        best_distance = cyclic(u, feet_[i][k].u, curve);
      }
    return best;
  }

  // No boundary sample strictly inside the disk, away from its two feet. Squared distances: this scans all samples
  // every few steps of every branch.
  bool inscribed(const X& x, const Local& l) const {
    const double inner = std::abs(x[2]) - 1e-6 * diagonal_, away = 1e-3 * diagonal_;
    if (!(inner > 0)) return true;
    for (const Chunk& c : chunks_) {
      // A chunk whose bounding circle lies outside the disk shrunk by the tolerance holds no sample inside it.
      const Vec2 to = c.centre - l.center;
      if (dot(to, to) > (inner + c.radius) * (inner + c.radius)) continue;
      for (std::size_t k = c.begin; k < c.end; ++k) {
        const Vec2& q = samples_[k];
        if (dot(q - l.center, q - l.center) < inner * inner && dot(q - l.c1, q - l.c1) > away * away &&
            dot(q - l.c2, q - l.c2) > away * away)
          return false;
      }
    }
    return true;
  }

  // The transition point a branch in state x, moving along t, is heading into: its feet on the two current feet's
  // curves near them (foot_tolerance[0] for u1, [1] for u2). Returns its index, or -1.
  // The start itself never counts: on a single curve the medial axis is a tree, and in a region no cycle is a
  // single curve from a point back to itself (the radius along it, back where it began, has an extremum between: a
  // distance-critical point), so no curve returns to where it began.
  int arrival(const X& x, const Local& l, const On& on, std::size_t start, double step,
              const std::array<double, 2>& foot_tolerance) const {
    int best = -1;
    double best_distance2 = 9 * step * step;
    for (std::size_t i = 0; i < points_.points.size(); ++i) {
      if (i == start) continue;
      const Vec2 to = l.center - Vec2{points_.points[i].center[0], points_.points[i].center[1]};
      const double d2 = dot(to, to);
      if (d2 >= best_distance2) continue;
      bool feet_match = true;
      for (int s = 0; s < 2; ++s) {
        const std::size_t curve = s == 0 ? on.a : on.b;
        double nearest = 1e300;
        for (const OrientedFoot& f : feet_[i])
          if (f.curve == curve) nearest = std::min(nearest, cyclic(x[static_cast<std::size_t>(s)], f.u, curve));
        feet_match = feet_match && nearest < foot_tolerance[static_cast<std::size_t>(s)];
      }
      if (feet_match) {
        best = static_cast<int>(i);
        best_distance2 = d2;
      }
    }
    return best;
  }

  struct Branch {
    X x, t;
    On on;
    std::size_t foot1 = 0, foot2 = 0;  // the start point's feet u1 and u2 leave from
  };

  // The bitangent disk with one foot held at f - delta (held = 0) or f + delta (held = 1), the other foot and r
  // solved for by Newton from the mirror image. At a knot the curvature has a corner, so the partner can lie much
  // farther from f than delta on the flatter side, where Newton from the mirror image runs off to an unrelated
  // bitangent disk far away; holding the foot on the flatter side instead puts the partner within delta. So the
  // solved foot must stay on its own side within 4 delta of f, and r within half the osculating radius of it.
  std::optional<X> step_off(double f, double delta, int held, double r0, const On& on) const {
    X x{f - delta, f + delta, r0};
    const int free = 1 - held;
    const double lo = free == 1 ? f : f - 4 * delta, hi = free == 1 ? f + 4 * delta : f;
    for (int it = 0; it < 30; ++it) {
      const Local l = local(x, on);
      const Vec2 a_free = free == 1 ? l.a2 : l.a1;
      const double det = cross(a_free, l.a3);
      if (!(std::abs(det) > 1e-300)) return std::nullopt;
      // a_free du + a3 dr = -F, by Cramer's rule.
      const double du = cross(-1.0 * l.f, l.a3) / det, dr = cross(a_free, -1.0 * l.f) / det;
      x[free] += du;
      x[2] += dr;
      if (!(x[free] > lo && x[free] < hi) || !(std::abs(x[2] - r0) < 0.5 * r0)) return std::nullopt;
      // Relative to the chord: near the end point F itself is tiny before Newton has done anything. Or F at its own
      // rounding (a few ulps of the points and the radius it is made of), where no step can improve it: the system
      // is ill-conditioned near an end point, so dr then jitters by far more than 1e-12 (torus-slice0-c0's E1: F at
      // 3e-17, dr 1e-9 for 25 steps), and a start was found or not by whether F happened to round to 0.
      const Local now = local(x, on);
      const double rounding = 16 * std::numeric_limits<double>::epsilon() *
                              (norm(now.c1) + norm(now.c2) + 2 * std::abs(x[2]));
      if (norm(now.f) <= rounding || (norm(now.f) < 1e-11 * norm(now.c1 - now.c2) && std::abs(dr) < 1e-12 * diagonal_))
        return x;
    }
    return std::nullopt;
  }

  // Initial states of the branches leaving point i.
  std::vector<Branch> branches(std::size_t i) const {
    const auto& us = feet_[i];
    const auto& p = points_.points[i];
    std::vector<Branch> out;
    const Vec2 center{p.center[0], p.center[1]};
    if (us.size() == 1) {
      // End point: step off the osculating disk to a bitangent with feet either side of the foot.
      const double f = us[0].u;
      const On on{us[0].curve, us[0].curve};
      const double min_span = min_span_[on.a];
      for (double delta = 1e-3 * min_span; delta > 1e-9 * min_span; delta /= 4)
        for (int held = 0; held < 2; ++held)
          if (const auto x = step_off(f, delta, held, p.radius, on)) {
            X t = tangent(local(*x, on));
            if (t[1] - t[0] < 0) t = {-t[0], -t[1], -t[2]};
            out.push_back({*x, t, on, 0, 0});
            return out;
          }
      return out;
    }
    // Distance-critical point or junction: one branch per pair of consecutive feet around the disk (both ways for 2
    // feet). On one curve that is their cyclic parameter order; in a region the order of their directions from the
    // centre, since every curve runs counter-clockwise around an inscribed disk where it touches it.
    std::vector<std::size_t> order(us.size());
    std::vector<double> key(us.size());
    for (std::size_t k = 0; k < us.size(); ++k) {
      const Vec2 to = region_ ? evals_[us[k].curve].jet(us[k].u).p - center : Vec2{0, 0};
      order[k] = k;
      key[k] = region_ ? std::atan2(to[1], to[0]) : us[k].u;
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    const std::size_t m = order.size();
    for (std::size_t k = 0; k < (m == 2 ? 1 : m); ++k) {
      const OrientedFoot& f1 = us[order[k]];
      const OrientedFoot& f2 = us[order[(k + 1) % m]];
      const On on{f1.curve, f2.curve};
      const X x{f1.u, f2.u, p.radius};
      const Local l = local(x, on);
      const X t = tangent(l);
      if (m == 2) {
        out.push_back({x, t, on, order[0], order[1]});
        out.push_back({x, {-t[0], -t[1], -t[2]}, on, order[0], order[1]});
        continue;
      }
      // Leave the junction so that the remaining feet come off the disk.
      const Vec2 dc = t[0] * l.a1 + t[2] * l.n1;
      double away = 0;
      for (std::size_t q = 0; q < m; ++q) {
        if (q == k || q == (k + 1) % m) continue;
        const OrientedFoot& f3 = us[order[q]];
        const Vec2 c3 = evals_[f3.curve].jet(f3.u).p;
        away += dot((1 / norm(center - c3)) * (center - c3), dc) - t[2];
      }
      out.push_back({x, away > 0 ? t : X{-t[0], -t[1], -t[2]}, on, order[k], order[(k + 1) % m]});
    }
    return out;
  }

  struct Outcome {
    int to = -1;
    std::vector<std::array<double, 5>> samples;  // oriented feet
    On on;
    Half from_half, to_half;  // its two ends
    std::string problem;
  };

  Outcome run(std::size_t start, Branch b) const {
    Outcome out;
    out.on = b.on;
    const On& on = b.on;
    // The foot moving forward (in the oriented direction) names the end; u1 moves forward when it outruns u2.
    const bool u1_forward = b.t[0] > b.t[1];
    out.from_half = {start, region_ ? (u1_forward ? b.foot1 : b.foot2) : 0};
    const auto& p0 = points_.points[start];
    const Vec2 c0{p0.center[0], p0.center[1]};
    auto push = [&](const X& x, const Vec2& c) { out.samples.push_back({c[0], c[1], x[2], x[0], x[1]}); };
    push(b.x, c0);
    const double min_span = std::min(min_span_[on.a], min_span_[on.b]);
    double h = options_.step * diagonal_;
    X x = b.x, t = b.t;
    int candidate = -1;
    double candidate_distance = 1e300;
    Local l0 = local(x, on);
    for (int step = 0; step < options_.max_steps; ++step) {
      const Vec2 dc = t[0] * l0.a1 + t[2] * l0.n1;
      const double speed = std::max(norm(dc), 1e-12);
      // Never step past a transition point: short edges between close junctions must be resolved.
      double nearest2 = 1e300;
      for (std::size_t i = 0; i < points_.points.size(); ++i)
        if (i != start) {
          const Vec2 to = l0.center - Vec2{points_.points[i].center[0], points_.points[i].center[1]};
          nearest2 = std::min(nearest2, dot(to, to));
        }
      const double nearest = std::sqrt(nearest2);
      double alpha = std::min(h, std::max(0.3 * nearest, options_.min_step * diagonal_)) / speed;
      // Near an end point the center barely moves while the feet race apart: bound the feet's step too.
      alpha = std::min(alpha, 0.05 * min_span / std::max(std::abs(t[0]) + std::abs(t[1]), 1e-12));
      const X pred{x[0] + alpha * t[0], x[1] + alpha * t[1], x[2] + alpha * t[2]};
      auto next = correct(pred, t, on);
      if (!next || next->first[2] <= 0) {
        h /= 2;
        if (h < options_.min_step * diagonal_) {
          // Near an end point the bitangent locus folds: arriving feet close together end the branch there.
          const int end = arrival(x, l0, on, start, 100 * options_.step * diagonal_,
                                  {0.01 * period(on.a), 0.01 * period(on.b)});
          if (end >= 0 && points_.points[end].type == PointType::end) return finish(out, end, u1_forward);
          out.problem = "the corrector failed";
          return out;
        }
        continue;
      }
      const Local& l = next->second;
      X tn = tangent(l);
      if (tn[0] * t[0] + tn[1] * t[1] + tn[2] * t[2] < 0) tn = {-tn[0], -tn[1], -tn[2]};
      const X previous = x;
      x = next->first;
      t = tn;
      push(x, l.center);
      h = std::min(h * 1.5, options_.step * diagonal_);
      // Arrival: the distance to a matching point reaches its minimum.
      const double moved = std::max(norm(l.center - l0.center), 1e-9 * diagonal_);
      const double foot_moved = std::abs(x[0] - previous[0]) + std::abs(x[1] - previous[1]);
      const double foot_step = std::min(4 * foot_moved, 0.05 * min_span);
      const int at = arrival(x, l, on, start, moved,
                             {foot_step + 1e-9 * period(on.a), foot_step + 1e-9 * period(on.b)});
      if (at >= 0) {
        const double d = norm(l.center - Vec2{points_.points[at].center[0], points_.points[at].center[1]});
        if (at == candidate && d > candidate_distance) return finish(out, at, u1_forward);
        candidate = at;
        candidate_distance = d;
      } else if (candidate >= 0) {
        return finish(out, candidate, u1_forward);
      }
      if (step % 8 == 0 && !inscribed(x, l)) {
        out.problem = "the disk stopped being inscribed near (" + std::to_string(l.center[0]) + ", " +
                      std::to_string(l.center[1]) + ") with no transition point there";
        return out;
      }
      l0 = l;
    }
    out.problem = "no transition point reached within the step limit";
    return out;
  }

  Outcome finish(Outcome out, int at, bool u1_forward) const {
    // Drop the samples past the closest approach and end exactly on the point.
    const Vec2 c{points_.points[at].center[0], points_.points[at].center[1]};
    while (out.samples.size() > 2) {
      const auto& last = out.samples.back();
      const auto& prev = out.samples[out.samples.size() - 2];
      if (norm(Vec2{last[0], last[1]} - c) < norm(Vec2{prev[0], prev[1]} - c)) break;
      out.samples.pop_back();
    }
    const auto last = out.samples.back();
    out.samples.push_back({c[0], c[1], points_.points[at].radius, last[3], last[4]});
    out.to = at;
    // The foot that moved forward arrives from behind its foot there; the other one leaves the point forward.
    const int foot = u1_forward ? nearest_foot(static_cast<std::size_t>(at), out.on.b, last[4])
                                : nearest_foot(static_cast<std::size_t>(at), out.on.a, last[3]);
    out.to_half = {static_cast<std::size_t>(at), region_ ? static_cast<std::size_t>(std::max(foot, 0)) : 0};
    return out;
  }

 private:
  std::vector<CurveEvaluator> evals_;
  const MedialResult& points_;
  double diagonal_;
  TraceOptions options_;
  std::vector<std::vector<OrientedFoot>> feet_;  // per point, its feet in the oriented curves' parameters
  bool region_;
  std::vector<Vec2> samples_;
  // Runs of 48 consecutive samples (one span's) with a circle around each, so the disk test skips whole runs.
  struct Chunk {
    Vec2 centre;
    double radius;
    std::size_t begin, end;
  };
  std::vector<Chunk> chunks_;
  std::vector<double> min_span_;  // per curve, its shortest span
};

// One oriented curve the tracer follows: its parameter u is (reversal_sum - u) in the input when reversed.
struct TracedCurve {
  const BSplineCurve<double>* oriented;
  bool reversed;
  double reversal_sum;
};

// The medial curves of `result` (feet in the curves' input parametrization, centres in the curves' frame); on one
// curve every foot is on it, in a region a foot's `curve` indexes `curves`.
TraceReport trace(const std::vector<TracedCurve>& curves, double diagonal, MedialResult& result,
                  const TraceOptions& options) {
  const bool region = curves.size() > 1;
  auto to_ccw = [&](std::size_t c, double u) { return curves[c].reversed ? curves[c].reversal_sum - u : u; };
  std::vector<std::vector<OrientedFoot>> feet(result.points.size());
  for (std::size_t i = 0; i < result.points.size(); ++i)
    for (const auto& f : result.points[i].feet) {
      const std::size_t c = region ? static_cast<std::size_t>(f.curve) : 0;
      feet[i].push_back({c, to_ccw(c, f.u)});
    }
  std::vector<const BSplineCurve<double>*> oriented;
  for (const auto& c : curves) oriented.push_back(c.oriented);
  const Tracer tracer(oriented, result, feet, diagonal, options);
  std::vector<CurveEvaluator> evals;
  for (const auto& c : curves) evals.emplace_back(*c.oriented);

  TraceReport report;
  // A medial curve is known by its two ends; on one curve (a tree) by its two points alone.
  using Key = std::pair<Half, Half>;
  std::map<Key, MedialEdge> edges;
  std::map<Key, std::array<bool, 2>> traced_from;  // from the lower / higher end
  std::vector<int> arrived(result.points.size(), 0);
  std::vector<std::vector<std::string>> lost(result.points.size());
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    const auto starts = tracer.branches(i);
    // One branch per foot: 1 at an end point, 2 at a distance-critical point, 3 (or more) at a junction.
    const std::size_t expected = result.points[i].feet.size();
    for (std::size_t missing = starts.size(); missing < expected; ++missing)
      lost[i].push_back("no bitangent disk found to leave it by");
    report.branches += static_cast<int>(std::max(expected, starts.size()));
    for (const auto& branch : starts) {
      const auto outcome = tracer.run(i, branch);
      if (outcome.to < 0) {
        lost[i].push_back(outcome.problem);
        continue;
      }
      ++arrived[i];
      const std::size_t j = static_cast<std::size_t>(outcome.to);
      const Key key = std::minmax(outcome.from_half, outcome.to_half);
      traced_from[key][outcome.from_half == key.first ? 0 : 1] = true;
      if (edges.count(key)) continue;  // the same medial curve traced from its other end
      MedialEdge e{result.points[i].id, result.points[j].id, {}};
      e.curves = {static_cast<int>(outcome.on.a), static_cast<int>(outcome.on.b)};
      for (auto s : outcome.samples) {
        s[3] = to_ccw(outcome.on.a, evals[outcome.on.a].wrap(s[3]));
        s[4] = to_ccw(outcome.on.b, evals[outcome.on.b].wrap(s[4]));
        e.samples.push_back(s);
      }
      edges[key] = std::move(e);
    }
  }
  // A branch lost from its own point (near an end point of a nearly circular curve the bitangent locus is flat to
  // rounding: no step off it converges) is accounted for by the medial curve traced into the point from its other
  // end: when the point's edges traced from itself are as many as its arrived branches (no two reached the same
  // end) and those traced only from the other end exactly as many as its lost branches.
  std::vector<int> own(result.points.size(), 0), foreign(result.points.size(), 0);
  std::vector<std::vector<std::string>> from_other(result.points.size());
  for (const auto& [key, by] : traced_from)
    for (int side = 0; side < 2; ++side) {
      const std::size_t at = side == 0 ? key.first.first : key.second.first;
      const std::size_t other = side == 0 ? key.second.first : key.first.first;
      if (by[side]) ++own[at];
      else ++foreign[at], from_other[at].push_back(result.points[other].id);
    }
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    report.arrived += arrived[i];
    const bool covered = !lost[i].empty() && own[i] == arrived[i] && foreign[i] == static_cast<int>(lost[i].size());
    std::string by;
    if (covered) {
      report.covered += static_cast<int>(lost[i].size());
      for (const auto& id : from_other[i]) by += (by.empty() ? " (accounted for by the curve traced from " : ", ") + id;
      by += ")";
    }
    for (const auto& why : lost[i]) report.lost.push_back("a branch of " + result.points[i].id + ": " + why + by);
  }
  result.edges.clear();
  for (auto& [key, e] : edges) result.edges.push_back(std::move(e));
  return report;
}

}  // namespace

TraceReport trace_medial_edges(const FastCurve& curve, MedialResult& result, const TraceOptions& options) {
  return trace({{&curve.oriented, curve.reversed, curve.reversal_sum}}, curve.diagonal, result, options);
}

TraceReport trace_medial_edges(const FastRegion& region, MedialResult& result, const TraceOptions& options) {
  // Traced in the shared unit frame: one point map for every curve, a parameter map per curve.
  const FastCurve& outer = region.outer();
  MedialResult unit = result;
  for (auto& p : unit.points) {
    p.center = outer.to_unit.point(p.center);
    p.radius = outer.to_unit.scale * p.radius;
    for (auto& f : p.feet) {
      if (f.curve < 0 || static_cast<std::size_t>(f.curve) >= region.curves.size())
        throw InputError(region.origin + ": point " + p.id + " has a foot on curve " + std::to_string(f.curve) +
                         "; the region has " + std::to_string(region.curves.size()) + " curves");
      f.u = region.curves[static_cast<std::size_t>(f.curve)].to_unit.parameter(f.u);
      f.point = outer.to_unit.point(f.point);
    }
  }
  std::vector<TracedCurve> curves;
  for (const auto& c : region.curves) curves.push_back({&c.unit_oriented, c.reversed, c.unit_reversal_sum});
  const TraceReport report = trace(curves, outer.unit_diagonal, unit, options);
  result.edges = std::move(unit.edges);
  for (auto& e : result.edges)
    for (auto& s : e.samples) {
      const Vec2 c = outer.to_input.point({s[0], s[1]});
      s = {c[0], c[1], outer.to_input.scale * s[2],
           region.curves[static_cast<std::size_t>(e.curves[0])].to_input.parameter(s[3]),
           region.curves[static_cast<std::size_t>(e.curves[1])].to_input.parameter(s[4])};
    }
  return report;
}

}  // namespace gsm
