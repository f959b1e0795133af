#pragma once
// Exact rationals (GMP) and their conversions: the exact path's number type.
#include <gmpxx.h>

#include <string>

#include "reference/core/curve.hpp"

namespace gsm {

using Rational = mpq_class;
using RationalCurve = BSplineCurve<Rational>;
using RationalSpan = PowerSpan<Rational>;

// Parses a JSON number literal (exact decimal) or a string "p/q" / "p"; nullopt-like failure via false.
bool parse_rational(const std::string& text, bool from_string, Rational& out);
// Nearest double (round to nearest even).
double to_double(const Rational& q);
// Largest double <= q and smallest double >= q.
double to_double_down(const Rational& q);
double to_double_up(const Rational& q);
// Decimal string of q with `digits` significant digits, rounded toward -inf (down) or +inf (up).
std::string to_decimal_down(const Rational& q, int digits);
std::string to_decimal_up(const Rational& q, int digits);
// The same curve with exact coordinates and knots (every double is a rational).
RationalCurve exact_copy(const BSplineCurve<double>& c);

}  // namespace gsm
