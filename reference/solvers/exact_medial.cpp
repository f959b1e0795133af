#include "reference/solvers/exact_medial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "reference/solvers/distance_critical.hpp"
#include "reference/solvers/end_points.hpp"
#include "reference/core/input_error.hpp"
#include "reference/solvers/junctions.hpp"
#include "reference/certification/maximality.hpp"

namespace gsm {

// No NaN or inf in any double of a result: a degenerate point without a finite estimate gets a finite
// representative (center: centroid of its finite feet, else 0; radius: mean distance to those feet, else 0).
// Certified points are finite by construction (enclosures of bounded boxes); they are checked all the same.
void make_finite(TransitionPoint& p) {
  auto fin = [](const Vec2& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); };
  double sx = 0, sy = 0;
  int k = 0;
  for (auto& f : p.feet) {
    if (!std::isfinite(f.u)) f.u = 0;
    if (!fin(f.point)) {
      f.point = {0, 0};
      continue;
    }
    sx += f.point[0];
    sy += f.point[1];
    ++k;
  }
  bool changed = false;
  if (!fin(p.center)) {
    p.center = k > 0 ? Vec2{sx / k, sy / k} : Vec2{0, 0};
    changed = true;
  }
  if (!std::isfinite(p.radius) || changed) {
    double r = 0;
    for (const auto& f : p.feet) r += std::hypot(f.point[0] - p.center[0], f.point[1] - p.center[1]);
    p.radius = k > 0 ? r / k : 0;
    if (!std::isfinite(p.radius)) p.radius = 0;
    changed = true;
  }
  if (changed && p.status == Status::certified) {  // never expected: refuse to call a non-finite estimate certified
    p.status = Status::degenerate;
    p.reason = "double estimate not finite";
  }
  if (changed && p.reason.find("finite representative") == std::string::npos)
    p.reason += " (no finite estimate of the disk: center and radius are a finite representative from the feet)";
}


namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Precision {
  int digits = 30;        // target: width <= 10^-digits x diagonal
  mpfr_prec_t bits = 0;   // MPFI working precision
  int print_digits = 0;   // significant digits of the decimal endpoints
  double rel() const { return std::pow(10.0, -digits); }
};

DecimalInterval decimal(const Mp& a, int digits) { return {decimal_down(a, digits), decimal_up(a, digits)}; }

// Krawczyk iterations in MPFI starting from a box known to hold exactly one root: K(X) ∩ X always holds it.
template <int N, class Sys>
bool tighten(RootRecord& r, Sys&& sys, double target, ExactStats& st, const ExactLimits& limits) {
  Box<Mp, N> X;
  for (int i = 0; i < N; ++i) X[i] = Mp(r.K[i], MpPrecision::bits());  // at the working precision
  for (long it = 0; it < limits.tightening_iterations; ++it) {
    double w = 0;
    for (int i = 0; i < N; ++i) w = std::max(w, width(X[i]));
    if (w <= target) break;
    ++st.tightening_iterations;
    const auto k = krawczyk_step<Mp, N>(X, sys);
    if (k.status == KStatus::excluded) return false;  // impossible for a proven root: refuse to guess
    double w2 = 0;
    for (int i = 0; i < N; ++i) w2 = std::max(w2, width(k.K[i]));
    X = k.K;
    if (!(w2 < 0.5 * w) && it > 2) break;  // no more progress at this precision
  }
  for (int i = 0; i < N; ++i) {
    r.K[i] = X[i];
    r.K_out[i] = to_ivl(X[i]);
  }
  return true;
}

// A degenerate cluster with an interval enclosure of its possible disks (valid when `disk`).
struct DegCluster {
  PointType type;
  std::vector<Ivl> w;
  std::string reason;
  bool disk = false;
  Ivl cx{0.0}, cy{0.0}, r{0.0};
  int merged = 1;
  Vec2 approx{};        // the cluster's own plain-double estimate of its center and radius (before merging)
  double approx_r = 0;
  bool one_disk = true; // the merged enclosure is tight (<= 2% of the diagonal)
};

// Center and radius enclosures of every candidate disk of a box: DC feet (disk = the feet's diametral circle),
// junction feet (r from the pair radii |d|^2 / (2 <d, N̂i>), center Ci + r N̂i for every foot).
bool disk_enclosure(SolverContext& ctx, DegCluster& c) {
  const UpwardRounding upward;
  std::vector<CurvePoint<Ivl>> f;
  for (const Ivl& w : c.w) f.push_back(eval_point(ctx.ivl, w));
  auto finite = [](const Ivl& a) { return std::isfinite(a.inf()) && std::isfinite(a.sup()); };
  if (f.size() == 2) {
    const Ivl half(0.5);
    c.cx = (f[0].x + f[1].x) * half;
    c.cy = (f[0].y + f[1].y) * half;
    c.r = sqrt(sqr(f[1].x - f[0].x) + sqr(f[1].y - f[0].y)) * half;
  } else if (f.size() == 3) {
    Ivl R(0.0, ctx.rmax);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i == j) continue;
        const Ivl dx = f[j].x - f[i].x, dy = f[j].y - f[i].y;
        const Ivl len = sqrt(sqr(f[i].tx) + sqr(f[i].ty));
        const Ivl s = (dy * f[i].tx - dx * f[i].ty) / len;  // <d, N̂i>
        if (!(lower(s) > 0)) continue;
        if (!intersect(R, (sqr(dx) + sqr(dy)) / (Ivl(2.0) * s), R)) return false;
      }
    for (int i = 0; i < 3; ++i) {
      const Ivl len = sqrt(sqr(f[i].tx) + sqr(f[i].ty));
      const Ivl x = f[i].x - R * f[i].ty / len, y = f[i].y + R * f[i].tx / len;
      if (i == 0) {
        c.cx = x;
        c.cy = y;
      } else if (!intersect(c.cx, x, c.cx) || !intersect(c.cy, y, c.cy)) {
        return false;
      }
    }
    c.r = R;
  } else {
    return false;
  }
  if (!finite(c.cx) || !finite(c.cy) || !finite(c.r)) return false;
  // A whole-shape enclosure says nothing: such a cluster stays on its own.
  const double tol = 0.25 * ctx.diagonal;
  return width(c.cx) <= tol && width(c.cy) <= tol && width(c.r) <= tol;
}

