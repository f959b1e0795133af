#include "reference/numbers/rational.hpp"

#include "reference/core/decimal_text.hpp"
#include "reference/numbers/decimal.hpp"
#include "reference/numbers/mpfr_number.hpp"

#include <cctype>
#include <optional>
#include <vector>

namespace gsm {

namespace {
bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

bool parse_decimal(const std::string& text, Rational& out) {
  const std::optional<DecimalText> d = parse_decimal_text(text);
  if (!d) return false;
  if (d->digits.empty()) {
    out = 0;
    return true;
  }
  const mpz_class mantissa(d->digits, 10);
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(d->exponent < 0 ? -d->exponent : d->exponent));
  out = d->exponent < 0 ? Rational(mantissa, power) : Rational(mantissa * power);
  out.canonicalize();
  if (d->negative) out = -out;
  return true;
}

double to_double_rounded(const Rational& q, mpfr_rnd_t mode) {
  MpfrNumber x = mpfr_number(53);
  mpfr_set_q(x.data(), q.get_mpq_t(), mode);
  return mpfr_get_d(x.data(), mode);
}

std::string to_decimal(const Rational& q, int digits, mpfr_rnd_t mode) {
  // Enough binary precision that rounding to `digits` decimals is decided by the second, directed rounding.
  MpfrNumber x = mpfr_number(static_cast<mpfr_prec_t>(digits * 3.33) + 64);
  mpfr_set_q(x.data(), q.get_mpq_t(), mode);
  return mpfr_decimal(x.data(), digits, mode);
}
}  // namespace

std::string mpfr_decimal(mpfr_srcptr x, int digits, mpfr_rnd_t mode) {
  if (mpfr_zero_p(x)) return "0";
  if (mpfr_inf_p(x)) return mpfr_sgn(x) > 0 ? "inf" : "-inf";
  mpfr_exp_t exp10 = 0;
  char* raw = mpfr_get_str(nullptr, &exp10, 10, static_cast<std::size_t>(digits), x, mode);
  std::string m(raw);
  mpfr_free_str(raw);
  std::string sign;
  if (m[0] == '-') {
    sign = "-";
    m.erase(0, 1);
  }
  // m = d1 d2 ... : value 0.d1d2... * 10^exp10; write as d1.d2...e(exp10-1)
  while (m.size() > 1 && m.back() == '0') m.pop_back();
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, GCC bug 105329) on "literal" + std::string&&.
  std::string s = sign;
  s += m[0];
  if (m.size() > 1) {
    s += '.';
    s.append(m, 1);
  }
  if (exp10 - 1 != 0) {
    s += 'e';
    s += std::to_string(static_cast<long>(exp10) - 1);
  }
  return s;
}

bool parse_rational(const std::string& text, bool from_string, Rational& out) {
  if (!from_string) return parse_decimal(text, out);
  const auto slash = text.find('/');
  std::string num = text.substr(0, slash), den = slash == std::string::npos ? "1" : text.substr(slash + 1);
  std::string num_digits = (!num.empty() && (num[0] == '-' || num[0] == '+')) ? num.substr(1) : num;
  if (!all_digits(num_digits) || !all_digits(den)) return parse_decimal(text, out) && slash == std::string::npos;
  if (num_digits.size() > max_decimal_magnitude || den.size() > max_decimal_magnitude) return false;
  mpz_class d(den, 10);
  if (d == 0) return false;
  out = Rational(mpz_class(num_digits, 10), d);
  out.canonicalize();
  if (!num.empty() && num[0] == '-') out = -out;
  return true;
}

double to_double(const Rational& q) { return to_double_rounded(q, MPFR_RNDN); }
double to_double_down(const Rational& q) { return to_double_rounded(q, MPFR_RNDD); }
double to_double_up(const Rational& q) { return to_double_rounded(q, MPFR_RNDU); }
std::string to_decimal_down(const Rational& q, int digits) { return to_decimal(q, digits, MPFR_RNDD); }
std::string to_decimal_up(const Rational& q, int digits) { return to_decimal(q, digits, MPFR_RNDU); }

RationalCurve exact_copy(const BSplineCurve<double>& c) {
  RationalCurve r;
  r.degree = c.degree;
  for (const auto& p : c.control_points) r.control_points.push_back({Rational(p[0]), Rational(p[1])});
  for (double t : c.knots) r.knots.push_back(Rational(t));
  return r;
}

}  // namespace gsm
