// Fast path for medial-axis transition points, all in double precision.
//
// Method (CCW curve, inward normal N = rot90(C')):
//  * End points: per span, the roots of the dκ/ds numerator (paper Eq. 2, a polynomial of degree 4p-6 in the
//    local parameter) isolated by recursive derivative splitting; at knots, the one-sided signs of dκ/du
//    (and one-sided κ for p = 2). Candidates are osculating disks, kept when they are inscribed.
//  * Shrinking-ball seeding: the curve is sampled (FastOptions::samples_per_span per span); every sample foot
//    gets its maximal tangent disk, radius min_v rho(u, v), rho = |C(v)-C(u)|^2 / (2 <C(v)-C(u), N(u)>), over all
//    samples, with the minimizing sample v (the partner), found through a bounding-volume tree over the samples
//    (medial_seeding.hpp: O(log n) per foot, the answer of a scan of all samples). Along u the partner is
//    continuous except at junction feet (two local minima of rho(u, .) tie) and the chord direction crosses the
//    foot's normal at distance-critical feet. Jumps are located by bisection on u and refined by Newton on
//    (u1, u2, u3, r); sign changes of <C(v)-C(u), T(u)> seed Newton on Eq. 3 in (u1, u2). Samples are refined
//    geometrically around accepted end points (short end branches), and every branch leaving a junction is checked
//    for a sign change of that sine between its two ends (distance-critical points on branches shorter than a
//    sample).
//  * Every candidate disk is checked against the curve (the samples through the same tree, then local minimization
//    of the distance to the center near the close ones): rejected when a curve point is strictly inside, degenerate
//    when a further contact (not a foot) touches it.
//  * A region with holes is the same with several curves (a hole clockwise, so the region and N lie on the left of
//    every curve): the samples of all curves in one tree, every foot's partner searched on all of them, every disk
//    tested against all, each curve scanned along its own samples; a foot is (curve, u).
//
// One piece per job: base_parameters / refined_around_ends / make_samples (the samples), end_point_candidates,
// AcceptedPoints (the disk test and the dedupe every candidate passes), refine_distance_critical and refine_junction
// (Newton per kind), CandidateSearch (the shrinking-ball scan and what it seeds), assemble (the result);
// solve_oriented runs them in that order.
#include "robust/medial/fast_medial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"
#include "robust/medial/medial_seeding.hpp"

namespace gsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBig = no_disk_radius;

using Poly = std::vector<double>;  // power basis, c[k] s^k

double peval(const Poly& p, double s) {
  double r = 0;
  for (std::size_t k = p.size(); k-- > 0;) r = r * s + p[k];
  return r;
}
Poly pderiv(const Poly& p) {
  Poly r;
  for (std::size_t k = 1; k < p.size(); ++k) r.push_back(p[k] * static_cast<double>(k));
  if (r.empty()) r.push_back(0);
  return r;
}
Poly pmul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}
Poly psub(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] -= b[i];
  return r;
}
Poly pscale(const Poly& a, double s) {
  Poly r = a;
  for (auto& c : r) c *= s;
  return r;
}
double pmagnitude(const Poly& p) {
  double m = 0;
  for (double c : p) m += std::fabs(c);
  return m;
}

// Root of p in [a, b] where p(a), p(b) have opposite signs (Illinois regula falsi with bisection fallback).
double bracket_root(const Poly& p, double a, double b, double fa, double fb) {
  int side = 0;
  for (int it = 0; it < 100 && b - a > 1e-16; ++it) {
    double m = (a * fb - b * fa) / (fb - fa);
    if (!(m > a && m < b) || it % 8 == 7) m = 0.5 * (a + b);
    const double fm = peval(p, m);
    if (fm == 0) return m;
    if ((fm > 0) == (fa > 0)) {
      a = m, fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = m, fb = fm;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

// Sign-changing roots of p in the open interval (a, b), by recursion on the derivative's roots.
struct Root {
  double s;
  int left_sign;  // sign of p just left of s
};
void poly_roots(const Poly& p, double a, double b, std::vector<Root>& out) {
  std::size_t deg = p.size() - 1;
  while (deg > 0 && p[deg] == 0) --deg;
  if (deg == 0) return;
  std::vector<double> pts{a};
  if (deg >= 2) {
    std::vector<Root> crit;
    poly_roots(pderiv(Poly(p.begin(), p.begin() + static_cast<long>(deg) + 1)), a, b, crit);
    for (const auto& c : crit) pts.push_back(c.s);
  }
  pts.push_back(b);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double x = pts[i], y = pts[i + 1];
    const double fx = peval(p, x), fy = peval(p, y);
    if ((fx < 0 && fy > 0) || (fx > 0 && fy < 0)) out.push_back({bracket_root(p, x, y, fx, fy), fx > 0 ? 1 : -1});
  }
}

inline double curvature(const CurveJet& j) {
  const double sp = norm(j.d1);
  return cross(j.d1, j.d2) / (sp * sp * sp);
}
inline Vec2 unit_normal(const CurveJet& j) { return (1.0 / norm(j.d1)) * rot90(j.d1); }

double signed_area(const CurveEvaluator& g) {
  double twice = 0;
  for (std::size_t j = 0; j < g.span_count(); ++j) {
    const auto& sp = g.span(j);
    const Poly x = sp.coeff[0], y = sp.coeff[1];
    const Poly integrand = psub(pmul(x, pderiv(y)), pmul(y, pderiv(x)));
    for (std::size_t k = 0; k < integrand.size(); ++k) twice += integrand[k] / static_cast<double>(k + 1);
  }
  return twice / 2;
}

// Brent minimization of f on [a, b] starting at x.
template <class F>
std::pair<double, double> brent_min(F&& f, double a, double b, double x, double tol, int max_iter = 60) {
  const double cgold = 0.3819660112501051;
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  double w = x, v = x, fx = f(x), fw = fx, fv = fx, d = 0, e = 0;
  for (int it = 0; it < max_iter; ++it) {
    const double xm = 0.5 * (a + b);
    const double tol1 = tol * std::fabs(x) + 1e-300 + tol, tol2 = 2 * tol1;
    if (std::fabs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::fabs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), pp = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) pp = -pp;
      q = std::fabs(q);
      const double etemp = e;
      e = d;
      if (!(std::fabs(pp) >= std::fabs(0.5 * q * etemp) || pp <= q * (a - x) || pp >= q * (b - x))) {
        d = pp / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = (xm - x >= 0 ? tol1 : -tol1);
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm ? a - x : b - x);
      d = cgold * e;
    }
    const double u = (std::fabs(d) >= tol1 ? x + d : x + (d >= 0 ? tol1 : -tol1));
    const double fu = f(u);
    if (fu <= fx) {
      if (u >= x) a = x; else b = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      if (u < x) a = u; else b = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

// Solves A x = b (n <= 4) by Gaussian elimination with partial pivoting; false when singular.
template <int n>
bool solve_linear(std::array<std::array<double, n>, n> A, std::array<double, n> b, std::array<double, n>& x) {
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[piv][c])) piv = r;
    if (A[piv][c] == 0 || !std::isfinite(A[piv][c])) return false;
    std::swap(A[piv], A[c]);
    std::swap(b[piv], b[c]);
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < n; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < n; ++k) s -= A[r][k] * x[k];
    x[r] = s / A[r][r];
  }
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// The boundary of the region: its curves' evaluators, [0] the outer curve (counter-clockwise), [1 + i] holes[i]
// (clockwise), one frame; the region lies on the left of each, so N = rot90(C') points into it everywhere.
using Boundary = std::vector<CurveEvaluator>;