// How a foot's parameter w becomes its curve's input parameter, per boundary curve (all in the unit frame): the
// curve's own parameter (reversed when its input ran the other way), shifted by whole periods into
// [t_first, t_first + period), then mapped exactly onto the outer curve's knot map (u -> offset + scale u; the
// identity for the outer curve itself), which the result's map to the input then undoes.
struct CurveParameters {
  bool reversed = false;
  Rational reversal_sum, period;
  double t_first = 0;
  bool outer = true;
  Rational offset = 0, scale = 1;
};

struct Assembler {
  const std::vector<CurveParameters>& curves;
  SolverContext& ctx;
  const UnitFrame& to_input;  // for coordinates in messages only
  Precision prec{};
  MedialResult result{};
  // Tightened proofs kept so far, per system. Proofs from overlapping search boxes may prove one root twice; the
  // searches drop most such pairs, and this catches the rest once the K boxes are tight.
  std::vector<RootRecord> proven_dc{}, proven_jn{};

  enum class Proof { first, duplicate, unseparated };
  Proof classify(std::vector<RootRecord>& proven, const RootRecord& root) {
    for (const auto& other : proven) {
      const ProofRelation rel = relation(root, other, ctx.ex.layout);
      if (rel == ProofRelation::same_root) {
        ++ctx.stats.duplicate_roots;
        return Proof::duplicate;
      }
      if (rel == ProofRelation::unseparated) return Proof::unseparated;
    }
    proven.push_back(root);
    return Proof::first;
  }
  static constexpr const char* unseparated_reason =
      "two Krawczyk proofs whose tightened enclosures overlap without either lying inside the other's proof box "
      "(one root on the edge of a box, or two roots closer than the enclosures)";
  int curve_of(const Mp& w) const { return ctx.ex.layout.curve_of(mid(w)); }
  int curve_of(const Ivl& w) const { return ctx.ex.layout.curve_of(mid(w)); }
  // Curve c's own (input-orientation) parameter of w, in its period [t0, t0 + T) (the same for a reversed curve:
  // t0 + tn - [t0, tn] = [t0, tn]).
  Mp input_u(const Mp& w, const CurveParameters& c) {
    Mp u = parameter_u<Mp>(ctx.ex, w, [](const Rational& q) { return Mp::of(q); });
    if (c.reversed) u = Mp::of(c.reversal_sum) - u;
    const Mp T = Mp::of(c.period);
    for (int guard = 0; guard < 4 && mid(u) < c.t_first; ++guard) u = u + T;
    for (int guard = 0; guard < 4 && mid(u) >= c.t_first + to_double(c.period); ++guard) u = u - T;
    return u;
  }
  static Mp on_outer_knots(const Mp& u, const CurveParameters& c) {
    return c.outer ? u : Mp::of(c.offset) + Mp::of(c.scale) * u;
  }
  static Ivl on_outer_knots(const Ivl& u, const CurveParameters& c) {
    return c.outer ? u : ivl_of(c.offset) + ivl_of(c.scale) * u;
  }

  void fill(TransitionPoint& p, const Mp& cx, const Mp& cy, const Mp& r, const std::vector<Mp>& feet_w,
            const std::vector<CurvePoint<Mp>>& feet_p) {
    p.center = {mid(cx), mid(cy)};
    p.radius = mid(r);
    Enclosure e;
    e.center = {decimal(cx, prec.print_digits), decimal(cy, prec.print_digits)};
    e.radius = decimal(r, prec.print_digits);
    std::vector<std::tuple<int, double, std::size_t>> order;
    std::vector<Mp> us;
    for (std::size_t i = 0; i < feet_w.size(); ++i) {
      const int c = curve_of(feet_w[i]);
      us.push_back(input_u(feet_w[i], curves[static_cast<std::size_t>(c)]));
      order.push_back({c, mid(us.back()), i});
    }
    std::sort(order.begin(), order.end());
    for (auto [c, um, i] : order) {
      const CurveParameters& cp = curves[static_cast<std::size_t>(c)];
      // Feet are reported in [t0, t0 + T): an enclosure straddling t0 keeps its (valid) endpoints, and the
      // reported double is clamped into the half-open period (t0 lies inside the enclosure then).
      if (um < cp.t_first) um = cp.t_first;
      if (!cp.outer) um = to_double(cp.offset) + to_double(cp.scale) * um;
      p.feet.push_back({um, {mid(feet_p[i].x), mid(feet_p[i].y)}, c});
      e.feet.push_back({decimal(on_outer_knots(us[i], cp), prec.print_digits),
                        {decimal(feet_p[i].x, prec.print_digits), decimal(feet_p[i].y, prec.print_digits)}});
    }
    p.enclosure = e;
  }

