#include "reference/topology/edge_refinement.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gsm {

namespace {

// A minimal owning MPFR number at the precision of the refinement.
class Real {
 public:
  explicit Real(mpfr_prec_t bits) { mpfr_init2(v_, bits); }
  Real(const Real& o) {
    mpfr_init2(v_, mpfr_get_prec(o.v_));
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Real& operator=(const Real& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Real() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }

 private:
  mpfr_t v_;
};

struct Jet {
  Real x, y, dx, dy, ddx, ddy;
  explicit Jet(mpfr_prec_t b) : x(b), y(b), dx(b), dy(b), ddx(b), ddy(b) {}
};

class ExactCurve {
 public:
  ExactCurve(const std::vector<RationalSpan>& spans, mpfr_prec_t bits) : bits_(bits) {
    for (const auto& span : spans) {
      Span s{Real(bits), Real(bits), {}};
      mpfr_set_q(s.t0.get(), span.t0.get_mpq_t(), MPFR_RNDN);
      mpfr_set_q(s.h.get(), Rational(span.t1 - span.t0).get_mpq_t(), MPFR_RNDN);
      for (int a = 0; a < 2; ++a)
        for (const auto& c : span.coeff[a]) {
          s.c[a].emplace_back(bits);
          mpfr_set_q(s.c[a].back().get(), c.get_mpq_t(), MPFR_RNDN);
        }
      knots_.push_back(to_double(span.t0));
      spans_.push_back(std::move(s));
    }
    t0_ = to_double(spans.front().t0);
    period_ = to_double(spans.back().t1) - t0_;
  }

  // C, C', C'' (with respect to u) at u, any real (periodic).
  void jet(const Real& u, Jet& j) const {
    Real w(bits_), s(bits_), tmp(bits_);
    // Reduce by whole periods; the span is chosen from a double approximation, s is exact to the precision.
    const double ud = u.to_double();
    const double shift = period_ * std::floor((ud - t0_) / period_);
    mpfr_sub_d(w.get(), u.get(), shift, MPFR_RNDN);
    const double wd = ud - shift;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(knots_.begin(), knots_.end(), wd) - knots_.begin());
    k = k == 0 ? 0 : std::min(k - 1, spans_.size() - 1);
    const Span& sp = spans_[k];
    mpfr_sub(s.get(), w.get(), sp.t0.get(), MPFR_RNDN);
    mpfr_div(s.get(), s.get(), sp.h.get(), MPFR_RNDN);
    Real* out[2][3] = {{&j.x, &j.dx, &j.ddx}, {&j.y, &j.dy, &j.ddy}};
    for (int a = 0; a < 2; ++a) {
      const auto& c = sp.c[a];
      for (int d = 0; d < 3; ++d) {
        Real& r = *out[a][d];
        mpfr_set_zero(r.get(), 1);
        for (std::size_t m = c.size(); m-- > static_cast<std::size_t>(d);) {
          // r = r * s + c[m] * m (m-1) ... (m-d+1)
          double falling = 1;
          for (int q = 0; q < d; ++q) falling *= static_cast<double>(m - q);
          mpfr_mul(r.get(), r.get(), s.get(), MPFR_RNDN);
          mpfr_mul_d(tmp.get(), c[m].get(), falling, MPFR_RNDN);
          mpfr_add(r.get(), r.get(), tmp.get(), MPFR_RNDN);
        }
        for (int q = 0; q < d; ++q) mpfr_div(r.get(), r.get(), sp.h.get(), MPFR_RNDN);
      }
    }
  }

