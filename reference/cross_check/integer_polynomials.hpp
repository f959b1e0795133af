#pragma once
// Power-form coordinates as integer coefficients: multiplied by one positive integer (the lcm of the
// denominators), which moves no root of an expression homogeneous in them and no sign. Spans that meet in one
// equation must share the multiplier.
#include <CGAL/Gmpz.h>

#include <array>
#include <vector>

#include "reference/numbers/rational.hpp"

namespace gsm {

inline mpz_class common_denominator(const std::vector<RationalSpan>& spans) {
  mpz_class common = 1;
  for (const auto& span : spans)
    for (const auto& axis : span.coeff)
      for (const Rational& c : axis) mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), c.get_den_mpz_t());
  return common;
}

inline std::array<std::vector<CGAL::Gmpz>, 2> integer_coordinates(const RationalSpan& span, const mpz_class& common) {
  std::array<std::vector<CGAL::Gmpz>, 2> out;
  for (std::size_t a = 0; a < 2; ++a)
    for (const Rational& c : span.coeff[a]) {
      const mpz_class v = c.get_num() * (common / c.get_den());
      out[a].push_back(CGAL::Gmpz(v.get_mpz_t()));
    }
  return out;
}

}  // namespace gsm