  void log(const TransitionPoint& p, const char* stage, ExplainOutcome o, const std::string& reason) {
    if (!ctx.explain) return;
    ExplainRecord r;
    r.stage = stage;
    r.outcome = o;
    r.reason = reason;
    r.center = p.center;
    r.radius = p.radius;
    for (const auto& f : p.feet) r.feet.push_back(f.u);
    ctx.explain->add(std::move(r));
  }
  // Pushes a final point and logs it.
  void keep(TransitionPoint& p, const char* stage, const std::string& certificate) {
    log(p, stage, p.status == Status::certified ? ExplainOutcome::certified : ExplainOutcome::degenerate,
        p.status == Status::certified ? certificate : p.reason);
    result.points.push_back(p);
  }

  // Counts a maximality verdict and applies it: false when the point is rejected (logged, not kept); an undecided
  // verdict makes p degenerate with its reason.
  bool settle_maximality(TransitionPoint& p, const char* stage, const MaximalityResult& m, const std::string& rejected) {
    if (m.status == Maximality::not_maximal) {
      ++ctx.stats.maximality_rejected;
      log(p, stage, ExplainOutcome::rejected, rejected + m.reason);
      return false;
    }
    if (m.status == Maximality::undecided) {
      ++ctx.stats.maximality_undecided;
      p.status = Status::degenerate;
      p.reason = m.reason;
    } else {
      ++ctx.stats.maximality_certified;
    }
    return true;
  }

  // ------------------------------------------------------------ distance-critical points
  void distance_critical(RootRecord root) {
    const MpPrecision scope(prec.bits);
    const CurveTable<Mp>& tab = ctx.mp_table(prec.bits);
    auto sys = [&](const Box<Mp, 2>& B, Box<Mp, 2>& F, IMat<Mp, 2>* J) { dc_system<Mp>(tab, B, F, J); };
    TransitionPoint p;
    p.type = PointType::distance_critical;
    const double target = prec.rel() * 1e-3;
    if (!tighten<2>(root, sys, target, ctx.stats, ctx.limits)) return degenerate_dc(root, "tightening failed");
    switch (classify(proven_dc, root)) {
      case Proof::duplicate: return;
      case Proof::unseparated: return degenerate_dc(root, unseparated_reason);
      case Proof::first: break;
    }
    const CurvePoint2<Mp> a = eval_point2(tab, root.K[0]), b = eval_point2(tab, root.K[1]);
    const Mp half(0.5);
    const Mp cx = (a.x + b.x) * half, cy = (a.y + b.y) * half;
    const Mp dx = b.x - a.x, dy = b.y - a.y;
    const Mp r2 = (sqr(dx) + sqr(dy)) * Mp(0.25);
    const Mp r = sqrt(r2);
    const Mp s1 = dy * a.tx - dx * a.ty, s2 = dx * b.ty - dy * b.tx;
    const std::vector<CurvePoint<Mp>> fp{{a.x, a.y, a.tx, a.ty}, {b.x, b.y, b.tx, b.ty}};
    fill(p, cx, cy, r, {root.K[0], root.K[1]}, fp);
    const char* stage = "distance-critical";
    if (upper(s1) <= 0 || upper(s2) <= 0) {  // the disk is outside: not a medial point
      log(p, stage, ExplainOutcome::rejected, "Krawczyk-proven root, but the disk is on the wrong (outer) side");
      return;
    }
    if (lower(s1) <= 0 || lower(s2) <= 0) {
      p.status = Status::degenerate;
      p.reason = "cannot decide on which side of the curve the disk lies";
      keep(p, stage, "");
      return;
    }
    const MaximalityResult m =
        certify_contact_disk(ctx, to_ivl(cx), to_ivl(cy), to_ivl(r2), {to_ivl(root.K[0]), to_ivl(root.K[1])});
    if (!settle_maximality(p, stage, m, "Krawczyk-proven root, not maximal: ")) return;
    if (p.status == Status::degenerate) {
      keep(p, stage, "");
      return;
    }
    // Role from the local model: S = sum κi / (1 - r κi).
    Mp S(0.0);
    for (const CurvePoint2<Mp>* f : {&a, &b}) {
      const Mp kappa = curvature(*f);
      const Mp q = Mp(1.0) - r * kappa;
      if (lower(q) <= 0) {
        p.status = Status::degenerate;
        p.reason = "1 - r κ is not certainly positive at a foot (the disk is not smaller than osculating)";
        keep(p, stage, "");
        return;
      }
      S = S + kappa / q;
    }
    if (lower(S) > 0) p.role = Role::sink;
    else if (upper(S) < 0) p.role = Role::source;
    else {
      p.status = Status::degenerate;
      p.reason = "role undecided: S = κ1/(1 - rκ1) + κ2/(1 - rκ2) not separable from 0 (radius critical to higher order)";
    }
    keep(p, stage,
         std::string("Krawczyk: exactly one root; inner side; maximality certified (convex zones at the feet, no curve "
                     "point inside elsewhere); role ") +
             (p.role ? to_string(*p.role) : "?"));
  }

