#pragma once
// Exact univariate polynomials over Q (power basis, coeff[k] of s^k) and the exact tools the reference path
// needs on them: gcd, square-free part, Sturm root counts and one-sided signs. Degrees here are small (<= 4p).
#include <vector>

#include "reference/numbers/rational.hpp"

namespace gsm {

struct QPoly {
  std::vector<Rational> c;  // no trailing zeros; the zero polynomial is empty

  QPoly() = default;
  explicit QPoly(std::vector<Rational> coeff);
  int degree() const { return static_cast<int>(c.size()) - 1; }  // -1 for zero
  bool is_zero() const { return c.empty(); }
  Rational operator()(const Rational& s) const;
  QPoly derivative() const;
  const Rational& leading() const { return c.back(); }
};

QPoly operator+(const QPoly& a, const QPoly& b);
QPoly operator-(const QPoly& a, const QPoly& b);
QPoly operator*(const QPoly& a, const QPoly& b);
QPoly operator*(const Rational& k, const QPoly& a);
// Euclidean division a = q b + r over Q.
void divide(const QPoly& a, const QPoly& b, QPoly& quotient, QPoly& remainder);
QPoly monic_gcd(QPoly a, QPoly b);
QPoly square_free(const QPoly& p);  // p / gcd(p, p'), monic

int sign(const Rational& q);
// Distinct real roots of p in the closed interval [a, b] (p non-zero), by a Sturm sequence.
int count_roots(const QPoly& p, const Rational& a, const Rational& b);
// Sign of p on (s, s + δ) resp. (s - δ, s) for all small δ > 0: the first non-zero derivative decides.
int sign_right_of(const QPoly& p, const Rational& s);
int sign_left_of(const QPoly& p, const Rational& s);

// The distinct real roots of a square-free p in the open interval (a, b), each as a rational isolating interval
// [lo, hi] with p(lo), p(hi) != 0 (or lo == hi for an exact rational root), sorted.
struct IsolatingInterval {
  Rational lo, hi;
};
std::vector<IsolatingInterval> isolate_roots(const QPoly& square_free_p, const Rational& a, const Rational& b);
// Halves an isolating interval until hi - lo <= width (exact signs; stops early on an exact rational root).
void refine(const QPoly& square_free_p, IsolatingInterval& root, const Rational& width);

}  // namespace gsm