 private:
  struct Span {
    Real t0, h;
    std::vector<Real> c[2];
  };
  mpfr_prec_t bits_;
  std::vector<Span> spans_;
  std::vector<double> knots_;
  double t0_ = 0, period_ = 1;
};

// F(u2, r) for fixed u1 and its 2x2 Jacobian; returns false when the system is numerically singular.
bool newton(const ExactCurve& curve, const Real& u1, Real& u2, Real& r, mpfr_prec_t bits) {
  Jet a(bits), b(bits);
  curve.jet(u1, a);
  Real s1(bits), n1x(bits), n1y(bits), tmp(bits);
  mpfr_hypot(s1.get(), a.dx.get(), a.dy.get(), MPFR_RNDN);
  mpfr_div(n1x.get(), a.dy.get(), s1.get(), MPFR_RNDN);
  mpfr_neg(n1x.get(), n1x.get(), MPFR_RNDN);
  mpfr_div(n1y.get(), a.dx.get(), s1.get(), MPFR_RNDN);
  const double tolerance = std::ldexp(1.0, -static_cast<int>(bits) + 24);
  for (int it = 0; it < 40; ++it) {
    curve.jet(u2, b);
    Real s2(bits), t2x(bits), t2y(bits), n2x(bits), n2y(bits), k2(bits), fx(bits), fy(bits);
    mpfr_hypot(s2.get(), b.dx.get(), b.dy.get(), MPFR_RNDN);
    mpfr_div(t2x.get(), b.dx.get(), s2.get(), MPFR_RNDN);
    mpfr_div(t2y.get(), b.dy.get(), s2.get(), MPFR_RNDN);
    mpfr_neg(n2x.get(), t2y.get(), MPFR_RNDN);
    mpfr_set(n2y.get(), t2x.get(), MPFR_RNDN);
    // κ2 = (x'y'' - y'x'') / s2^3
    mpfr_mul(k2.get(), b.dx.get(), b.ddy.get(), MPFR_RNDN);
    mpfr_mul(tmp.get(), b.dy.get(), b.ddx.get(), MPFR_RNDN);
    mpfr_sub(k2.get(), k2.get(), tmp.get(), MPFR_RNDN);
    mpfr_pow_ui(tmp.get(), s2.get(), 3, MPFR_RNDN);
    mpfr_div(k2.get(), k2.get(), tmp.get(), MPFR_RNDN);
    // F = C1 + r N1 - C2 - r N2
    mpfr_sub(tmp.get(), n1x.get(), n2x.get(), MPFR_RNDN);
    mpfr_mul(fx.get(), r.get(), tmp.get(), MPFR_RNDN);
    mpfr_add(fx.get(), fx.get(), a.x.get(), MPFR_RNDN);
    mpfr_sub(fx.get(), fx.get(), b.x.get(), MPFR_RNDN);
    mpfr_sub(tmp.get(), n1y.get(), n2y.get(), MPFR_RNDN);
    mpfr_mul(fy.get(), r.get(), tmp.get(), MPFR_RNDN);
    mpfr_add(fy.get(), fy.get(), a.y.get(), MPFR_RNDN);
    mpfr_sub(fy.get(), fy.get(), b.y.get(), MPFR_RNDN);
    // Columns: dF/du2 = -s2 (1 - r κ2) T2, dF/dr = N1 - N2.
    Real g(bits), c1x(bits), c1y(bits), c2x(bits), c2y(bits), det(bits), du(bits), dr(bits);
    mpfr_mul(g.get(), r.get(), k2.get(), MPFR_RNDN);
    mpfr_ui_sub(g.get(), 1, g.get(), MPFR_RNDN);
    mpfr_mul(g.get(), g.get(), s2.get(), MPFR_RNDN);
    mpfr_neg(g.get(), g.get(), MPFR_RNDN);
    mpfr_mul(c1x.get(), g.get(), t2x.get(), MPFR_RNDN);
    mpfr_mul(c1y.get(), g.get(), t2y.get(), MPFR_RNDN);
    mpfr_sub(c2x.get(), n1x.get(), n2x.get(), MPFR_RNDN);
    mpfr_sub(c2y.get(), n1y.get(), n2y.get(), MPFR_RNDN);
    mpfr_mul(det.get(), c1x.get(), c2y.get(), MPFR_RNDN);
    mpfr_mul(tmp.get(), c1y.get(), c2x.get(), MPFR_RNDN);
    mpfr_sub(det.get(), det.get(), tmp.get(), MPFR_RNDN);
    if (mpfr_zero_p(det.get()) || std::abs(det.to_double()) < 1e-12) return false;
    // [c1 c2] (du, dr) = -F
    mpfr_mul(du.get(), fy.get(), c2x.get(), MPFR_RNDN);
    mpfr_mul(tmp.get(), fx.get(), c2y.get(), MPFR_RNDN);
    mpfr_sub(du.get(), du.get(), tmp.get(), MPFR_RNDN);
    mpfr_div(du.get(), du.get(), det.get(), MPFR_RNDN);
    mpfr_mul(dr.get(), fx.get(), c1y.get(), MPFR_RNDN);
    mpfr_mul(tmp.get(), fy.get(), c1x.get(), MPFR_RNDN);
    mpfr_sub(dr.get(), dr.get(), tmp.get(), MPFR_RNDN);
    mpfr_div(dr.get(), dr.get(), det.get(), MPFR_RNDN);
    mpfr_add(u2.get(), u2.get(), du.get(), MPFR_RNDN);
    mpfr_add(r.get(), r.get(), dr.get(), MPFR_RNDN);
    if (std::abs(du.to_double()) + std::abs(dr.to_double()) < tolerance * (1 + std::abs(r.to_double()))) return true;
  }
  return false;
}

}  // namespace

