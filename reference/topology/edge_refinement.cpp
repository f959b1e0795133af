#include "reference/topology/edge_refinement.hpp"

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gsm {

namespace {

// Boost.Multiprecision's MPFR number at a fixed 48 decimal digits (161 bits). Not the variable-precision mpfr_float:
// in Boost 1.74 each of its operations on numbers whose precision differs from the process-wide default sets that
// default for the time of the operation (detail/precision.hpp), so refinements running on several of the sweep's
// threads would make each other's intermediate results at the wrong precision.
using Real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<48>>;

struct Jet {
  Real x, y, dx, dy, ddx, ddy;
};

class ExactCurve {
 public:
  explicit ExactCurve(const std::vector<RationalSpan>& spans) {
    for (const auto& span : spans) {
      Span s{real(span.t0), real(Rational(span.t1 - span.t0)), {}};
      for (int a = 0; a < 2; ++a)
        for (const auto& c : span.coeff[a]) s.c[a].push_back(real(c));
      knots_.push_back(to_double(span.t0));
      spans_.push_back(std::move(s));
    }
    t0_ = to_double(spans.front().t0);
    period_ = to_double(spans.back().t1) - t0_;
  }

  static Real real(double v) { return Real(v); }
  static Real real(const Rational& q) {
    Real r;
    r.backend() = q.get_mpq_t();  // the backend's own assignment from a GMP rational (mpfr_set_q, to nearest)
    return r;
  }

  // C, C', C'' (with respect to u) at u, any real (periodic).
  Jet jet(const Real& u) const {
    // Reduce by whole periods; the span is chosen from a double approximation, s is exact to the precision.
    const double ud = u.convert_to<double>();
    const double shift = period_ * std::floor((ud - t0_) / period_);
    const Real w = u - shift;
    const double wd = ud - shift;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(knots_.begin(), knots_.end(), wd) - knots_.begin());
    k = k == 0 ? 0 : std::min(k - 1, spans_.size() - 1);
    const Span& sp = spans_[k];
    const Real s = (w - sp.t0) / sp.h;
    Jet j{real(0.0), real(0.0), real(0.0), real(0.0), real(0.0), real(0.0)};
    Real* out[2][3] = {{&j.x, &j.dx, &j.ddx}, {&j.y, &j.dy, &j.ddy}};
    for (int a = 0; a < 2; ++a) {
      const auto& c = sp.c[a];
      for (int d = 0; d < 3; ++d) {
        Real& r = *out[a][d];
        for (std::size_t m = c.size(); m-- > static_cast<std::size_t>(d);) {
          // r = r * s + c[m] * m (m-1) ... (m-d+1)
          double falling = 1;
          for (int q = 0; q < d; ++q) falling *= static_cast<double>(m - q);
          r = r * s + c[m] * falling;
        }
        for (int q = 0; q < d; ++q) r /= sp.h;
      }
    }
    return j;
  }

 private:
  struct Span {
    Real t0, h;
    std::vector<Real> c[2];
  };
  std::vector<Span> spans_;
  std::vector<double> knots_;
  double t0_ = 0, period_ = 1;
};

// F(u2, r) for fixed u1 and its 2x2 Jacobian; returns false when the system is numerically singular.
bool newton(const ExactCurve& curve, const Real& u1, Real& u2, Real& r) {
  const Jet a = curve.jet(u1);
  const Real s1 = hypot(a.dx, a.dy);
  const Real n1x = -a.dy / s1, n1y = a.dx / s1;
  // Converged when the step is below 2^-(bits - 24).
  const double tolerance = std::ldexp(1.0, 24 - std::numeric_limits<Real>::digits);
  for (int it = 0; it < 40; ++it) {
    const Jet b = curve.jet(u2);
    const Real s2 = hypot(b.dx, b.dy);
    const Real t2x = b.dx / s2, t2y = b.dy / s2;
    const Real n2x = -t2y, n2y = t2x;
    const Real k2 = (b.dx * b.ddy - b.dy * b.ddx) / pow(s2, 3);  // κ2 = (x'y'' - y'x'') / s2^3
    // F = C1 + r N1 - C2 - r N2
    const Real fx = r * (n1x - n2x) + a.x - b.x, fy = r * (n1y - n2y) + a.y - b.y;
    // Columns: dF/du2 = -s2 (1 - r κ2) T2, dF/dr = N1 - N2.
    const Real g = -((1 - r * k2) * s2);
    const Real c1x = g * t2x, c1y = g * t2y, c2x = n1x - n2x, c2y = n1y - n2y;
    const Real det = c1x * c2y - c1y * c2x;
    if (det == 0 || std::abs(det.convert_to<double>()) < 1e-12) return false;
    // [c1 c2] (du, dr) = -F
    const Real du = (fy * c2x - fx * c2y) / det, dr = (fx * c1y - fy * c1x) / det;
    u2 += du;
    r += dr;
    if (std::abs(du.convert_to<double>()) + std::abs(dr.convert_to<double>()) <
        tolerance * (1 + std::abs(r.convert_to<double>())))
      return true;
  }
  return false;
}

}  // namespace

RefinementReport refine_edge_samples(const LoadedCurve& curve, MedialResult& result) {
  RefinementReport report;
  const ExactCurve exact(curve.spans);
  const double a = to_double(curve.reversal_sum);
  auto to_ccw = [&](double u) { return curve.reversed ? a - u : u; };
  for (auto& edge : result.edges) {
    for (std::size_t k = 1; k + 1 < edge.samples.size(); ++k) {
      auto& sample = edge.samples[k];
      const Real u1 = exact.real(to_ccw(sample[3]));
      Real u2 = exact.real(to_ccw(sample[4])), r = exact.real(sample[2]);
      const double before_u2 = u2.convert_to<double>();
      // Accept only a nearby solution: Newton must not jump to another branch of the bitangent locus.
      if (!newton(exact, u1, u2, r) || !(r.convert_to<double>() > 0) ||
          std::abs(u2.convert_to<double>() - before_u2) > 1e-6 * (1 + std::abs(before_u2))) {
        ++report.kept;
        continue;
      }
      const Jet j = exact.jet(u1);
      const Real s = hypot(j.dx, j.dy);
      // center = C(u1) + r rot90(C'(u1)) / |C'(u1)|
      const Real cx = j.x - r * j.dy / s, cy = j.y + r * j.dx / s;
      const double u2d = u2.convert_to<double>();
      const double period = to_double(curve.exact.period()), t0 = to_double(curve.exact.knots.front());
      const double wrapped = u2d - period * std::floor((u2d - t0) / period);
      sample = {cx.convert_to<double>(), cy.convert_to<double>(), r.convert_to<double>(), sample[3], to_ccw(wrapped)};
      ++report.refined;
    }
  }
  return report;
}

}  // namespace gsm