// A point of the boundary: the curve it lies on and its parameter there.
struct CurveParam {
  std::size_t curve;
  double u;
};
CurveJet jet_at(const Boundary& g, CurveParam p) { return g[p.curve].jet(p.u); }
Vec2 point_at(const Boundary& g, CurveParam p) { return g[p.curve].point(p.u); }

struct Candidate {
  PointType type;
  std::optional<EndKind> kind;
  Vec2 center;
  double radius;
  std::vector<CurveParam> feet;
  bool degenerate = false;
  std::string reason;
  double role_s = 0;  // distance-critical: S = κ1/(1-rκ1) + κ2/(1-rκ2), > 0 sink
};

// ---------------------------------------------------------------- samples
// Foot parameters of the seeding: FastOptions::samples_per_span per span (at least 4 * degree), evenly in each.
std::vector<double> base_parameters(const CurveEvaluator& g, const FastOptions& opt) {
  const int m = std::max(opt.samples_per_span, 4 * g.degree());
  std::vector<double> us;
  for (std::size_t j = 0; j < g.span_count(); ++j) {
    const auto& sp = g.span(j);
    for (int k = 0; k < m; ++k) us.push_back(sp.t0 + (sp.t1 - sp.t0) * k / m);
  }
  return us;
}

// Short medial branches ending at an end point have both feet close to its foot: sample densely there.
std::vector<double> refined_around_ends(const CurveEvaluator& g, std::size_t curve, const FastOptions& opt,
                                        std::vector<double> us, const std::vector<Candidate>& points) {
  const int m = std::max(opt.samples_per_span, 4 * g.degree());
  for (const auto& c : points) {
    if (c.type != PointType::end || c.feet[0].curve != curve) continue;
    const double e = c.feet[0].u;
    const auto& sp = g.span(g.span_of(e));
    double h = (sp.t1 - sp.t0) / m;
    // Capped at 1e-4 of the span: closer samples make rho near the foot cancellation noise.
    for (int k = 0; k < opt.end_refinement && 0.5 * h >= 1e-4 * (sp.t1 - sp.t0); ++k) {
      h *= 0.5;
      us.push_back(g.wrap(e - h));
      us.push_back(g.wrap(e + h));
    }
  }
  return us;
}

// us[k]: the foot parameters on curve k.
MedialSamples make_samples(const Boundary& g, std::vector<std::vector<double>> us, double diag) {
  std::vector<MedialSample> samples;
  std::vector<double> periods;
  for (std::size_t k = 0; k < g.size(); ++k) {
    std::sort(us[k].begin(), us[k].end());
    us[k].erase(std::unique(us[k].begin(), us[k].end()), us[k].end());
    for (double u : us[k]) {
      const CurveJet jt = g[k].jet(u);
      samples.push_back({u, jt.p, (1.0 / norm(jt.d1)) * jt.d1, unit_normal(jt), curvature(jt), k});
    }
    periods.push_back(g[k].period());
  }
  return MedialSamples(std::move(samples), std::move(periods), (1e-9 * diag) * (1e-9 * diag));
}

// ---------------------------------------------------------------- end points
// Osculating disks at the curvature maxima, inside spans (roots of the dκ/ds numerator) and at knots, of boundary
// curve `curve`. κ is signed towards N = rot90(C'), the region's side, on every curve (a hole runs clockwise): where a
// hole is dented (the region reaches into it) κ > 0 and it carries end points; a convex hole has κ < 0 and none.
std::vector<Candidate> end_point_candidates(const CurveEvaluator& g, std::size_t curve) {
  std::vector<Candidate> ends;
  auto add_end = [&](double u, const CurveJet& jt, double kappa, EndKind kind, bool degenerate, std::string reason) {
    ends.push_back({PointType::end, kind, jt.p + (1.0 / kappa) * unit_normal(jt), 1.0 / kappa, {{curve, g.wrap(u)}},
                    degenerate, std::move(reason)});
  };
  const int p = g.degree();
  const std::size_t n = g.span_count();
  std::vector<Poly> f(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto& sp = g.span(j);
    const Poly x1 = pderiv(sp.coeff[0]), y1 = pderiv(sp.coeff[1]);
    const Poly x2 = pderiv(x1), y2 = pderiv(y1), x3 = pderiv(x2), y3 = pderiv(y2);
    const Poly c13 = psub(pmul(x1, y3), pmul(y1, x3));
    const Poly speed2 = psub(pmul(x1, x1), pscale(pmul(y1, y1), -1));
    const Poly c12 = psub(pmul(x1, y2), pmul(y1, x2));
    const Poly d12 = psub(pmul(x1, x2), pscale(pmul(y1, y2), -1));
    f[j] = psub(pmul(c13, speed2), pscale(pmul(c12, d12), 3));
  }
  // Interior roots: local maxima where dκ/ds goes + -> -.
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<Root> roots;
    poly_roots(f[j], 0, 1, roots);
    const double scale1 = pmagnitude(pderiv(f[j]));
    for (const auto& r : roots) {
      if (r.left_sign < 0 || r.s <= 1e-12 || r.s >= 1 - 1e-12) continue;
      const CurveJet jt = g.span_jet(j, r.s);
      const double kappa = curvature(jt);
      if (!(kappa > 0)) continue;
      const auto& sp = g.span(j);
      const bool flat = std::fabs(peval(pderiv(f[j]), r.s)) <= 1e-9 * scale1;
      add_end(sp.t0 + r.s * (sp.t1 - sp.t0), jt, kappa, EndKind::smooth, flat,
              flat ? "dκ/du and d²κ/du² both vanish (higher-order contact)" : "");
    }
  }
  // Knots: one-sided signs of dκ/du (and one-sided κ for p = 2).
  auto side_sign = [](const Poly& q, double s, double dir) {
    const double v = peval(q, s), tiny = 1e-13 * pmagnitude(q);
    if (std::fabs(v) > tiny) return v > 0 ? 1 : -1;
    const double d = dir * peval(pderiv(q), s);
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t jl = (k + n - 1) % n, jr = k;
    const int sl = side_sign(f[jl], 1.0, -1.0), sr = side_sign(f[jr], 0.0, 1.0);
    const CurveJet L = g.span_jet(jl, 1.0), R = g.span_jet(jr, 0.0);
    const double kl = curvature(L), kr = curvature(R);
    const double u = g.knot(k);
    if (p == 2 && std::fabs(kl - kr) > 1e-12 * std::max(std::fabs(kl), std::fabs(kr))) {
      const bool max_left = kl > kr && sl > 0, max_right = kr > kl && sr < 0;
      if (max_left && kl > 0) add_end(u, L, kl, EndKind::knot, true, "degree-2 curvature jump at knot");
      if (max_right && kr > 0) add_end(u, R, kr, EndKind::knot, true, "degree-2 curvature jump at knot");
      continue;
    }
    if (sl > 0 && sr < 0 && kr > 0) add_end(u, R, kr, p <= 3 ? EndKind::knot : EndKind::smooth, false, "");
  }
  return ends;
}

