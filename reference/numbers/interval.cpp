#include "reference/numbers/interval.hpp"

#include "reference/numbers/decimal.hpp"
#include "reference/numbers/mpfr_number.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace gsm {

void require_upward_rounding() {
  if (CGAL::FPU_get_cw() != CGAL_FE_UPWARD)
    throw std::logic_error("double interval arithmetic outside an UpwardRounding scope (it would round to nearest)");
}

namespace {
namespace mp = boost::multiprecision::backends;

// [0, 0] at the thread's precision: new values are copies of it (one allocation, at the right precision at once).
struct ThreadZero {
  Mp::Backend zero;
  ThreadZero() { set(128); }
  void set(mpfr_prec_t bits) {
    mpfi_set_prec(zero.data(), bits);
    zero = 0.0;
  }
};
thread_local ThreadZero thread_zero;

// A value at the higher precision of a and b, to receive a result: a copy of the thread's zero when that is the
// precision (cheaper than copying an operand's digits), else of the operand.
Mp result_of(const Mp& a, const Mp& b) {
  const Mp& wider = a.bits() >= b.bits() ? a : b;
  if (wider.bits() == MpPrecision::bits()) return Mp();
  return wider;
}
}  // namespace

MpPrecision::MpPrecision(mpfr_prec_t bits) : saved_(MpPrecision::bits()) { thread_zero.set(bits); }
MpPrecision::~MpPrecision() { thread_zero.set(saved_); }
mpfr_prec_t MpPrecision::bits() { return mpfr_get_prec(thread_zero.zero.left_data()); }

Mp::Mp() : v(thread_zero.zero) {}
Mp::Mp(double d) : v(thread_zero.zero) { v = d; }
Mp::Mp(double lo, double hi) : v(thread_zero.zero) { mpfi_interv_d(v.data(), lo, hi); }
// Boost's backend is made at its own default precision, then set to `bits` (its constructors count digits).
Mp::Mp(const Mp& a, mpfr_prec_t bits) {
  mpfi_set_prec(v.data(), bits);
  mpfi_set(v.data(), a.v.data());
}
Mp& Mp::operator=(const Mp& o) {
  // Boost 1.74's assignment resets the precision first, even to the same: that loses the value of a = a, and costs.
  if (bits() == o.bits()) mpfi_set(v.data(), o.v.data());
  else v = o.v;
  return *this;
}
Mp Mp::of(const Rational& q) {
  Mp r;
  mpfi_set_q(r.v.data(), q.get_mpq_t());
  return r;
}
Mp Mp::of(const Rational& lo, const Rational& hi) {
  Mp r;
  mpfi_interv_q(r.v.data(), lo.get_mpq_t(), hi.get_mpq_t());
  return r;
}

