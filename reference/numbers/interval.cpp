#include "reference/numbers/interval.hpp"

#include "reference/numbers/decimal.hpp"

#include <mpfr.h>

#include <stdexcept>

namespace gsm {

void require_upward_rounding() {
  if (CGAL::FPU_get_cw() != CGAL_FE_UPWARD)
    throw std::logic_error("double interval arithmetic outside an UpwardRounding scope (it would round to nearest)");
}

mpfr_prec_t& mp_precision() {
  thread_local mpfr_prec_t precision = 128;
  return precision;
}

Mp operator+(const Mp& a, const Mp& b) {
  Mp r;
  mpfi_add(r.v, a.v, b.v);
  return r;
}
Mp operator-(const Mp& a, const Mp& b) {
  Mp r;
  mpfi_sub(r.v, a.v, b.v);
  return r;
}
Mp operator-(const Mp& a) {
  Mp r;
  mpfi_neg(r.v, a.v);
  return r;
}
Mp operator*(const Mp& a, const Mp& b) {
  Mp r;
  mpfi_mul(r.v, a.v, b.v);
  return r;
}
Mp operator/(const Mp& a, const Mp& b) {
  Mp r;
  if (mpfi_has_zero(b.v)) {
    mpfr_set_inf(&r.v->left, -1);
    mpfr_set_inf(&r.v->right, 1);
    return r;
  }
  mpfi_div(r.v, a.v, b.v);
  return r;
}
Mp sqr(const Mp& a) {
  Mp r;
  mpfi_sqr(r.v, a.v);
  return r;
}
Mp sqrt(const Mp& a) {
  Mp r;
  if (mpfr_sgn(&a.v->left) < 0) {
    Mp clipped = a;
    mpfr_set_zero(&clipped.v->left, 1);
    if (mpfr_sgn(&clipped.v->right) < 0) mpfr_set_zero(&clipped.v->right, 1);
    mpfi_sqrt(r.v, clipped.v);
    return r;
  }
  mpfi_sqrt(r.v, a.v);
  return r;
}
double lower(const Mp& a) { return mpfr_get_d(&a.v->left, MPFR_RNDD); }
double upper(const Mp& a) { return mpfr_get_d(&a.v->right, MPFR_RNDU); }
double width(const Mp& a) {
  mpfr_t w;
  mpfr_init2(w, 53);
  mpfr_sub(w, &a.v->right, &a.v->left, MPFR_RNDU);
  const double d = mpfr_get_d(w, MPFR_RNDU);
  mpfr_clear(w);
  return d;
}
bool has_zero(const Mp& a) { return mpfi_has_zero(a.v) > 0; }
Mp hull(const Mp& a, const Mp& b) {
  Mp r;
  mpfi_union(r.v, a.v, b.v);
  return r;
}
bool intersect(const Mp& a, const Mp& b, Mp& out) {
  mpfi_intersect(out.v, a.v, b.v);
  return !mpfi_is_empty(out.v);
}
bool strictly_inside(const Mp& a, const Mp& b) { return mpfi_is_strictly_inside(a.v, b.v) > 0; }
bool disjoint(const Mp& a, const Mp& b) {
  return mpfr_cmp(&a.v->right, &b.v->left) < 0 || mpfr_cmp(&b.v->right, &a.v->left) < 0;
}
Mp mid_point(const Mp& a) {
  mpfr_t m;
  mpfr_init2(m, mpfi_get_prec(a.v));
  mpfi_mid(m, a.v);
  if (mpfr_cmp(m, &a.v->left) < 0) mpfr_set(m, &a.v->left, MPFR_RNDN);
  if (mpfr_cmp(m, &a.v->right) > 0) mpfr_set(m, &a.v->right, MPFR_RNDN);
  Mp r;
  mpfi_set_fr(r.v, m);  // m has r's precision: exact
  mpfr_clear(m);
  return r;
}
double mid(const Mp& a) {
  mpfr_t m;
  mpfr_init2(m, mpfi_get_prec(a.v) + 2);
  mpfr_add(m, &a.v->left, &a.v->right, MPFR_RNDN);  // exact with 2 extra bits (barring overflow)
  mpfr_div_2ui(m, m, 1, MPFR_RNDN);
  const double d = mpfr_get_d(m, MPFR_RNDN);
  mpfr_clear(m);
  return d;
}
Mp mp_interval_of(double lo, double hi) {
  Mp r;
  mpfi_interv_d(r.v, lo, hi);
  return r;
}

void bisect(const Mp& x, Mp& a, Mp& b) {
  const Mp m = mid_point(x);
  a = x;
  b = x;
  mpfr_set(&a.v->right, &m.v->left, MPFR_RNDU);
  mpfr_set(&b.v->left, &m.v->left, MPFR_RNDD);
}


std::string decimal_down(const Mp& a, int digits) { return mpfr_decimal(&a.v->left, digits, MPFR_RNDD); }
std::string decimal_up(const Mp& a, int digits) { return mpfr_decimal(&a.v->right, digits, MPFR_RNDU); }

}  // namespace gsm