RefinementReport refine_edge_samples(const LoadedCurve& curve, MedialResult& result, int bits) {
  RefinementReport report;
  const ExactCurve exact(curve.spans, bits);
  const double a = to_double(curve.reversal_sum);
  auto to_ccw = [&](double u) { return curve.reversed ? a - u : u; };
  Jet j(bits);
  for (auto& edge : result.edges) {
    for (std::size_t k = 1; k + 1 < edge.samples.size(); ++k) {
      auto& sample = edge.samples[k];
      Real u1(bits), u2(bits), r(bits);
      mpfr_set_d(u1.get(), to_ccw(sample[3]), MPFR_RNDN);
      mpfr_set_d(u2.get(), to_ccw(sample[4]), MPFR_RNDN);
      mpfr_set_d(r.get(), sample[2], MPFR_RNDN);
      const double before_u2 = u2.to_double();
      // Accept only a nearby solution: Newton must not jump to another branch of the bitangent locus.
      if (!newton(exact, u1, u2, r, bits) || !(r.to_double() > 0) ||
          std::abs(u2.to_double() - before_u2) > 1e-6 * (1 + std::abs(before_u2))) {
        ++report.kept;
        continue;
      }
      exact.jet(u1, j);
      Real s(bits), cx(bits), cy(bits), tmp(bits);
      mpfr_hypot(s.get(), j.dx.get(), j.dy.get(), MPFR_RNDN);
      // center = C(u1) + r rot90(C'(u1)) / |C'(u1)|
      mpfr_mul(tmp.get(), r.get(), j.dy.get(), MPFR_RNDN);
      mpfr_div(tmp.get(), tmp.get(), s.get(), MPFR_RNDN);
      mpfr_sub(cx.get(), j.x.get(), tmp.get(), MPFR_RNDN);
      mpfr_mul(tmp.get(), r.get(), j.dx.get(), MPFR_RNDN);
      mpfr_div(tmp.get(), tmp.get(), s.get(), MPFR_RNDN);
      mpfr_add(cy.get(), j.y.get(), tmp.get(), MPFR_RNDN);
      const double u2d = u2.to_double();
      const double period = to_double(curve.exact.period()), t0 = to_double(curve.exact.knots.front());
      const double wrapped = u2d - period * std::floor((u2d - t0) / period);
      sample = {cx.to_double(), cy.to_double(), r.to_double(), sample[3], to_ccw(wrapped)};
      ++report.refined;
    }
  }
  return report;
}

}  // namespace gsm