// The operations with a temporary operand of at least the other's precision compute in place (Boost's two-operand
// forms, as its front end does): no new value.
Mp operator+(const Mp& a, const Mp& b) {
  Mp r = result_of(a, b);
  mp::eval_add(r.v, a.v, b.v);
  return r;
}
Mp operator+(Mp&& a, const Mp& b) {
  if (a.bits() < b.bits()) return std::as_const(a) + b;
  mp::eval_add(a.v, b.v);
  return std::move(a);
}
Mp operator+(const Mp& a, Mp&& b) { return std::move(b) + a; }
Mp operator+(Mp&& a, Mp&& b) { return std::move(a) + std::as_const(b); }
Mp operator-(const Mp& a, const Mp& b) {
  Mp r = result_of(a, b);
  mp::eval_subtract(r.v, a.v, b.v);
  return r;
}
Mp operator-(Mp&& a, const Mp& b) {
  if (a.bits() < b.bits()) return std::as_const(a) - b;
  mp::eval_subtract(a.v, b.v);
  return std::move(a);
}
Mp operator-(Mp a) {
  a.v.negate();
  return a;
}
Mp operator*(const Mp& a, const Mp& b) {
  Mp r = result_of(a, b);
  mp::eval_multiply(r.v, a.v, b.v);
  return r;
}
Mp operator*(Mp&& a, const Mp& b) {
  if (a.bits() < b.bits()) return std::as_const(a) * b;
  mp::eval_multiply(a.v, b.v);
  return std::move(a);
}
Mp operator*(const Mp& a, Mp&& b) { return std::move(b) * a; }
Mp operator*(Mp&& a, Mp&& b) { return std::move(a) * std::as_const(b); }
Mp operator/(const Mp& a, const Mp& b) {
  Mp r = result_of(a, b);
  if (has_zero(b)) {
    mpfi_interv_d(r.v.data(), -INFINITY, INFINITY);
    return r;
  }
  mp::eval_divide(r.v, a.v, b.v);
  return r;
}
Mp operator/(Mp&& a, const Mp& b) {
  if (a.bits() < b.bits()) return std::as_const(a) / b;
  if (has_zero(b)) mpfi_interv_d(a.v.data(), -INFINITY, INFINITY);
  else mp::eval_divide(a.v, b.v);
  return std::move(a);
}
Mp& operator+=(Mp& a, const Mp& b) {
  if (a.bits() >= b.bits()) mp::eval_add(a.v, b.v);
  else a = a + b;
  return a;
}
Mp& operator-=(Mp& a, const Mp& b) {
  if (a.bits() >= b.bits()) mp::eval_subtract(a.v, b.v);
  else a = a - b;
  return a;
}
Mp& operator*=(Mp& a, const Mp& b) {
  if (a.bits() >= b.bits()) mp::eval_multiply(a.v, b.v);
  else a = a * b;
  return a;
}
Mp sqr(const Mp& a) {
  Mp r = result_of(a, a);
  mpfi_sqr(r.v.data(), a.v.data());  // not a * a, which would let the two factors differ
  return r;
}
Mp sqrt(const Mp& a) {
  Mp r = result_of(a, a);
  if (mpfr_sgn(a.v.left_data()) < 0) {
    Mp clipped = a;
    mpfr_set_zero(clipped.v.left_data(), 1);
    if (mpfr_sgn(clipped.v.right_data()) < 0) mpfr_set_zero(clipped.v.right_data(), 1);
    mp::eval_sqrt(r.v, clipped.v);
    return r;
  }
  mp::eval_sqrt(r.v, a.v);
  return r;
}
double lower(const Mp& a) { return mpfr_get_d(a.v.left_data(), MPFR_RNDD); }
double upper(const Mp& a) { return mpfr_get_d(a.v.right_data(), MPFR_RNDU); }
double width(const Mp& a) {
  MpfrNumber w = mpfr_number(53);
  mpfr_sub(w.data(), a.v.right_data(), a.v.left_data(), MPFR_RNDU);
  return mpfr_get_d(w.data(), MPFR_RNDU);
}
bool has_zero(const Mp& a) { return mpfi_has_zero(a.v.data()) > 0; }
Mp hull(const Mp& a, const Mp& b) {
  Mp r = result_of(a, b);
  mpfi_union(r.v.data(), a.v.data(), b.v.data());
  return r;
}
bool intersect(const Mp& a, const Mp& b, Mp& out) {
  mpfi_intersect(out.v.data(), a.v.data(), b.v.data());
  return !mpfi_is_empty(out.v.data());
}
bool strictly_inside(const Mp& a, const Mp& b) { return mpfi_is_strictly_inside(a.v.data(), b.v.data()) > 0; }
bool disjoint(const Mp& a, const Mp& b) {
  return mpfr_cmp(a.v.right_data(), b.v.left_data()) < 0 || mpfr_cmp(b.v.right_data(), a.v.left_data()) < 0;
}
Mp mid_point(const Mp& a) {
  MpfrNumber m = mpfr_number(a.bits());
  mpfi_mid(m.data(), a.v.data());
  if (mpfr_cmp(m.data(), a.v.left_data()) < 0) mpfr_set(m.data(), a.v.left_data(), MPFR_RNDN);
  if (mpfr_cmp(m.data(), a.v.right_data()) > 0) mpfr_set(m.data(), a.v.right_data(), MPFR_RNDN);
  Mp r = result_of(a, a);
  mpfi_set_fr(r.v.data(), m.data());  // m has r's precision: exact
  return r;
}
double mid(const Mp& a) {
  MpfrNumber m = mpfr_number(a.bits() + 2);
  mpfr_add(m.data(), a.v.left_data(), a.v.right_data(), MPFR_RNDN);  // exact with 2 extra bits (barring overflow)
  mpfr_div_2ui(m.data(), m.data(), 1, MPFR_RNDN);
  return mpfr_get_d(m.data(), MPFR_RNDN);
}

void bisect(const Mp& x, Mp& a, Mp& b) {
  const Mp m = mid_point(x);
  a = x;
  b = x;
  mpfr_set(a.v.right_data(), m.v.left_data(), MPFR_RNDU);
  mpfr_set(b.v.left_data(), m.v.left_data(), MPFR_RNDD);
}

std::string decimal_down(const Mp& a, int digits) { return mpfr_decimal(a.v.left_data(), digits, MPFR_RNDD); }
std::string decimal_up(const Mp& a, int digits) { return mpfr_decimal(a.v.right_data(), digits, MPFR_RNDU); }

}  // namespace gsm