  // The foot intervals of a root's box (a junction's box also holds its radius).
  static std::vector<Ivl> feet_of(const RootRecord& root) {
    return {root.K_out.begin(), root.K_out.begin() + root.feet};
  }

  void degenerate_dc(const RootRecord& root, const std::string& reason) {
    TransitionPoint p;
    p.type = PointType::distance_critical;
    approximate(p, feet_of(root));
    p.status = Status::degenerate;
    p.reason = reason;
    keep(p, "distance-critical", "");
  }

  // Plain-double description of a degenerate box (center: midpoint of the feet pair / circumcenter), marked
  // approximate, with the box as its enclosure: feet in the box's parameter intervals, centre and radius bounding
  // every disk the box admits (when that bound is finite and tighter than the shape).
  void approximate(TransitionPoint& p, const std::vector<Ivl>& w, const DegCluster* known_disk = nullptr) {
    p.approximate = true;
    struct FootBox {
      Foot foot;
      Ivl u, x, y;
    };
    std::vector<FootBox> feet;
    std::vector<std::array<Ivl, 2>> at_mid;
    {
      // Interval evaluation under upward rounding; the plain-double description below is rounded to nearest.
      const UpwardRounding upward;
      for (std::size_t i = 0; i < w.size(); ++i) {
        Ivl x, y;
        eval_position(ctx.ivl, mid_point(w[i]), x, y);
        at_mid.push_back({x, y});
        const int c = curve_of(w[i]);
        const CurveParameters& cp = curves[static_cast<std::size_t>(c)];
        const double T = to_double(cp.period);
        Ivl u = parameter_u<Ivl>(ctx.ex, w[i], [](const Rational& q) { return ivl_of(q); });
        if (cp.reversed) u = ivl_of(cp.reversal_sum) - u;
        for (int guard = 0; guard < 4 && mid(u) < cp.t_first; ++guard) u = u + Ivl(T);
        for (int guard = 0; guard < 4 && mid(u) >= cp.t_first + T; ++guard) u = u - Ivl(T);
        Ivl bx, by;
        eval_position(ctx.ivl, w[i], bx, by);
        FootBox f{{}, u, bx, by};
        f.foot.curve = c;
        feet.push_back(f);
      }
    }
    std::vector<std::array<double, 2>> pts;
    for (std::size_t i = 0; i < w.size(); ++i) {
      pts.push_back({mid(at_mid[i][0]), mid(at_mid[i][1])});
      const CurveParameters& cp = curves[static_cast<std::size_t>(feet[i].foot.curve)];
      feet[i].foot.u = std::max(mid(feet[i].u), cp.t_first);
      feet[i].foot.point = pts.back();
      if (!cp.outer) {
        {
          const UpwardRounding upward;
          feet[i].u = on_outer_knots(feet[i].u, cp);
        }
        feet[i].foot.u = to_double(cp.offset) + to_double(cp.scale) * feet[i].foot.u;
      }
    }
    std::sort(feet.begin(), feet.end(), [](const FootBox& a, const FootBox& b) {
      return std::make_pair(a.foot.curve, a.foot.u) < std::make_pair(b.foot.curve, b.foot.u);
    });
    for (const auto& f : feet) p.feet.push_back(f.foot);
    if (pts.size() == 2) {
      p.center = {(pts[0][0] + pts[1][0]) / 2, (pts[0][1] + pts[1][1]) / 2};
      p.radius = std::hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]) / 2;
    } else if (pts.size() == 3) {
      const double ax = pts[0][0], ay = pts[0][1], bx = pts[1][0], by = pts[1][1], cx = pts[2][0], cy = pts[2][1];
      const double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
      const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
      p.center = {(a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / d,
                  (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d};
      p.radius = std::hypot(ax - p.center[0], ay - p.center[1]);
    }
    make_finite(p);
    DegCluster disk{p.type, w, ""};
    if (known_disk && known_disk->disk) disk = *known_disk;
    else if (!disk_enclosure(ctx, disk)) return;
    auto decimal_of = [](const Ivl& v) {
      return DecimalInterval{to_decimal_down(Rational(v.inf()), 17), to_decimal_up(Rational(v.sup()), 17)};
    };
    Enclosure e;
    e.center = {decimal_of(disk.cx), decimal_of(disk.cy)};
    e.radius = decimal_of(Ivl(std::max(0.0, disk.r.inf()), disk.r.sup()));
    for (const auto& f : feet) {
      if (!std::isfinite(f.u.inf()) || !std::isfinite(f.u.sup()) || !std::isfinite(f.x.inf()) ||
          !std::isfinite(f.x.sup()) || !std::isfinite(f.y.inf()) || !std::isfinite(f.y.sup()))
        return;
      e.feet.push_back({decimal_of(f.u), {decimal_of(f.x), decimal_of(f.y)}});
    }
    p.enclosure = e;
  }

  // ------------------------------------------------------------ junctions
  void junction(RootRecord root) {
    const MpPrecision scope(prec.bits);
    const CurveTable<Mp>& tab = ctx.mp_table(prec.bits);
    auto sys = [&](const Box<Mp, 4>& B, Box<Mp, 4>& F, IMat<Mp, 4>* J) { junction_system<Mp>(tab, B, F, J); };
    TransitionPoint p;
    p.type = PointType::junction;
    const double target = prec.rel() * 1e-3;
    if (!tighten<4>(root, sys, target, ctx.stats, ctx.limits)) {
      approximate(p, feet_of(root));
      p.status = Status::degenerate;
      p.reason = "tightening failed";
      result.points.push_back(p);
      return;
    }
    switch (classify(proven_jn, root)) {
      case Proof::duplicate: return;
      case Proof::unseparated:
        approximate(p, feet_of(root));
        p.status = Status::degenerate;
        p.reason = unseparated_reason;
        keep(p, "junction", "");
        return;
      case Proof::first: break;
    }
    const Mp& r = root.K[3];
    std::vector<CurvePoint<Mp>> fp;
    Mp cx, cy;
    for (int i = 0; i < 3; ++i) {
      const CurvePoint<Mp> f = eval_point(tab, root.K[i]);
      const Mp len = sqrt(sqr(f.tx) + sqr(f.ty));
      const Mp x = f.x - r * f.ty / len, y = f.y + r * f.tx / len;  // each encloses the center
      if (i == 0) {
        cx = x;
        cy = y;
      } else {
        Mp t;
        if (intersect(cx, x, t)) cx = t;
        if (intersect(cy, y, t)) cy = t;
      }
      fp.push_back(f);
    }
    fill(p, cx, cy, r, {root.K[0], root.K[1], root.K[2]}, fp);
    const char* stage = "junction";
    if (upper(r) <= 0) {
      log(p, stage, ExplainOutcome::rejected, "Krawczyk-proven root with a radius <= 0 (disk on the wrong side)");
      return;
    }
    if (lower(r) <= 0) {
      p.status = Status::degenerate;
      p.reason = "radius not certainly positive";
      keep(p, stage, "");
      return;
    }
    const MaximalityResult m = certify_contact_disk(ctx, to_ivl(cx), to_ivl(cy), to_ivl(sqr(r)),
                                                    {to_ivl(root.K[0]), to_ivl(root.K[1]), to_ivl(root.K[2])});
    if (!settle_maximality(p, stage, m, "Krawczyk-proven root, not maximal: ")) return;
    keep(p, stage,
         "Krawczyk: exactly one root (w1, w2, w3, r); maximality certified (convex zones at the feet, no curve point "
         "inside elsewhere)");
  }

  // ------------------------------------------------------------ end points
  void end_point(EndPointCandidate cand) {
    const MpPrecision scope(prec.bits);
    const CurveTable<Mp>& tab = ctx.mp_table(prec.bits);
    TransitionPoint p;
    p.type = PointType::end;
    p.kind = cand.kind;
    const int j = static_cast<int>(cand.span);
    if (cand.s.lo != cand.s.hi) refine(cand, Rational(mpz_class(1), mpz_class(1) << static_cast<unsigned>(prec.bits - 8)));
    const Rational w_span(static_cast<long>(ctx.ex.layout.w_of_span(j)));
    const Mp w = Mp::of(w_span + cand.s.lo, w_span + cand.s.hi);
    // Evaluate on the candidate's own span: at a knot where degree 2 has a curvature jump, the osculating circle is
    // the one of the side the curvature maximum is reached from (eval_point2 at an integer w takes the right side).
    const Mp s = Mp::of(cand.s.lo, cand.s.hi);
    const CurvePoint2<Mp> f{horner(tab.pos[j][0], s), horner(tab.pos[j][1], s), horner(tab.du[j][0], s),
                            horner(tab.du[j][1], s),  horner(tab.duu[j][0], s), horner(tab.duu[j][1], s)};
    const Mp sp2 = sqr(f.tx) + sqr(f.ty);
    const Mp cr = f.tx * f.ay - f.ty * f.ax;
    const Mp k = sp2 / cr;
    const Mp cx = f.x - f.ty * k, cy = f.y + f.tx * k;
    const Mp rho2 = sqr(sp2) * sp2 / sqr(cr);
    const Mp rho = sp2 * sqrt(sp2) / cr;
    fill(p, cx, cy, rho, {w}, {{f.x, f.y, f.tx, f.ty}});
    if (cand.degenerate) {
      // Still drop it when the disk is certainly not maximal.
      const MaximalityResult m = certify_outside(ctx, to_ivl(cx), to_ivl(cy), to_ivl(rho2), {to_ivl(w + Mp(-1e-3, 1e-3))});
      if (m.status == Maximality::not_maximal) {
        log(p, "end point", ExplainOutcome::rejected, "osculating disk not maximal: " + m.reason);
        return;
      }
      p.status = Status::degenerate;
      p.reason = cand.reason;
      keep(p, "end point", "");
      return;
    }
    Rational wl, wh;
    std::string why;
    if (!end_point_zone(ctx.ex, j, cand.s, wl, wh, why)) {
      const MaximalityResult m = certify_outside(ctx, to_ivl(cx), to_ivl(cy), to_ivl(rho2), {to_ivl(w + Mp(-1e-3, 1e-3))});
      if (m.status == Maximality::not_maximal) {
        log(p, "end point", ExplainOutcome::rejected, "osculating disk not maximal: " + m.reason);
        return;
      }
      p.status = Status::degenerate;
      p.reason = why;
      keep(p, "end point", "");
      return;
    }
    const Ivl zone(to_double_up(wl), to_double_down(wh));  // inward: stays inside the proven stretch
    const MaximalityResult m = certify_outside(ctx, to_ivl(cx), to_ivl(cy), to_ivl(rho2), {zone});
    if (!settle_maximality(p, "end point", m, "curvature maximum, but the osculating disk is not maximal: ")) return;
    keep(p, "end point",
         "exact curvature maximum (Sturm); Tait–Kneser zone around the foot, no curve point inside the osculating disk "
         "elsewhere");
  }
};

