#pragma once
// An independent measure of what `certified` claims for every disk: the curve, densely sampled by its own de Boor
// evaluation (no code of either path), enters no certified disk, and every foot lies on the curve and on the
// disk's circle. Sampling proves nothing; it catches a certificate that is wrong by more than the sample spacing.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm::oracle {

// de Boor on the periodic curve: on [t_k, t_k+1) the basis functions N_k-p .. N_k are the non-zero ones.
inline Vec2 de_boor(const BSplineCurve<double>& c, double u) {
  const long n = static_cast<long>(c.span_count()), p = c.degree;
  const double t0 = c.knots.front(), T = c.period();
  const double w = t0 + (u - t0) - T * std::floor((u - t0) / T);
  long k = static_cast<long>(std::upper_bound(c.knots.begin(), c.knots.end(), w) - c.knots.begin()) - 1;
  k = std::clamp(k, 0L, n - 1);
  std::vector<Vec2> d;
  for (long j = 0; j <= p; ++j) d.push_back(c.control(j + k - p));
  for (long r = 1; r <= p; ++r)
    for (long j = p; j >= r; --j) {
      const double a = (w - c.knot(j + k - p)) / (c.knot(j + 1 + k - r) - c.knot(j + k - p));
      for (int x = 0; x < 2; ++x) d[j][x] = (1 - a) * d[j - 1][x] + a * d[j][x];
    }
  return d[p];
}

// A certified point's disk, its feet and the curve, all moved by -origin in exact arithmetic before rounding to
// double, so a curve far from 0 (translated by 10^12) is sampled as precisely as one near it.
struct LocalDisk {
  Vec2 center{};
  double radius = 0;
  std::vector<Vec2> feet;
};
inline Rational midpoint(const DecimalInterval& i) {
  Rational lo, hi;
  REQUIRE(parse_rational(i.lo, false, lo));
  REQUIRE(parse_rational(i.hi, false, hi));
  return (lo + hi) / 2;
}
inline LocalDisk local_disk(const TransitionPoint& p, const std::array<Rational, 2>& origin) {
  REQUIRE_MESSAGE(p.enclosure.has_value(), p.id << " is certified but has no enclosure");
  const Enclosure& e = *p.enclosure;
  LocalDisk d;
  for (int x = 0; x < 2; ++x) d.center[x] = to_double(midpoint(e.center[x]) - origin[x]);
  d.radius = to_double(midpoint(e.radius));
  for (const auto& f : e.feet) d.feet.push_back({to_double(midpoint(f.point[0]) - origin[0]), to_double(midpoint(f.point[1]) - origin[1])});
  return d;
}

// Every certified point: feet on the curve and on the circle, no sample of the curve inside the disk by more than
// `tolerance` times the diagonal (the samples straddle the feet, where the distance is exactly the radius).
inline void check_certified_disks_by_sampling(const LoadedCurve& curve, const MedialResult& result,
                                              int samples_per_span = 400, double tolerance = 1e-9) {
  const std::array<Rational, 2> origin = curve.exact.control_points.front();
  BSplineCurve<double> c = curve.fast;
  for (std::size_t i = 0; i < c.control_points.size(); ++i)
    for (int x = 0; x < 2; ++x) c.control_points[i][x] = to_double(curve.exact.control_points[i][x] - origin[x]);
  const double tol = tolerance * result.diagonal, reversal = to_double(curve.reversal_sum);
  std::vector<Vec2> samples;
  for (std::size_t k = 0; k < c.span_count(); ++k)
    for (int i = 0; i < samples_per_span; ++i)
      samples.push_back(de_boor(c, c.knots[k] + (c.knots[k + 1] - c.knots[k]) * i / samples_per_span));
  for (const auto& p : result.points) {
    if (p.status != Status::certified) continue;
    INFO("point " << p.id << " centre (" << p.center[0] << ", " << p.center[1] << ") r " << p.radius);
    const LocalDisk d = local_disk(p, origin);
    REQUIRE(d.feet.size() == p.feet.size());
    for (std::size_t i = 0; i < p.feet.size(); ++i) {
      const double u = p.feet[i].u;
      const Vec2 on_curve = de_boor(c, curve.reversed ? reversal - u : u), f = d.feet[i];
      CHECK_MESSAGE(std::hypot(on_curve[0] - f[0], on_curve[1] - f[1]) <= tol,
                    "foot at u = " << u << " is not the curve point there");
      CHECK_MESSAGE(std::fabs(std::hypot(f[0] - d.center[0], f[1] - d.center[1]) - d.radius) <= tol,
                    "foot at u = " << u << " is not on the circle");
    }
    double inside = 0;
    Vec2 worst{};
    for (const Vec2& s : samples) {
      const double depth = d.radius - std::hypot(s[0] - d.center[0], s[1] - d.center[1]);
      if (depth > inside) inside = depth, worst = s;
    }
    CHECK_MESSAGE(inside <= tol, "curve sample (" << worst[0] << ", " << worst[1] << ") (moved by the first control "
                                                  << "point) lies " << inside << " inside the disk");
  }
}

}  // namespace gsm::oracle