// ---------------------------------------------------------------- maximality and dedupe
// The points accepted so far: a candidate is kept when its disk is inscribed in the current samples' curve (a
// further contact makes it degenerate) and it is no duplicate of a kept point.
class AcceptedPoints {
 public:
  AcceptedPoints(const Boundary& g, const FastOptions& opt, double diag, const MedialSamples& samples)
      : g_(g), opt_(opt), diag_(diag), samples_(samples) {}
  const std::vector<Candidate>& points() const { return found_; }
  std::vector<Candidate> take() { return std::move(found_); }

  // True when the candidate is (or duplicates) an accepted point.
  bool add(Candidate c) {
    for (const auto& f : found_)
      if (same_candidate(f, c)) return true;
    std::vector<CurveParam> extra;
    if (!inscribed(c.center, c.radius, c.feet, extra)) return false;
    if (!extra.empty()) {
      if (!c.degenerate) c.reason = "further contact of the disk besides the feet";
      c.degenerate = true;
      c.feet.insert(c.feet.end(), extra.begin(), extra.end());
      for (const auto& f : found_)
        if (same_candidate(f, c)) return true;
    }
    found_.push_back(std::move(c));
    return true;
  }

 private:
  const Boundary& g_;
  const FastOptions& opt_;
  double diag_;
  const MedialSamples& samples_;
  std::vector<Candidate> found_;

  // A disk is inscribed when no point of any boundary curve is closer to the center than r - tol. Contacts within
  // contact_tol of the circle that are not near a foot are returned in `extra` (a further contact: degenerate).
  bool inscribed(Vec2 center, double r, const std::vector<CurveParam>& feet, std::vector<CurveParam>& extra) const {
    const double tol = opt_.containment_tolerance * diag_;
    const double contact_tol = 10 * tol;
    const double max_chord = samples_.max_chord();
    const double in2 = (r - tol) * (r - tol), near2 = (r + max_chord) * (r + max_chord);
    if (samples_.any_inside(center, in2)) return false;
    auto distance2 = [&](std::size_t i, long d) {
      const Vec2 q = samples_[samples_.step(i, d)].c - center;
      return dot(q, q);
    };
    std::vector<Vec2> foot_pts;
    for (const CurveParam& f : feet) foot_pts.push_back(point_at(g_, f));
    for (const std::size_t i : samples_.within(center, near2)) {
      const double di = distance2(i, 0);
      if (di > distance2(i, -1) || di > distance2(i, 1)) continue;
      const double a = samples_.u_around(i, -1), b = samples_.u_around(i, 1);
      const CurveEvaluator& curve = g_[samples_[i].curve];
      auto f = [&](double u) {
        const Vec2 q = curve.point(u) - center;
        return dot(q, q);
      };
      const auto [um, dm2] = brent_min(f, a, b, samples_[i].u, 1e-12);
      const double dm = std::sqrt(dm2);
      if (dm < r - tol) return false;
      if (dm < r + contact_tol) {
        const Vec2 q = curve.point(um);
        bool near_foot = false;
        for (const Vec2& fp : foot_pts)
          if (norm(q - fp) <= 2 * max_chord) near_foot = true;
        for (const CurveParam& e : extra)
          if (norm(q - point_at(g_, e)) <= 2 * max_chord) near_foot = true;
        if (!near_foot) extra.push_back({samples_[i].curve, curve.wrap(um)});
      }
    }
    return true;
  }

  bool same_candidate(const Candidate& a, const Candidate& b) const {
    const double tol = 1e-7 * diag_;
    if (a.type != b.type || norm(a.center - b.center) > tol || std::fabs(a.radius - b.radius) > tol) return false;
    if (a.feet.size() != b.feet.size()) return false;
    for (const CurveParam& u : a.feet) {
      bool hit = false;
      for (const CurveParam& v : b.feet) {
        const CurveEvaluator& curve = g_[u.curve];
        hit = hit || (v.curve == u.curve && std::fabs(curve.cyclic_diff(u.u, v.u)) < 1e-6 * curve.period());
      }
      if (!hit) return false;
    }
    return true;
  }
};

