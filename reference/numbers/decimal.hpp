#pragma once
// Decimal strings of MPFR numbers with directed rounding: how every enclosure bound is written.
#include <mpfr.h>

#include <string>

namespace gsm {

// `digits` significant digits of x rounded with `mode` (MPFR_RNDD for a lower bound, MPFR_RNDU for an upper one),
// as "d.ddde±N" with trailing zeros dropped; "0", "inf" and "-inf" as such.
std::string mpfr_decimal(mpfr_srcptr x, int digits, mpfr_rnd_t mode);

}  // namespace gsm
