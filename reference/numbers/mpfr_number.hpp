#pragma once
// MPFR scratch numbers for directed conversions (endpoint widths and midpoints, rationals to doubles and decimals).
#include <boost/multiprecision/mpfr.hpp>

namespace gsm {

// Boost.Multiprecision's MPFR backend owns the number; only MPFR's own calls on it (through data()) are used, never
// Boost's arithmetic, for the reasons given at Mp (reference/numbers/interval.hpp).
using MpfrNumber = boost::multiprecision::backends::mpfr_float_backend<0>;

// A number of exactly `bits` bits (Boost counts precision in decimal digits, which cannot say 53 bits), NaN.
inline MpfrNumber mpfr_number(mpfr_prec_t bits) {
  MpfrNumber x;
  mpfr_set_prec(x.data(), bits);
  return x;
}

}  // namespace gsm