// ---------------------------------------------------------------- Newton, per kind
// A distance-critical point from feet near (a, b), on one boundary curve or two: Newton on
// <C(a) - C(b), C'(a)> = <C(a) - C(b), C'(b)> = 0, then kept when the chord is a diameter of a disk on the inward
// side of both feet.
std::optional<Candidate> refine_distance_critical(const Boundary& boundary, double diag, CurveParam foot_a,
                                                  CurveParam foot_b) {
  const CurveEvaluator &ga = boundary[foot_a.curve], &gb = boundary[foot_b.curve];
  const double period = std::min(ga.period(), gb.period());
  double a = foot_a.u, b = foot_b.u;
  for (int it = 0; it < 40; ++it) {
    const CurveJet A = ga.jet(a), B = gb.jet(b);
    const Vec2 D = A.p - B.p;
    const std::array<double, 2> F{dot(D, A.d1), dot(D, B.d1)};
    const std::array<std::array<double, 2>, 2> J{{{dot(A.d1, A.d1) + dot(D, A.d2), -dot(B.d1, A.d1)},
                                                  {dot(A.d1, B.d1), -dot(B.d1, B.d1) + dot(D, B.d2)}}};
    std::array<double, 2> dx{};
    if (!solve_linear<2>(J, {-F[0], -F[1]}, dx)) return std::nullopt;
    const double lim = 0.25 * period;
    const double m = std::max(std::fabs(dx[0]), std::fabs(dx[1]));
    if (m > lim) dx = {dx[0] * lim / m, dx[1] * lim / m};
    a += dx[0], b += dx[1];
    if (m < 1e-15 * period) break;
  }
  a = ga.wrap(a), b = gb.wrap(b);
  const CurveJet A = ga.jet(a), B = gb.jet(b);
  const Vec2 D = A.p - B.p;
  const double dl = norm(D);
  if (dl < 1e-8 * diag) return std::nullopt;
  if (foot_a.curve == foot_b.curve && std::fabs(ga.cyclic_diff(a, b)) < 1e-9 * period) return std::nullopt;
  if (std::fabs(dot(D, A.d1)) > 1e-12 * dl * norm(A.d1) || std::fabs(dot(D, B.d1)) > 1e-12 * dl * norm(B.d1))
    return std::nullopt;
  const double r = 0.5 * dl;
  const Vec2 c = 0.5 * (A.p + B.p);
  // Inside: the center lies on the inward side of both feet.
  if (dot(c - A.p, unit_normal(A)) <= 0 || dot(c - B.p, unit_normal(B)) <= 0) return std::nullopt;
  auto role_sum = [r](double k1, double k2) { return k1 / (1 - r * k1) + k2 / (1 - r * k2); };
  auto stationary = [r](double s) { return !std::isfinite(s) || std::fabs(s) * r < 1e-9; };
  const double S = role_sum(curvature(A), curvature(B));
  Candidate cand{PointType::distance_critical, std::nullopt, c, r, {{foot_a.curve, a}, {foot_b.curve, b}},
                 false, "", S};
  if (stationary(S)) {
    cand.degenerate = true;
    cand.reason = "radius is stationary to second order along the medial axis (role undecided)";
    return cand;
  }
  // The end of a plateau (between parallel straight pieces every chord is perpendicular at both feet, the radius
  // constant) looks isolated from its own feet: S vanishes just beside them, each foot moved 1e-6 x diagonal along
  // its curve, in opposite parameter directions as the feet of a maximal disk move along the medial axis.
  const double h = 1e-6 * diag;
  for (const double side : {-1.0, 1.0}) {
    const CurveJet A1 = ga.jet(a + side * h / norm(A.d1)), B1 = gb.jet(b - side * h / norm(B.d1));
    if (stationary(role_sum(curvature(A1), curvature(B1)))) {
      cand.degenerate = true;
      cand.reason = "radius constant along the medial axis beside the point (not isolated: parallel straight pieces)";
    }
  }
  return cand;
}

// A junction from feet near (u1, u2, u3), each on any boundary curve, and radius near r: Newton on C(u_i) + r N(u_i)
// equal for i = 1, 2, 3.
std::optional<Candidate> refine_junction(const Boundary& boundary, double diag, CurveParam f1, CurveParam f2,
                                         CurveParam f3, double r) {
  const CurveEvaluator &g1 = boundary[f1.curve], &g2 = boundary[f2.curve], &g3 = boundary[f3.curve];
  const double period = std::min({g1.period(), g2.period(), g3.period()});
  double u1 = f1.u, u2 = f2.u, u3 = f3.u;
  for (int it = 0; it < 40; ++it) {
    const CurveJet J1 = g1.jet(u1), J2 = g2.jet(u2), J3 = g3.jet(u3);
    const Vec2 n1 = unit_normal(J1), n2 = unit_normal(J2), n3 = unit_normal(J3);
    const Vec2 c1 = J1.p + r * n1, c2 = J2.p + r * n2, c3 = J3.p + r * n3;
    const Vec2 e1 = c1 - c2, e2 = c1 - c3;
    // d/du (C + r N) = C' (1 - r κ).
    const double k1 = curvature(J1), k2 = curvature(J2), k3 = curvature(J3);
    const Vec2 a1 = (1 - r * k1) * J1.d1, a2 = (1 - r * k2) * J2.d1, a3 = (1 - r * k3) * J3.d1;
    const Vec2 dn12 = n1 - n2, dn13 = n1 - n3;
    std::array<std::array<double, 4>, 4> M{{{a1[0], -a2[0], 0, dn12[0]},
                                            {a1[1], -a2[1], 0, dn12[1]},
                                            {a1[0], 0, -a3[0], dn13[0]},
                                            {a1[1], 0, -a3[1], dn13[1]}}};
    std::array<double, 4> dx{};
    if (!solve_linear<4>(M, {-e1[0], -e1[1], -e2[0], -e2[1]}, dx)) return std::nullopt;
    const double lim = 0.25 * period;
    double m = std::max({std::fabs(dx[0]), std::fabs(dx[1]), std::fabs(dx[2])});
    if (m > lim) {
      for (auto& x : dx) x *= lim / m;
      m = lim;
    }
    u1 += dx[0], u2 += dx[1], u3 += dx[2], r += dx[3];
    if (m < 1e-15 * period && std::fabs(dx[3]) < 1e-15 * diag) break;
  }
  u1 = g1.wrap(u1), u2 = g2.wrap(u2), u3 = g3.wrap(u3);
  if (!(r > 0) || !std::isfinite(r)) return std::nullopt;
  const CurveJet J1 = g1.jet(u1), J2 = g2.jet(u2), J3 = g3.jet(u3);
  const Vec2 c1 = J1.p + r * unit_normal(J1), c2 = J2.p + r * unit_normal(J2), c3 = J3.p + r * unit_normal(J3);
  if (norm(c1 - c2) > 1e-12 * diag || norm(c1 - c3) > 1e-12 * diag) return std::nullopt;
  const double sep = 1e-7 * diag;
  if (norm(J1.p - J2.p) < sep || norm(J1.p - J3.p) < sep || norm(J2.p - J3.p) < sep) return std::nullopt;
  const Vec2 c = (1.0 / 3) * (c1 + c2 + c3);
  return Candidate{PointType::junction, std::nullopt, c, r, {{f1.curve, u1}, {f2.curve, u2}, {f3.curve, u3}},
                   false, ""};
}

