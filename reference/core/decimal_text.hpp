#pragma once
// Exact decimal numbers as text ("-12.5e-3"), read and compared without any big-number library: the vocabulary
// checks interval bounds with it, and the exact path builds its rationals from it.
#include <optional>
#include <string>

namespace gsm {

// value = (negative ? -1 : 1) * digits * 10^exponent; digits has no leading or trailing zeros ("" for zero).
struct DecimalText {
  bool negative = false;
  std::string digits;
  long exponent = 0;
};

// Magnitudes beyond 10^±400 leave double range; refusing them also keeps 1e999999 from exhausting memory.
constexpr long max_decimal_magnitude = 400;

// Sign, digits, optional fraction, optional exponent of at most 6 digits; nullopt for anything else, and for
// magnitudes beyond max_decimal_magnitude.
std::optional<DecimalText> parse_decimal_text(const std::string& text);

// -1, 0 or +1 as a < b, a == b, a > b.
int compare_decimals(const DecimalText& a, const DecimalText& b);

}  // namespace gsm