// Feet of a box sorted by their midpoints reduced to their curves' spans (called under upward rounding).
std::vector<Ivl> sorted_feet(const std::vector<Ivl>& w, const SpanLayout& layout) {
  std::vector<Ivl> f = w;
  for (Ivl& x : f) {
    const std::size_t c = static_cast<std::size_t>(layout.curve_of(mid(x)));
    const double n = layout.count[c], offset = static_cast<double>(layout.offset[c]);
    x = x - Ivl(std::floor((mid(x) - offset) / n) * n);
  }
  std::sort(f.begin(), f.end(), [](const Ivl& a, const Ivl& b) { return a.inf() < b.inf(); });
  return f;
}
// The gap between two foot intervals the shorter way around their curve (feet on two curves: the plain gap).
double cyclic_gap(const Ivl& a, const Ivl& b, const SpanLayout& layout) {
  double best = INFINITY;
  const bool same = layout.same_curve(mid(a), mid(b));
  const int n = layout.period_at(mid(a));
  for (int k = same ? -1 : 0; k <= (same ? 1 : 0); ++k) {
    const double s = static_cast<double>(k) * n;
    const double gap = std::max(b.inf() + s - a.sup(), a.inf() - (b.sup() + s));
    best = std::min(best, std::max(gap, 0.0));
  }
  return best;
}
// Two undecided boxes are connected when, for some cyclic matching of their sorted feet, every pair of foot
// intervals overlaps or nearly touches (gap <= half the wider one).
bool connected(const std::vector<Ivl>& a, const std::vector<Ivl>& b, const SpanLayout& n) {
  if (a.size() != b.size()) return false;
  const std::size_t k = a.size();
  for (std::size_t rot = 0; rot < k; ++rot) {
    bool ok = true;
    for (std::size_t i = 0; i < k && ok; ++i) {
      const Ivl& x = a[i];
      const Ivl& y = b[(i + rot) % k];
      ok = cyclic_gap(x, y, n) <= 0.5 * std::max(width(x), width(y));
    }
    if (ok) return true;
  }
  return false;
}