// ---------------------------------------------------------------- candidates from the samples
// The shrinking-ball scan over the samples and what it seeds: distance-critical points where the chord turns
// perpendicular, junctions where the partner jumps, and the branch scan for distance-critical points between samples.
class CandidateSearch {
 public:
  CandidateSearch(const Boundary& g, const FastOptions& opt, double diag, const MedialSamples& samples,
                  AcceptedPoints& accepted)
      : g_(g), opt_(opt), diag_(diag), samples_(samples), accepted_(accepted) {}

  // Along each curve in turn, consecutive sample feet; their partners may lie on any curve (a jump between curves
  // is a junction, a chord between curves perpendicular at both ends a distance-critical point).
  void shrinking_balls() {
    for (std::size_t curve = 0; curve < samples_.curve_count(); ++curve) shrinking_balls(curve);
  }

  void shrinking_balls(std::size_t curve) {
    const std::size_t n = samples_.curve_size(curve), begin = samples_.curve_begin(curve);
    // A sample foot's maximal disk: its partner sample, the disk's radius, the refined partner v and the
    // chord-vs-tangent sine there.
    struct Disk {
      Foot foot;
      std::size_t arg;
      double radius;
      CurveParam v;
      double sine;
    };
    auto analyse = [&](std::size_t i, std::size_t hint) {
      Disk disk{samples_.foot(i), 0, 0, {0, 0}, 0};
      disk.arg = samples_.partner(disk.foot, hint);
      disk.radius = samples_.rho(disk.foot, disk.arg);
      disk.v = parabolic_partner(disk.foot, disk.arg);
      const Vec2 d = point_at(g_, disk.v) - disk.foot.c;
      const double dl = norm(d);
      disk.sine = dl > 0 ? dot(d, samples_[i].t) / dl : 0;
      return disk;
    };
    const Disk first = analyse(begin, begin);
    Disk prev = first;
    for (std::size_t i = begin; i < begin + n; ++i) {
      const std::size_t k = samples_.step(i, 1);
      const Disk cur = k == begin ? first : analyse(k, prev.arg);
      const bool cont = samples_.same_basin(cur.foot, prev.arg, cur.arg) &&
                        samples_.same_basin(prev.foot, cur.arg, prev.arg);
      const double uk = samples_.u_around(i, 1);
      if (cont) {
        const bool both_disks = prev.radius < kBig && cur.radius < kBig;
        if (both_disks && prev.sine * cur.sine <= 0 && !(std::fabs(prev.sine) > 0.5 && std::fabs(cur.sine) > 0.5)) {
          if (!try_dc({curve, samples_[i].u}, prev.v)) try_dc({curve, samples_[k].u}, cur.v);
        } else if (both_disks && std::fabs(prev.sine) < near_parallel && std::fabs(cur.sine) < near_parallel) {
          subdivide_distance_critical(curve, samples_[i].u, prev.v, prev.sine, uk, cur.v, cur.sine, prev.arg);
        }
      } else {
        locate_jump(curve, samples_[i].u, uk, prev.arg, cur.arg, 0);
      }
      prev = cur;
    }
  }

