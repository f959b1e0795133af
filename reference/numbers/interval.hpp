#pragma once
// Rigorous interval arithmetic for the exact path.
//  - Ivl: double intervals, CGAL's Interval_nt under directed (upward) rounding, inside UpwardRounding scopes.
//    Used for subdivision and exclusion (fast).
//  - Mp: MPFI intervals held by Boost.Multiprecision, each at its own precision (MPFI rounds every endpoint
//    outward itself). Used for the final tightening of certified roots and where double intervals cannot decide.
//  - Dual<N, I>: first-order forward-mode derivatives with interval values, for Jacobian enclosures.
// All three share a small free-function vocabulary (lower, upper, hull, intersect, mid_point, ...) so the solvers
// are written once as templates.
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <boost/multiprecision/mpfi.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "reference/numbers/rational.hpp"

namespace gsm {

// ---------------------------------------------------------------- Ivl
// CGAL's Interval_nt<false>: each operation rounds its lower end down and its upper end up by the FPU's directed
// rounding, and presumes the FPU already rounds upward (it does not switch the mode itself, which is what makes it
// fast). So Ivl arithmetic is rigorous only inside an UpwardRounding scope; every entry point of the exact path
// that computes with Ivl opens one (the list is in README.md, "Interval arithmetic"), and the curve evaluation
// every search goes through refuses to run outside one (require_upward_rounding). Division by an interval holding
// zero gives the whole line; NaN never appears (CGAL replaces 0 * inf by the safe bound).
using Ivl = CGAL::Interval_nt<false>;

// RAII: the FPU rounds upward until the end of the scope, then gets back the mode it had (nested scopes are fine).
// Inside, every plain double operation rounds upward too: plain-double code whose result matters (the fast path,
// printing and parsing decimals, approximate coordinates reported as output) runs outside the scopes.
using UpwardRounding = CGAL::Protect_FPU_rounding<true>;

// Throws std::logic_error unless the FPU rounds upward: Ivl arithmetic outside an UpwardRounding scope would
// silently round to nearest and lose its rigour.
void require_upward_rounding();

inline Ivl entire_ivl() { return Ivl::largest(); }
// The tightest double enclosure of an exact rational.
inline Ivl ivl_of(const Rational& q) { return {to_double_down(q), to_double_up(q)}; }

inline Ivl sqr(const Ivl& a) { return CGAL::square(a); }
// Square root of the non-negative part (an enclosure of a non-negative quantity may dip below zero by round-off).
inline Ivl sqrt(const Ivl& a) {
  if (!(a.sup() > 0)) return Ivl(0.0);
  return CGAL::sqrt(a.inf() >= 0 ? a : Ivl(0.0, a.sup()));
}

inline double lower(const Ivl& a) { return a.inf(); }
inline double upper(const Ivl& a) { return a.sup(); }
inline double width(const Ivl& a) { return a.sup() - a.inf(); }
inline bool has_zero(const Ivl& a) { return a.inf() <= 0 && 0 <= a.sup(); }
inline Ivl hull(const Ivl& a, const Ivl& b) { return {std::min(a.inf(), b.inf()), std::max(a.sup(), b.sup())}; }
// Intersection; returns false when empty (then `out` is unchanged).
inline bool intersect(const Ivl& a, const Ivl& b, Ivl& out) {
  const double lo = std::max(a.inf(), b.inf()), hi = std::min(a.sup(), b.sup());
  if (!(lo <= hi)) return false;
  out = Ivl(lo, hi);
  return true;
}
inline bool strictly_inside(const Ivl& a, const Ivl& b) { return b.inf() < a.inf() && a.sup() < b.sup(); }
inline bool disjoint(const Ivl& a, const Ivl& b) { return a.sup() < b.inf() || b.sup() < a.inf(); }
// A point of the interval near its middle (exact double, in either rounding mode).
inline Ivl mid_point(const Ivl& a) {
  double m = 0.5 * a.inf() + 0.5 * a.sup();
  if (!(m >= a.inf())) m = a.inf();
  if (!(m <= a.sup())) m = a.sup();
  return Ivl(m);
}
inline double mid(const Ivl& a) { return lower(mid_point(a)); }
inline Ivl interval_of(double lo, double hi) { return {lo, hi}; }
// Splits at an exact middle point: a = [lo, m], b = [m, hi].
inline void bisect(const Ivl& x, Ivl& a, Ivl& b) {
  const double m = mid(x);
  a = Ivl(x.inf(), m);
  b = Ivl(m, x.sup());
}

// ---------------------------------------------------------------- Mp (MPFI)
// The precision, in bits, of Mp values made from doubles or rationals on this thread: 128 outside any scope, else
// that of the innermost MpPrecision. Boost 1.74 has no per-thread default precision (a later Boost's
// thread_default_precision and scoped_precision are this): its one default is process-wide, so it is never set.
class MpPrecision {
 public:
  explicit MpPrecision(mpfr_prec_t bits);
  ~MpPrecision();
  MpPrecision(const MpPrecision&) = delete;
  MpPrecision& operator=(const MpPrecision&) = delete;
  static mpfr_prec_t bits();

 private:
  mpfr_prec_t saved_;
};

// An MPFI interval in Boost.Multiprecision's backend, which owns it (allocation, copies, moves, assignment); each
// value keeps its precision in bits, and an operation's result gets the highest precision of its operands, as
// Boost's number<> front end gives it. That front end is not used: in Boost 1.74 every one of its operations on
// operands whose precision differs from the process-wide default rewrites that default while it runs
// (detail/precision.hpp), a race once slices are solved on several threads, and it counts precision in decimal
// digits, which cannot express the working precisions (196 bits; --limit fallback_bits=N). A moved-from Mp holds
// nothing (Boost's move): it may only be destroyed or moved into.
struct Mp {
  using Backend = boost::multiprecision::backends::mpfi_float_backend<0>;
  Backend v;

  Mp();  // [0, 0]
  Mp(double d);  // NOLINT
  Mp(double lo, double hi);
  Mp(const Ivl& a) : Mp(a.inf(), a.sup()) {}  // NOLINT
  // a rounded outward to `bits` bits.
  Mp(const Mp& a, mpfr_prec_t bits);
  Mp(const Mp&) = default;
  Mp(Mp&&) noexcept = default;
  Mp& operator=(const Mp& o);
  Mp& operator=(Mp&&) noexcept = default;
  // The tightest enclosure of q, and of [lo, hi].
  static Mp of(const Rational& q);
  static Mp of(const Rational& lo, const Rational& hi);

  mpfr_prec_t bits() const { return mpfr_get_prec(v.left_data()); }  // MPFI keeps both ends at one precision
};

Mp operator+(const Mp& a, const Mp& b);
Mp operator+(Mp&& a, const Mp& b);
Mp operator+(const Mp& a, Mp&& b);
Mp operator+(Mp&& a, Mp&& b);
Mp operator-(const Mp& a, const Mp& b);
Mp operator-(Mp&& a, const Mp& b);
Mp operator-(Mp a);
Mp operator*(const Mp& a, const Mp& b);
Mp operator*(Mp&& a, const Mp& b);
Mp operator*(const Mp& a, Mp&& b);
Mp operator*(Mp&& a, Mp&& b);
Mp operator/(const Mp& a, const Mp& b);
Mp operator/(Mp&& a, const Mp& b);
Mp& operator+=(Mp& a, const Mp& b);
Mp& operator-=(Mp& a, const Mp& b);
Mp& operator*=(Mp& a, const Mp& b);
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
