#pragma once
// Rigorous interval arithmetic for the exact path.
//  - Ivl: double intervals. Every operation is computed in round-to-nearest (error <= 1/2 ulp for + - * / sqrt,
//    which IEEE 754 rounds correctly) and then widened outward by one ulp, so the result always encloses the exact
//    value. Used for subdivision and exclusion (fast).
//  - Mp: MPFI intervals at a chosen precision (MPFI rounds every endpoint outward itself). Used for the final
//    tightening of certified roots.
//  - Dual<N, I>: first-order forward-mode derivatives with interval values, for Jacobian enclosures.
// All three share a small free-function vocabulary (lower, upper, hull, intersect, mid_point, ...) so the solvers
// are written once as templates.
#include <mpfi.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "reference/numbers/rational.hpp"

namespace gsm {

// ---------------------------------------------------------------- outward steps by one ulp
inline double next_down(double x) {
  if (!(x > -INFINITY)) return x;  // -inf stays, NaN handled by callers
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  std::uint64_t b = std::bit_cast<std::uint64_t>(x);
  b = x > 0 ? b - 1 : b + 1;
  return std::bit_cast<double>(b);
}
inline double next_up(double x) {
  if (!(x < INFINITY)) return x;
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t b = std::bit_cast<std::uint64_t>(x);
  b = x > 0 ? b + 1 : b - 1;
  return std::bit_cast<double>(b);
}

// ---------------------------------------------------------------- Ivl
struct Ivl {
  double lo = 0, hi = 0;
  Ivl() = default;
  Ivl(double v) : lo(v), hi(v) {}  // NOLINT: an exact double is a point interval
  Ivl(double l, double h) : lo(l), hi(h) {}
  static Ivl entire() { return {-INFINITY, INFINITY}; }
  static Ivl of(const Rational& q) { return {to_double_down(q), to_double_up(q)}; }
};

// Widens a round-to-nearest result outward; NaN endpoints (inf - inf, 0 * inf) become infinite.
inline Ivl widen(double lo, double hi) {
  if (lo != lo) lo = -INFINITY;
  if (hi != hi) hi = INFINITY;
  return {next_down(lo), next_up(hi)};
}

inline Ivl operator+(const Ivl& a, const Ivl& b) { return widen(a.lo + b.lo, a.hi + b.hi); }
inline Ivl operator-(const Ivl& a, const Ivl& b) { return widen(a.lo - b.hi, a.hi - b.lo); }
inline Ivl operator-(const Ivl& a) { return {-a.hi, -a.lo}; }
inline Ivl operator*(const Ivl& a, const Ivl& b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  if (p1 != p1 || p2 != p2 || p3 != p3 || p4 != p4) return Ivl::entire();
  return widen(std::min(std::min(p1, p2), std::min(p3, p4)), std::max(std::max(p1, p2), std::max(p3, p4)));
}
inline Ivl operator/(const Ivl& a, const Ivl& b) {
  if (!(b.lo > 0 || b.hi < 0)) return Ivl::entire();
  const double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
  if (q1 != q1 || q2 != q2 || q3 != q3 || q4 != q4) return Ivl::entire();
  return widen(std::min(std::min(q1, q2), std::min(q3, q4)), std::max(std::max(q1, q2), std::max(q3, q4)));
}
inline Ivl& operator+=(Ivl& a, const Ivl& b) { return a = a + b; }
inline Ivl& operator-=(Ivl& a, const Ivl& b) { return a = a - b; }
inline Ivl& operator*=(Ivl& a, const Ivl& b) { return a = a * b; }
inline Ivl sqr(const Ivl& a) {
  if (a.lo >= 0) return widen(a.lo * a.lo, a.hi * a.hi);
  if (a.hi <= 0) return widen(a.hi * a.hi, a.lo * a.lo);
  const double m = std::max(-a.lo, a.hi);
  return {0.0, next_up(m * m)};
}
inline Ivl sqrt(const Ivl& a) {
  const double l = a.lo > 0 ? std::sqrt(a.lo) : 0.0, h = a.hi > 0 ? std::sqrt(a.hi) : 0.0;
  return {l > 0 ? next_down(l) : 0.0, next_up(h)};
}

inline double lower(const Ivl& a) { return a.lo; }
inline double upper(const Ivl& a) { return a.hi; }
inline double width(const Ivl& a) { return a.hi - a.lo; }
inline bool has_zero(const Ivl& a) { return a.lo <= 0 && 0 <= a.hi; }
inline Ivl hull(const Ivl& a, const Ivl& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
// Intersection; returns false when empty (then `out` is unspecified).
inline bool intersect(const Ivl& a, const Ivl& b, Ivl& out) {
  out = {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
  return out.lo <= out.hi;
}
inline bool strictly_inside(const Ivl& a, const Ivl& b) { return b.lo < a.lo && a.hi < b.hi; }
inline bool disjoint(const Ivl& a, const Ivl& b) { return a.hi < b.lo || b.hi < a.lo; }
// A point of the interval near its middle (exact double).
inline Ivl mid_point(const Ivl& a) {
  double m = 0.5 * a.lo + 0.5 * a.hi;
  if (!(m >= a.lo)) m = a.lo;
  if (!(m <= a.hi)) m = a.hi;
  return Ivl(m);
}
inline double mid(const Ivl& a) { return mid_point(a).lo; }
inline Ivl interval_of(double lo, double hi) { return {lo, hi}; }
// Splits at an exact middle point: a = [lo, m], b = [m, hi].
inline void bisect(const Ivl& x, Ivl& a, Ivl& b) {
  const double m = mid(x);
  a = {x.lo, m};
  b = {m, x.hi};
}

// ---------------------------------------------------------------- Mp (MPFI)
// Working precision for newly created Mp values (per thread).
mpfr_prec_t& mp_precision();

struct Mp {
  mpfi_t v;
  Mp() { mpfi_init2(v, mp_precision()); }
  Mp(double d) {  // NOLINT
    mpfi_init2(v, mp_precision());
    mpfi_set_d(v, d);
  }
  Mp(double lo, double hi) {
    mpfi_init2(v, mp_precision());
    mpfi_interv_d(v, lo, hi);
  }
  Mp(const Ivl& a) {  // NOLINT
    mpfi_init2(v, mp_precision());
    mpfi_interv_d(v, a.lo, a.hi);
  }
  static Mp of(const Rational& q) {
    Mp r;
    mpfi_set_q(r.v, q.get_mpq_t());
    return r;
  }
  Mp(const Mp& o) {
    mpfi_init2(v, mpfi_get_prec(o.v));
    mpfi_set(v, o.v);
  }
  Mp(Mp&& o) noexcept {
    mpfi_init2(v, mpfi_get_prec(o.v));
    mpfi_swap(v, o.v);
  }
  Mp& operator=(const Mp& o) {
    if (this != &o) {
      if (mpfi_get_prec(v) != mpfi_get_prec(o.v)) mpfi_set_prec(v, mpfi_get_prec(o.v));
      mpfi_set(v, o.v);
    }
    return *this;
  }
  Mp& operator=(Mp&& o) noexcept {
    mpfi_swap(v, o.v);
    return *this;
  }
  ~Mp() { mpfi_clear(v); }
};

Mp operator+(const Mp& a, const Mp& b);
Mp operator-(const Mp& a, const Mp& b);
Mp operator-(const Mp& a);
Mp operator*(const Mp& a, const Mp& b);
Mp operator/(const Mp& a, const Mp& b);
inline Mp& operator+=(Mp& a, const Mp& b) { return a = a + b; }
inline Mp& operator-=(Mp& a, const Mp& b) { return a = a - b; }
inline Mp& operator*=(Mp& a, const Mp& b) { return a = a * b; }
Mp sqr(const Mp& a);
Mp sqrt(const Mp& a);
double lower(const Mp& a);  // rounded down to double
double upper(const Mp& a);  // rounded up to double
double width(const Mp& a);  // rounded up
bool has_zero(const Mp& a);
Mp hull(const Mp& a, const Mp& b);
bool intersect(const Mp& a, const Mp& b, Mp& out);
bool strictly_inside(const Mp& a, const Mp& b);
bool disjoint(const Mp& a, const Mp& b);
Mp mid_point(const Mp& a);
double mid(const Mp& a);  // nearest double to the midpoint
Mp mp_interval_of(double lo, double hi);
void bisect(const Mp& x, Mp& a, Mp& b);
// Outward-rounded decimal endpoints with `digits` significant digits.
std::string decimal_down(const Mp& a, int digits);
std::string decimal_up(const Mp& a, int digits);
// The enclosure rounded outward to a double interval.
inline Ivl to_ivl(const Mp& a) { return {lower(a), upper(a)}; }
inline Ivl to_ivl(const Ivl& a) { return a; }

// ---------------------------------------------------------------- Dual
template <int N, class I>
struct Dual {
  I v;
  std::array<I, N> d;
  Dual() : v(0.0) { d.fill(I(0.0)); }
  Dual(const I& c) : v(c) { d.fill(I(0.0)); }  // NOLINT: a constant
  Dual(double c) : v(c) { d.fill(I(0.0)); }    // NOLINT
  static Dual variable(const I& value, int k) {
    Dual r(value);
    r.d[static_cast<std::size_t>(k)] = I(1.0);
    return r;
  }
};

template <int N, class I>
Dual<N, I> operator+(const Dual<N, I>& a, const Dual<N, I>& b) {
  Dual<N, I> r;
  r.v = a.v + b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N, class I>
Dual<N, I> operator-(const Dual<N, I>& a, const Dual<N, I>& b) {
  Dual<N, I> r;
  r.v = a.v - b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N, class I>
Dual<N, I> operator-(const Dual<N, I>& a) {
  Dual<N, I> r;
  r.v = -a.v;
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N, class I>
Dual<N, I> operator*(const Dual<N, I>& a, const Dual<N, I>& b) {
  Dual<N, I> r;
  r.v = a.v * b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N, class I>
Dual<N, I> operator*(const Dual<N, I>& a, const I& c) {
  Dual<N, I> r;
  r.v = a.v * c;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * c;
  return r;
}
template <int N, class I>
Dual<N, I> operator+(const Dual<N, I>& a, const I& c) {
  Dual<N, I> r = a;
  r.v = a.v + c;
  return r;
}
template <int N, class I>
Dual<N, I> operator-(const Dual<N, I>& a, const I& c) {
  Dual<N, I> r = a;
  r.v = a.v - c;
  return r;
}
template <int N, class I>
Dual<N, I> operator/(const Dual<N, I>& a, const Dual<N, I>& b) {
  Dual<N, I> r;
  r.v = a.v / b.v;
  for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) / b.v;
  return r;
}
template <int N, class I>
Dual<N, I> sqr(const Dual<N, I>& a) {
  Dual<N, I> r;
  r.v = sqr(a.v);
  const I two_v = a.v * I(2.0);
  for (int k = 0; k < N; ++k) r.d[k] = two_v * a.d[k];
  return r;
}
template <int N, class I>
Dual<N, I> sqrt(const Dual<N, I>& a) {
  Dual<N, I> r;
  r.v = sqrt(a.v);
  const I two_r = r.v * I(2.0);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] / two_r;
  return r;
}
template <int N, class I>
Dual<N, I> hull(const Dual<N, I>& a, const Dual<N, I>& b) {
  Dual<N, I> r;
  r.v = hull(a.v, b.v);
  for (int k = 0; k < N; ++k) r.d[k] = hull(a.d[k], b.d[k]);
  return r;
}

// Value part of a plain interval or a dual number.
inline const Ivl& value(const Ivl& a) { return a; }
inline const Mp& value(const Mp& a) { return a; }
template <int N, class I>
const I& value(const Dual<N, I>& a) {
  return a.v;
}
// Replaces the value part (keeping derivatives).
inline Ivl with_value(const Ivl&, const Ivl& v) { return v; }
inline Mp with_value(const Mp&, const Mp& v) { return v; }
template <int N, class I>
Dual<N, I> with_value(const Dual<N, I>& a, const I& v) {
  Dual<N, I> r = a;
  r.v = v;
  return r;
}

}  // namespace gsm
