#include "reference/core/decimal_text.hpp"

#include <algorithm>
#include <cctype>

namespace gsm {

namespace {
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Compares |a| and |b|, both non-zero: first by the position of the leading digit, then digit by digit.
int compare_magnitudes(const DecimalText& a, const DecimalText& b) {
  const long lead_a = a.exponent + static_cast<long>(a.digits.size());
  const long lead_b = b.exponent + static_cast<long>(b.digits.size());
  if (lead_a != lead_b) return lead_a < lead_b ? -1 : 1;
  const std::size_t n = std::max(a.digits.size(), b.digits.size());
  for (std::size_t k = 0; k < n; ++k) {
    const char da = k < a.digits.size() ? a.digits[k] : '0';
    const char db = k < b.digits.size() ? b.digits[k] : '0';
    if (da != db) return da < db ? -1 : 1;
  }
  return 0;
}
}  // namespace

std::optional<DecimalText> parse_decimal_text(const std::string& text) {
  std::size_t i = 0;
  DecimalText d;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) d.negative = text[i++] == '-';
  std::string whole, fraction;
  while (i < text.size() && is_digit(text[i])) whole += text[i++];
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) fraction += text[i++];
    if (fraction.empty()) return std::nullopt;
  }
  if (whole.empty()) return std::nullopt;
  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exponent_negative = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) exponent_negative = text[i++] == '-';
    std::string exponent_digits;
    while (i < text.size() && is_digit(text[i])) exponent_digits += text[i++];
    if (exponent_digits.empty() || exponent_digits.size() > 6) return std::nullopt;
    exponent = std::stol(exponent_digits) * (exponent_negative ? -1 : 1);
  }
  if (i != text.size()) return std::nullopt;
  std::string digits = whole + fraction;
  exponent -= static_cast<long>(fraction.size());
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return DecimalText{};  // zero, sign dropped
  digits.erase(0, first);
  const std::size_t last = digits.find_last_not_of('0');
  exponent += static_cast<long>(digits.size() - 1 - last);
  digits.erase(last + 1);
  const long magnitude = static_cast<long>(digits.size()) + exponent;
  if (magnitude > max_decimal_magnitude || magnitude < -max_decimal_magnitude) return std::nullopt;
  d.digits = std::move(digits);
  d.exponent = exponent;
  return d;
}

int compare_decimals(const DecimalText& a, const DecimalText& b) {
  const int sign_a = a.digits.empty() ? 0 : (a.negative ? -1 : 1);
  const int sign_b = b.digits.empty() ? 0 : (b.negative ? -1 : 1);
  if (sign_a != sign_b) return sign_a < sign_b ? -1 : 1;
  if (sign_a == 0) return 0;
  const int m = compare_magnitudes(a, b);
  return sign_a > 0 ? m : -m;
}

}  // namespace gsm