  // Distance-critical points on short branches (feet between two samples) are invisible to the sampled sign
  // test. Every branch leaving a junction J through the arc between two consecutive feet (x, y) ends at the point
  // owning the nearest feet x' after x and y' before y inside that arc. The chord-vs-tangent sine
  // g(x, y) = <C(y) - C(x), T(x)> / |C(y) - C(x)| changes sign an odd number of times along the branch when
  // the two ends disagree (at an end point g -> +1); then Newton is seeded along the branch.
  void branch_distance_critical() {
    struct FootRef {
      CurveParam at;
      std::size_t point;
    };
    const std::vector<Candidate> points = accepted_.points();
    std::vector<FootRef> feet;
    for (std::size_t i = 0; i < points.size(); ++i)
      for (const CurveParam& u : points[i].feet) feet.push_back({u, i});
    std::sort(feet.begin(), feet.end(), [](const FootRef& a, const FootRef& b) {
      return std::make_pair(a.at.curve, a.at.u) < std::make_pair(b.at.curve, b.at.u);
    });
    auto gsine = [&](CurveParam x, CurveParam y) {
      const CurveJet jx = jet_at(g_, x);
      const Vec2 d = point_at(g_, y) - jx.p;
      const double dl = norm(d);
      return dl > 0 ? dot(d, jx.d1) / (dl * norm(jx.d1)) : 1.0;
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (points[i].type != PointType::junction) continue;
      const std::vector<CurveParam> jf = around_disk(points[i]);
      // u of the junction's feet on one curve, ascending.
      auto on_curve = [&](std::size_t curve) {
        std::vector<double> us;
        for (const CurveParam& f : jf)
          if (f.curve == curve) us.push_back(f.u);
        std::sort(us.begin(), us.end());
        return us;
      };
      for (std::size_t k = 0; k < jf.size(); ++k) {
        // The branch between consecutive feet X and Y sweeps the arc after X on X's curve, up to the junction's next
        // foot there (nx), and the arc before Y on Y's curve, from the junction's previous foot there (py); on one
        // curve both are the arc (x, y).
        const CurveParam X = jf[k], Y = jf[(k + 1) % jf.size()];
        const CurveEvaluator &ga = g_[X.curve], &gb = g_[Y.curve];
        const double Ta = ga.period(), Tb = gb.period();
        const std::vector<double> own_a = on_curve(X.curve), own_b = on_curve(Y.curve);
        const auto ia = static_cast<std::size_t>(std::find(own_a.begin(), own_a.end(), X.u) - own_a.begin());
        const auto ib = static_cast<std::size_t>(std::find(own_b.begin(), own_b.end(), Y.u) - own_b.begin());
        const double x = X.u, nx = ia + 1 < own_a.size() ? own_a[ia + 1] : own_a[0] + Ta;
        const double py = ib > 0 ? own_b[ib - 1] : own_b.back(), y = ib > 0 ? Y.u : Y.u + Tb;
        // Nearest foot of another point after x in (x, nx), and before y in (py, y).
        const FootRef* first = nullptr;
        const FootRef* last = nullptr;
        double first_off = kInf, last_off = kInf;
        for (const auto& f : feet) {
          if (f.point == i) continue;
          if (f.at.curve == X.curve) {
            double off = f.at.u - x;
            off -= Ta * std::floor(off / Ta);
            if (off > 0 && off < nx - x && off < first_off) first_off = off, first = &f;
          }
          if (f.at.curve == Y.curve) {
            double off = f.at.u - py;
            off -= Tb * std::floor(off / Tb);
            if (off > 0 && off < y - py && y - py - off < last_off) last_off = y - py - off, last = &f;
          }
        }
        if (!first || !last || first->point != last->point) continue;
        const Candidate& other = points[first->point];
        const double x2 = x + first_off, y2 = y - last_off;
        auto sine = [&](double a, double b) { return gsine({X.curve, a}, {Y.curve, b}); };
        auto dc = [&](double a, double b) { return try_dc({X.curve, a}, {Y.curve, b}); };
        // Points of the branch itself: u1 walks the straight path, (u2, r) are projected onto the bitangent locus
        // C(u1) + r N(u1) = C(u2) + r N(u2) by Newton (the straight path alone can hide a pair of
        // distance-critical points, or meet g = 0 at the wrong angle).
        const double r_start = points[i].radius, r_end = other.radius;
        auto on_branch = [&](double t) -> std::pair<double, double> {
          const double a = x + t * (x2 - x);
          double b = y + t * (y2 - y), r = r_start + t * (r_end - r_start);
          const CurveJet A = ga.jet(a);
          const Vec2 na = unit_normal(A);
          for (int it = 0; it < 12; ++it) {
            const CurveJet B = gb.jet(b);
            const Vec2 nb = unit_normal(B);
            const Vec2 f = A.p + r * na - B.p - r * nb;
            const Vec2 c_b = (-(1 - r * curvature(B))) * B.d1, c_r = na - nb;
            const double det = cross(c_b, c_r);
            if (!(std::fabs(det) > 1e-300)) return {a, y + t * (y2 - y)};
            const double db = cross(-1.0 * f, c_r) / det, dr = cross(c_b, -1.0 * f) / det;
            b += std::clamp(db, -0.05 * Tb, 0.05 * Tb);
            r += dr;
            if (std::fabs(db) < 1e-13 * Tb) return {a, b};
          }
          return {a, y + t * (y2 - y)};
        };
        auto g_at = [&](double t) {
          const auto [a, b] = on_branch(t);
          return sine(a, b);
        };
        // g vanishes at a distance-critical end, so that end is judged just off it along the medial branch towards
        // the junction: a further distance-critical point in between flips the sign.
        auto g_off_distance_critical = [&]() {
          const CurveJet A = ga.jet(x2), B = gb.jet(y2);
          const double r = other.radius;
          const Vec2 a1 = (1 - r * curvature(A)) * A.d1, a2 = (-(1 - r * curvature(B))) * B.d1;
          const Vec2 a3 = unit_normal(A) - unit_normal(B);
          // Null vector of the 2x3 Jacobian [a1 a2 a3] of C(u1) + r N(u1) - C(u2) - r N(u2), its (u1, u2) part.
          double du1 = a2[0] * a3[1] - a3[0] * a2[1], du2 = a3[0] * a1[1] - a1[0] * a3[1];
          if (du1 * (x - x2) + du2 * (y - y2) < 0) du1 = -du1, du2 = -du2;
          const double m = std::hypot(du1, du2), step = 1e-7 * (std::fabs(x2 - x) + std::fabs(y2 - y));
          return m > 0 ? sine(x2 + step * du1 / m, y2 + step * du2 / m) : 0.0;
        };
        const bool dc_end = other.type == PointType::distance_critical;
        const double t_end = dc_end ? 1 - 1e-6 : 1;
        const double g_start = sine(x, y);
        const double g_end = other.type == PointType::end ? 1.0 : dc_end ? g_off_distance_critical() : g_at(1);
        // Every sign change of g along the branch is a distance-critical point (a pair cancels in the ends' signs,
        // so the whole branch is scanned), densest at both ends.
        static const double ts[] = {0,    1e-5, 1e-4, 1e-3, 1e-2, 0.03, 0.06, 0.1,   0.15,   0.2,    0.25, 0.3, 0.35,
                                    0.4,  0.45, 0.5,  0.55, 0.6,  0.65, 0.7,  0.75,  0.8,    0.85,   0.9,  0.94, 0.97,
                                    0.99, 0.999, 0.9999, 0.99999, 1};
        const std::size_t before = accepted_.points().size();
        double t_prev = ts[0], g_prev = g_start;
        for (std::size_t q = 1; q < std::size(ts) && t_prev < t_end; ++q) {
          const double t_next = std::min(ts[q], t_end), g_next = t_next == t_end ? g_end : g_at(t_next);
          if (g_prev * g_next <= 0) {
            double lo = t_prev, hi = t_next, g_lo = g_prev;
            for (int it = 0; it < 40; ++it) {
              const double mid = 0.5 * (lo + hi), g_mid = g_at(mid);
              if (g_mid * g_lo <= 0) hi = mid;
              else lo = mid, g_lo = g_mid;
            }
            const auto [a, b] = on_branch(0.5 * (lo + hi));
            dc(a, b);  // may converge to a known point instead: then go on
          }
          t_prev = t_next, g_prev = g_next;
        }
        // When the ends' signs say one is hidden and the scan missed it, seed Newton along the branch, densest at
        // the junction, where hidden distance-critical points have been seen.
        if (g_start * g_end <= 0)
          for (double t : {1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.25, 0.5, 0.75, 0.9})
            if (accepted_.points().size() == before) {
              const auto [a, b] = on_branch(t);
              dc(a, b);
            }
      }
    }
  }