// Merges connected undecided boxes into one per cluster: one degenerate point per unresolved configuration.
std::vector<DegenerateBox> cluster_degenerate(const std::vector<DegenerateBox>& boxes, const SpanLayout& n) {
  const UpwardRounding upward;  // feet reduced and hulled as intervals; the gaps only steer the grouping
  const std::size_t m = boxes.size();
  std::vector<std::size_t> parent(m);
  for (std::size_t i = 0; i < m; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::vector<Ivl>> feet;
  for (const auto& b : boxes) feet.push_back(sorted_feet(b.w, n));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      if (find(i) != find(j) && connected(feet[i], feet[j], n)) parent[find(i)] = find(j);
  std::vector<DegenerateBox> out;
  std::vector<std::size_t> root_of_out;
  std::vector<int> sizes;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t r = find(i);
    std::size_t slot = out.size();
    for (std::size_t k = 0; k < root_of_out.size(); ++k)
      if (root_of_out[k] == r) slot = k;
    if (slot == out.size()) {
      root_of_out.push_back(r);
      out.push_back({feet[i], boxes[i].reason, boxes[i].limit});
      sizes.push_back(1);
      continue;
    }
    // Hull per foot slot, matched to the nearest foot of the cluster's box so far.
    ++sizes[slot];
    for (const Ivl& f : feet[i]) {
      std::size_t best = 0;
      double gap = INFINITY;
      for (std::size_t q = 0; q < out[slot].w.size(); ++q)
        if (const double g = cyclic_gap(out[slot].w[q], f, n); g < gap) {
          gap = g;
          best = q;
        }
      out[slot].w[best] = cyclic_hull(out[slot].w[best], f, n);
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    if (sizes[k] > 1)
      out[k].reason += " (" + std::to_string(sizes[k]) + " connected undecided boxes merged; feet in their hulls)";
  return out;
}

bool overlaps(const Ivl& a, const Ivl& b) { return a.inf() <= b.sup() && b.inf() <= a.sup(); }

// Merges degenerate clusters (any type, any span triple) whose disk enclosures overlap: one degenerate point per
// unresolved disk, listing all its distinct feet.
std::vector<DegCluster> merge_same_disk(std::vector<DegCluster> cs, const SpanLayout& n, double diagonal,
                                        const UnitFrame& to_input) {
  // Greedy grouping around seeds (in the deterministic search order): a cluster joins the first group whose seed's
  // disk enclosure overlaps its own and whose seed's estimated center is within 0.5% of the diagonal of its own, so
  // a group's representative (the seed's estimate) stays near every member's.
  const std::size_t m = cs.size();
  const double near = 0.005 * diagonal;
  std::vector<DegCluster> out;
  std::vector<std::size_t> seeds;
  {
    const UpwardRounding upward;  // the feet hulled as intervals; the reasons below are worded outside
    for (std::size_t i = 0; i < m; ++i) {
      std::size_t slot = out.size();
      for (std::size_t k = 0; k < seeds.size() && slot == out.size(); ++k) {
        const DegCluster& a = cs[seeds[k]];
        const DegCluster& b = cs[i];
        if (a.disk && b.disk && overlaps(a.cx, b.cx) && overlaps(a.cy, b.cy) && overlaps(a.r, b.r) &&
            std::hypot(a.approx[0] - b.approx[0], a.approx[1] - b.approx[1]) <= near)
          slot = k;
      }
      if (slot == out.size()) {
        seeds.push_back(i);
        out.push_back(cs[i]);
        continue;
      }
      DegCluster& o = out[slot];
      o.merged += cs[i].merged;
      if (cs[i].type == PointType::junction) o.type = PointType::junction;
      o.cx = hull(o.cx, cs[i].cx);
      o.cy = hull(o.cy, cs[i].cy);
      o.r = hull(o.r, cs[i].r);
      for (const Ivl& f : cs[i].w) {
        bool same = false;
        for (Ivl& g : o.w)
          if (cyclic_gap(g, f, n) <= 0.5 * std::max(width(g), width(f))) {
            g = cyclic_hull(g, f, n);
            same = true;
            break;
          }
        if (!same) o.w.push_back(f);
      }
    }
  }
  const double tight = 0.02 * diagonal;
  for (auto& o : out)
    if (o.merged > 1) {
      const bool one_disk = width(o.cx) <= tight && width(o.cy) <= tight && width(o.r) <= tight;
      o.one_disk = one_disk;
      char box[200];
      const Vec2 lo = to_input.point_to_input({o.cx.inf(), o.cy.inf()});
      const Vec2 hi = to_input.point_to_input({o.cx.sup(), o.cy.sup()});
      std::snprintf(box, sizeof box, "center in [%.6g, %.6g] x [%.6g, %.6g], radius in [%.6g, %.6g]", lo[0], hi[0],
                    lo[1], hi[1], to_input.length_to_input(o.r.inf()), to_input.length_to_input(o.r.sup()));
      o.reason = (one_disk ? "one undecided disk with " + std::to_string(o.w.size()) + " contact points (" + box +
                                 "; "
                           : "undecided region of candidate disks (" + std::string(box) +
                                 "; it may hold no, one or several transition points; " + std::to_string(o.w.size()) +
                                 " candidate foot intervals; ") +
                 std::to_string(o.merged) +
                 " degenerate clusters of distance-critical/junction boxes with overlapping center and radius "
                 "enclosures merged): " +
                 o.reason;
    }
  return out;
}

// The boundary curves in the unit frame (unit views; [0] the outer curve, then the holes), solved as one region.
MedialResult solve_in_unit_frame(const std::vector<LoadedCurve>& curves, const std::vector<CurveParameters>& parameters,
                                 const ExactOptions& options, ExactStats* stats, const UnitFrame& to_input) {
  const auto t_start = Clock::now();
  const LoadedCurve& curve = curves.front();
  std::vector<RationalSpan> spans;
  std::vector<int> counts;
  for (const auto& c : curves) {
    spans.insert(spans.end(), c.spans.begin(), c.spans.end());
    counts.push_back(static_cast<int>(c.spans.size()));
  }
  SolverContext ctx(spans, curve.diagonal, options.limits, counts);
  ctx.explain = options.explain;
  if (ctx.explain && ctx.explain->radius == 0) ctx.explain->radius = 0.02 * curve.diagonal;
  Assembler as{parameters, ctx, to_input};
  as.prec.digits = options.digits > 0 ? options.digits : 30;
  as.prec.bits = static_cast<mpfr_prec_t>(std::ceil(as.prec.digits * 3.33)) + 96;
  as.prec.print_digits = as.prec.digits + 12;
  as.result.mode = "exact";
  as.result.reversed = curve.reversed;
  as.result.diagonal = curve.diagonal;
  as.result.limits = options.limits.listed();
  as.result.limits.push_back({"working_bits", static_cast<double>(as.prec.bits)});  // from --digits

  // Span pairs admitting a maximal bitangent disk (prunes DC pairs and junction triples).
  auto t = Clock::now();
  const PairPass pairs = bitangent_pairs(ctx);
  ctx.stats.seconds_pairs = seconds_since(t);

  t = Clock::now();
  const SearchResult dc = find_distance_critical(ctx, pairs.admitted);
  ctx.stats.seconds_dc = seconds_since(t);

  t = Clock::now();
  const SearchResult jn = find_junctions(ctx, pairs);
  ctx.stats.seconds_junctions = seconds_since(t);

  t = Clock::now();
  for (const auto& r : dc.roots) as.distance_critical(r);
  for (const auto& r : jn.roots) as.junction(r);
  {
    std::vector<DegCluster> cs;
    for (const auto& d : cluster_degenerate(dc.degenerate, ctx.ex.layout))
      cs.push_back({PointType::distance_critical, d.w, d.reason});
    for (const auto& d : cluster_degenerate(jn.degenerate, ctx.ex.layout))
      cs.push_back({PointType::junction, d.w, d.reason});
    for (auto& c : cs) {
      c.disk = disk_enclosure(ctx, c);
      TransitionPoint p;
      as.approximate(p, c.w);
      c.approx = p.center;
      c.approx_r = p.radius;
    }
    for (const auto& c : merge_same_disk(std::move(cs), ctx.ex.layout, ctx.diagonal, to_input)) {
      TransitionPoint p;
      p.type = c.type;
      as.approximate(p, c.w, &c);
      if (c.merged > 1 && c.disk && c.one_disk) {
        p.center = {mid(c.cx), mid(c.cy)};
        p.radius = mid(c.r);
        make_finite(p);
      } else if (c.merged > 1) {  // a wider region: the seed's own estimate (near every member's)
        p.center = c.approx;
        p.radius = c.approx_r;
        make_finite(p);
      }
      p.status = Status::degenerate;
      p.reason = c.reason;
      as.keep(p, c.type == PointType::junction ? "junction" : "distance-critical", "");
    }
  }
  ctx.stats.seconds_certify = seconds_since(t);

  t = Clock::now();
  // Curvature maxima per curve (κ towards the region, on the left: a hole's convex stretches have κ < 0).
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (auto& c : end_point_candidates(curves[k].spans)) {
      c.span += static_cast<std::size_t>(ctx.ex.layout.first[k]);
      as.end_point(c);
    }
  ctx.stats.seconds_end_points = seconds_since(t);

  for (auto& p : as.result.points) make_finite(p);
  canonicalize(as.result);
  ctx.stats.seconds_total = seconds_since(t_start);
  if (stats) *stats = ctx.stats;
  return as.result;
}

}  // namespace

namespace {

// Solves the curves' unit views in the frame of the outer one and maps the result, and the candidate log's
// records, back to the input (a point asked about is mapped into the frame first).
MedialResult solve_mapped(const UnitFrame& frame, double diagonal, const std::vector<LoadedCurve>& units,
                          const std::vector<CurveParameters>& parameters, const ExactOptions& options,
                          ExactStats* stats) {
  ExplainLog* log = options.explain;
  const std::size_t logged_before = log ? log->records.size() : 0;
  const double asked_radius = log ? log->radius : 0;
  const std::array<double, 2> asked_at = log ? log->at : std::array<double, 2>{};
  if (log) {
    log->at = frame.point_to_unit(log->at);
    if (log->radius > 0) log->radius = frame.length_to_unit(log->radius);
  }
  MedialResult result = frame.to_input(solve_in_unit_frame(units, parameters, options, stats, frame));
  result.diagonal = diagonal;
  if (log) {
    log->at = asked_at;
    log->radius = asked_radius < 0 ? asked_radius : frame.length_to_input(log->radius);
    for (std::size_t i = logged_before; i < log->records.size(); ++i) {
      ExplainRecord& r = log->records[i];
      r.center = frame.point_to_input(r.center);
      r.center_halfwidth = frame.length_to_input(r.center_halfwidth);
      r.radius = frame.length_to_input(r.radius);
      // Search boxes carry the span parameter w, final candidates the input's parameter u (here: the unit frame's,
      // a hole's on the outer curve's knot map).
      if (r.stage.find("search") == std::string::npos)
        for (double& u : r.feet) u = frame.parameter_to_input(u);
    }
  }
  require_distinct_certified(result);
  return result;
}

void require_solvable_degree(const LoadedCurve& curve, const ExactLimits& limits) {
  if (curve.exact.degree > limits.max_degree)
    throw InputError(curve.origin + ": degree " + std::to_string(curve.exact.degree) +
                     " is above the exact path's max_degree " + std::to_string(limits.max_degree) +
                     " (its cost grows steeply with the degree); --limit max_degree=" +
                     std::to_string(curve.exact.degree) + " solves it anyway, --mode fast has no such limit");
}

}  // namespace

MedialResult solve_exact(const LoadedCurve& curve, const ExactOptions& options, ExactStats* stats) {
  require_solvable_degree(curve, options.limits);
  const LoadedCurve unit = curve.unit_view();
  const CurveParameters parameters{unit.reversed, unit.reversal_sum, unit.exact.period(),
                                   to_double_up(unit.exact.knots.front())};
  return solve_mapped(curve.frame, curve.diagonal, {unit}, {parameters}, options, stats);
}

MedialResult solve_exact(const LoadedRegion& region, const ExactOptions& options, ExactStats* stats) {
  if (region.hole_count() == 0) return solve_exact(region.outer(), options, stats);
  for (const auto& c : region.curves) require_solvable_degree(c, options.limits);
  const UnitFrame& frame = region.outer().frame;
  std::vector<LoadedCurve> units;
  std::vector<CurveParameters> parameters;
  for (std::size_t k = 0; k < region.curves.size(); ++k) {
    const LoadedCurve& c = region.curves[k];
    units.push_back(c.unit_view());
    const LoadedCurve& unit = units.back();
    CurveParameters p{unit.reversed, unit.reversal_sum, unit.exact.period(), to_double_up(unit.exact.knots.front())};
    if (k > 0) {
      // Curve k's unit parameter u is c.frame's t0 + step u in its input, i.e. the outer frame's
      // (t0_k - t0) / step + (step_k / step) u.
      p.outer = false;
      p.offset = (c.frame.t0 - frame.t0) / frame.step;
      p.scale = c.frame.step / frame.step;
    }
    parameters.push_back(p);
  }
  MedialResult result = solve_mapped(frame, region.outer().diagonal, units, parameters, options, stats);
  for (std::size_t k = 1; k < region.curves.size(); ++k) result.holes_reversed.push_back(region.curves[k].reversed);
  return result;
}

}  // namespace gsm