 private:
  using Foot = DiskFoot;
  // A junction's feet in counter-clockwise order around its disk: the order along the boundary (the region on the
  // left of each curve, the disk too), so consecutive feet bound one branch. On one curve that is the order of u.
  std::vector<CurveParam> around_disk(const Candidate& c) const {
    std::vector<CurveParam> feet = c.feet;
    bool one_curve = true;
    for (const CurveParam& f : feet) one_curve = one_curve && f.curve == feet[0].curve;
    if (one_curve) {
      std::sort(feet.begin(), feet.end(), [](const CurveParam& a, const CurveParam& b) { return a.u < b.u; });
      return feet;
    }
    auto angle = [&](const CurveParam& f) {
      const Vec2 d = point_at(g_, f) - c.center;
      return std::atan2(d[1], d[0]);
    };
    std::sort(feet.begin(), feet.end(), [&](const CurveParam& a, const CurveParam& b) { return angle(a) < angle(b); });
    return feet;
  }
  Foot foot_at(std::size_t curve, double u) const {
    const CurveJet jt = g_[curve].jet(u);
    return {u, jt.p, unit_normal(jt), curvature(jt), -1, curve};
  }
  double rho(const Foot& f, Vec2 q) const { return tangent_disk_radius(f, q, samples_.tiny2()); }
  // Refined partner in the basin of sample j, on j's curve: (v, rho).
  std::pair<CurveParam, double> refine_partner(const Foot& f, std::size_t j) const {
    const double a = samples_.u_around(j, -1), b = samples_.u_around(j, 1);
    const std::size_t curve = samples_[j].curve;
    auto fun = [&](double v) { return rho(f, g_[curve].point(v)); };
    const auto r = brent_min(fun, a, b, samples_[j].u, 1e-11);
    return {{curve, g_[curve].wrap(r.first)}, r.second};
  }

  // Partner from the parabola through rho(f, .) at samples j-1, j, j+1 of j's curve (no curve evaluation).
  CurveParam parabolic_partner(const Foot& f, std::size_t j) const {
    const double a = samples_.u_around(j, -1), b = samples_.u_around(j, 0), c = samples_.u_around(j, 1);
    const double fa = samples_.rho(f, samples_.step(j, -1)), fb = samples_.rho(f, j),
                 fc = samples_.rho(f, samples_.step(j, 1));
    const std::size_t curve = samples_[j].curve;
    if (fa >= kBig || fc >= kBig) return {curve, g_[curve].wrap(b)};
    const double p = (b - a) * (fb - fc), q = (b - c) * (fb - fa), den = 2 * (p - q);
    double x = b;
    if (den != 0) x = b - ((b - a) * p - (b - c) * q) / den;
    return {curve, g_[curve].wrap(std::clamp(x, a, c))};
  }

  // Where the chord is nearly perpendicular at both samples (a tube of nearly constant width), a source and a sink
  // can fall between two samples and cancel in the sign test: look between them at finer spacing.
  static constexpr double near_parallel = 0.05;
  static constexpr int subdivisions = 8;
  // Feet at u in (ul, ur) on `curve`, their partners near vl, vr.
  void subdivide_distance_critical(std::size_t curve, double ul, CurveParam vl, double gl, double ur, CurveParam vr,
                                   double gr, std::size_t partner_sample) {
    double u_prev = ul, g_prev = gl;
    CurveParam v_prev = vl;
    for (int m = 1; m <= subdivisions + 1; ++m) {
      double u = ur, g = gr;
      CurveParam v = vr;
      if (m <= subdivisions) {
        u = ul + (ur - ul) * m / (subdivisions + 1);
        const Foot f = foot_at(curve, u);
        v = refine_partner(f, partner_sample).first;
        const Vec2 d = point_at(g_, v) - f.c;
        const Vec2 t{f.n[1], -f.n[0]};  // n = rot90(t)
        g = norm(d) > 0 ? dot(d, t) / norm(d) : 1.0;
      }
      if (g_prev * g <= 0 && !try_dc({curve, u_prev}, v_prev)) try_dc({curve, u}, v);
      u_prev = u, v_prev = v, g_prev = g;
    }
  }

  // A partner jump for feet in (ul, ur) on `curve`: the left basin contains sample jl, the right one jr (each on any
  // curve).
  void locate_jump(std::size_t curve, double ul, double ur, std::size_t jl, std::size_t jr, int depth) {
    while (depth < opt_.junction_bisections) {
      const double um = 0.5 * (ul + ur);
      const Foot fm = foot_at(curve, um);
      ++depth;
      // The global partner at every step: a third basin winning inside the interval means two jumps (two junctions).
      const std::size_t jm = samples_.partner(fm, jl);
      const bool from_left = samples_.same_basin(fm, jl, jm), from_right = samples_.same_basin(fm, jr, jm);
      if (from_left && !from_right) {
        ul = um, jl = samples_.walk(fm, jl);
      } else if (from_right && !from_left) {
        ur = um, jr = samples_.walk(fm, jr);
      } else if (!from_left && !from_right) {
        locate_jump(curve, ul, um, jl, jm, depth);
        locate_jump(curve, um, ur, jm, jr, depth);
        return;
      } else {
        break;  // both basins merged: no clean jump here
      }
    }
    const double um = 0.5 * (ul + ur);
    const Foot fm = foot_at(curve, um);
    const std::size_t a = samples_.walk(fm, jl), b = samples_.walk(fm, jr);
    if (a == b) return;
    const auto [va, ra] = refine_partner(fm, a);
    const auto [vb, rb] = refine_partner(fm, b);
    if (ra >= kBig || rb >= kBig) return;
    try_junction({curve, um}, va, vb, 0.5 * (ra + rb));
  }

  const Boundary& g_;
  const FastOptions& opt_;
  double diag_;
  const MedialSamples& samples_;
  AcceptedPoints& accepted_;

  // True when Newton converged to an accepted (possibly already known) point.
  bool try_dc(CurveParam a, CurveParam b) {
    auto c = refine_distance_critical(g_, diag_, a, b);
    return c && accepted_.add(std::move(*c));
  }
  bool try_junction(CurveParam u1, CurveParam u2, CurveParam u3, double r) {
    auto c = refine_junction(g_, diag_, u1, u2, u3, r);
    return c && accepted_.add(std::move(*c));
  }
};

// ---------------------------------------------------------------- result
MedialResult assemble(const Boundary& g, const std::vector<Candidate>& cands, double diagonal) {
  MedialResult result;
  result.mode = "fast";
  result.diagonal = diagonal;
  for (const auto& c : cands) {
    TransitionPoint p;
    p.type = c.type;
    p.kind = c.kind;
    if (c.type == PointType::distance_critical) p.role = c.role_s > 0 ? Role::sink : Role::source;
    p.center = c.center;
    p.radius = c.radius;
    for (const CurveParam& f : c.feet) p.feet.push_back({f.u, point_at(g, f), static_cast<int>(f.curve)});
    p.status = c.degenerate ? Status::degenerate : Status::converged;  // only the exact path certifies
    p.reason = c.reason;
    result.points.push_back(std::move(p));
  }
  return result;
}

// The region bounded by `curves` (see Boundary), feet in their parameters; a single counter-clockwise curve is the
// region without holes.
MedialResult solve_oriented(const std::vector<BSplineCurve<double>>& curves, const FastOptions& options,
                            double diagonal) {
  const Boundary g(curves.begin(), curves.end());
  std::vector<std::vector<double>> base;
  for (const CurveEvaluator& curve : g) base.push_back(base_parameters(curve, options));
  MedialSamples samples = make_samples(g, base, diagonal);
  AcceptedPoints accepted(g, options, diagonal, samples);
  for (std::size_t k = 0; k < g.size(); ++k)
    for (auto& c : end_point_candidates(g[k], k)) accepted.add(std::move(c));
  std::vector<std::vector<double>> refined;
  for (std::size_t k = 0; k < g.size(); ++k)
    refined.push_back(refined_around_ends(g[k], k, options, base[k], accepted.points()));
  samples = make_samples(g, std::move(refined), diagonal);
  CandidateSearch search(g, options, diagonal, samples, accepted);
  search.shrinking_balls();
  search.branch_distance_critical();
  return assemble(g, accepted.take(), diagonal);
}

// A foot's parameter u on curve.unit_oriented as the unit-frame parameter of the curve as given (reversal_sum - u
// when it was reversed), kept in [t_0, t_n).
double unreversed(const FastCurve& curve, double u) {
  if (!curve.reversed) return u;
  const double t0 = curve.unit_oriented.knots.front(), tn = curve.unit_oriented.knots.back();
  u = curve.unit_reversal_sum - u;
  if (u >= tn) u -= tn - t0;
  if (u < t0) u += tn - t0;
  return u;
}

}  // namespace

MedialResult solve_fast(const BSplineCurve<double>& curve, const FastOptions& options) {
  const double diagonal = control_diagonal(curve);
  const CurveEvaluator g(curve);
  MedialResult result;
  if (signed_area(g) < 0) {
    result = solve_oriented({reversed_curve(curve)}, options, diagonal);
    result.reversed = true;
    const double a = curve.knots.front() + curve.knots.back();
    for (auto& p : result.points)
      for (auto& f : p.feet) f.u = g.wrap(a - f.u);
  } else {
    result = solve_oriented({curve}, options, diagonal);
  }
  canonicalize(result);
  return result;
}

// The medial axis of a region bounded by one simple curve is a tree; with degree-3 junctions it has exactly two more
// ends than junctions. With h holes it is a graph with h independent cycles: #end - #junction = 2 - 2h. A fast result
// without degenerate points that breaks this has missed or added points (features below the sampling or double
// precision: a sliver 1e-8 of its size thin gives no point at all); say so.
void note_broken_tree_count(MedialResult& result, std::size_t holes) {
  long ends = 0, junctions = 0;
  for (const auto& p : result.points) {
    if (p.status == Status::degenerate) return;
    ends += p.type == PointType::end;
    junctions += p.type == PointType::junction;
  }
  const long h = static_cast<long>(holes);
  if (ends - junctions == 2 - 2 * h) return;
  const std::string expected =
      h == 0 ? "the medial tree of a simple closed curve has two more ends than junctions"
             : "the medial graph of a region with " + std::to_string(h) + (h == 1 ? " hole" : " holes") + " has " +
                   std::to_string(h) + " independent cycles, #end - #junction = " + std::to_string(2 - 2 * h);
  result.notes.push_back("incomplete: " + std::to_string(ends) + " end points and " + std::to_string(junctions) +
                         " junctions, but " + expected + ": the fast path missed or added points (features below "
                         "its resolution); --mode exact decides");
}

void require_fast_representable(const FastCurve& curve) {
  // Results are written in input coordinates as doubles: their resolution there is an ulp of the curve's offset from
  // the origin, which must stay well below the checker's tolerances (1e-9 x diagonal by default).
  if (curve.offset_ratio > max_fast_offset_ratio) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3g times its size from the origin: double precision cannot resolve its "
                  "transition points there (--mode exact can)", curve.offset_ratio);
    throw InputError(curve.origin + ": the curve lies " + buf);
  }
  if (curve.scale < min_fast_size) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3g): its results would be subnormal doubles (--mode exact can)", curve.scale);
    throw InputError(curve.origin + ": the curve is below double precision's normal range (size " + buf);
  }
}

MedialResult solve_fast(const FastCurve& curve, const FastOptions& options) {
  require_fast_representable(curve);
  // Solved in the unit frame (see unit_frame.hpp): the same doubles whatever the curve's position and size.
  MedialResult result = solve_fast(curve.unit_oriented, options);  // a plain curve is oriented counter-clockwise
  for (auto& p : result.points)
    for (auto& f : p.feet) f.u = unreversed(curve, f.u);
  result = curve.to_input.apply(result);
  result.reversed = curve.reversed;
  result.diagonal = curve.diagonal;
  canonicalize(result);
  note_broken_tree_count(result, 0);
  return result;
}

MedialResult solve_fast(const FastRegion& region, const FastOptions& options) {
  if (region.hole_count() == 0) return solve_fast(region.outer(), options);
  std::vector<BSplineCurve<double>> curves;
  for (const FastCurve& curve : region.curves) {
    require_fast_representable(curve);
    curves.push_back(curve.unit_oriented);
  }
  // Solved in the shared unit frame, where the region lies on the left of every curve.
  const FastCurve& outer = region.outer();
  MedialResult result = solve_oriented(curves, options, control_diagonal(outer.unit_oriented));
  for (auto& p : result.points) {
    p.center = outer.to_input.point(p.center);
    p.radius = outer.to_input.scale * p.radius;
    for (auto& f : p.feet) {
      const FastCurve& curve = region.curves[static_cast<std::size_t>(f.curve)];
      f.u = curve.to_input.parameter(unreversed(curve, f.u));
      f.point = curve.to_input.point(f.point);
    }
  }
  result.reversed = outer.reversed;
  for (std::size_t k = 1; k < region.curves.size(); ++k) result.holes_reversed.push_back(region.curves[k].reversed);
  result.diagonal = outer.diagonal;
  canonicalize(result);
  note_broken_tree_count(result, region.hole_count());
  return result;
}

}  // namespace gsm
