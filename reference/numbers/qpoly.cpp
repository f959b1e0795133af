#include "reference/numbers/qpoly.hpp"

#include <cassert>

namespace gsm {

QPoly::QPoly(std::vector<Rational> coeff) : c(std::move(coeff)) {
  while (!c.empty() && c.back() == 0) c.pop_back();
}

Rational QPoly::operator()(const Rational& s) const {
  Rational r = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) r = r * s + *it;
  return r;
}

QPoly QPoly::derivative() const {
  std::vector<Rational> d;
  for (std::size_t k = 1; k < c.size(); ++k) d.push_back(c[k] * static_cast<long>(k));
  return QPoly(std::move(d));
}

QPoly operator+(const QPoly& a, const QPoly& b) {
  std::vector<Rational> r(std::max(a.c.size(), b.c.size()), Rational(0));
  for (std::size_t i = 0; i < a.c.size(); ++i) r[i] += a.c[i];
  for (std::size_t i = 0; i < b.c.size(); ++i) r[i] += b.c[i];
  return QPoly(std::move(r));
}
QPoly operator-(const QPoly& a, const QPoly& b) { return a + Rational(-1) * b; }
QPoly operator*(const QPoly& a, const QPoly& b) {
  if (a.is_zero() || b.is_zero()) return {};
  std::vector<Rational> r(a.c.size() + b.c.size() - 1, Rational(0));
  for (std::size_t i = 0; i < a.c.size(); ++i)
    for (std::size_t j = 0; j < b.c.size(); ++j) r[i + j] += a.c[i] * b.c[j];
  return QPoly(std::move(r));
}
QPoly operator*(const Rational& k, const QPoly& a) {
  std::vector<Rational> r = a.c;
  for (auto& x : r) x *= k;
  return QPoly(std::move(r));
}

void divide(const QPoly& a, const QPoly& b, QPoly& quotient, QPoly& remainder) {
  assert(!b.is_zero());
  std::vector<Rational> r = a.c;
  std::vector<Rational> q(a.c.size() >= b.c.size() ? a.c.size() - b.c.size() + 1 : 0, Rational(0));
  for (int k = static_cast<int>(q.size()) - 1; k >= 0; --k) {
    const Rational f = r[k + b.c.size() - 1] / b.leading();
    q[k] = f;
    for (std::size_t i = 0; i < b.c.size(); ++i) r[k + i] -= f * b.c[i];
  }
  quotient = QPoly(std::move(q));
  remainder = QPoly(std::move(r));
}

namespace {
// The positive multiple of p with coprime integer coefficients. Remainder sequences rescaled this way keep their
// roots and, the factor being positive, their signs; unscaled, their rational coefficients grow so fast that
// high-degree sequences (dκ/du numerators of degree 4p - 6) take minutes instead of seconds.
QPoly primitive(QPoly p) {
  if (p.is_zero()) return p;
  mpz_class denominators = 1, numerators = 0;
  for (const auto& x : p.c) mpz_lcm(denominators.get_mpz_t(), denominators.get_mpz_t(), x.get_den_mpz_t());
  for (const auto& x : p.c) mpz_gcd(numerators.get_mpz_t(), numerators.get_mpz_t(), x.get_num_mpz_t());
  const Rational factor(denominators, numerators);  // positive: both are
  for (auto& x : p.c) x *= factor;
  return p;
}

// The remainder of a by b (integer coefficients) times a positive integer: lc(b)^2k multiples of a are reduced by
// integer multiples of b, so no coefficient is ever a fraction. Same sign as the true remainder, as lc(b)^2 > 0.
QPoly positive_pseudo_remainder(const QPoly& a, const QPoly& b) {
  std::vector<Rational> r = a.c;
  const std::size_t nb = b.c.size();
  const mpz_class lead = b.leading().get_num(), lead2 = lead * lead;
  while (r.size() >= nb) {
    const mpz_class top = r.back().get_num();
    const std::size_t shift = r.size() - nb;
    // r <- lead^2 r - top lead x^shift b: the top coefficient cancels; scaling by lead^2 keeps the sign.
    for (auto& x : r) x *= lead2;
    for (std::size_t i = 0; i < nb; ++i) r[shift + i] -= Rational(top * lead) * b.c[i];
    r.pop_back();
    while (!r.empty() && r.back() == 0) r.pop_back();
  }
  return QPoly(std::move(r));
}
}  // namespace

QPoly monic_gcd(QPoly a, QPoly b) {
  a = primitive(std::move(a));
  b = primitive(std::move(b));
  while (!b.is_zero()) {
    QPoly r = positive_pseudo_remainder(a, b);
    a = std::move(b);
    b = primitive(std::move(r));
  }
  if (a.is_zero()) return a;
  return Rational(1 / a.leading()) * a;
}

QPoly square_free(const QPoly& p) {
  if (p.degree() <= 0) return p;
  QPoly q, r;
  divide(p, monic_gcd(p, p.derivative()), q, r);
  return Rational(1 / q.leading()) * q;
}

int sign(const Rational& q) { return sgn(q); }

namespace {
std::vector<QPoly> sturm_sequence(const QPoly& p) {
  std::vector<QPoly> seq{primitive(p), primitive(p.derivative())};
  while (!seq.back().is_zero())
    seq.push_back(primitive(Rational(-1) * positive_pseudo_remainder(seq[seq.size() - 2], seq.back())));
  seq.pop_back();
  return seq;
}

// Sign of f(s) for f with integer coefficients (the primitive sequences below): s = a / b with b > 0, so it is
// the sign of b^d f(a / b) = sum c_k a^k b^(d-k), evaluated by Horner in integers (no rational canonicalisation).
int sign_at(const QPoly& f, const Rational& s) {
  if (f.is_zero()) return 0;
  const mpz_class& a = s.get_num();
  const mpz_class& b = s.get_den();
  mpz_class h = f.c.back().get_num(), b_power = 1;
  for (std::size_t k = f.c.size() - 1; k-- > 0;) {
    b_power *= b;
    h = h * a + f.c[k].get_num() * b_power;
  }
  return sgn(h);
}

int sign_variations(const std::vector<QPoly>& seq, const Rational& s) {
  int count = 0, last = 0;
  for (const auto& f : seq) {
    const int v = sign_at(f, s);
    if (v == 0) continue;
    if (last != 0 && v != last) ++count;
    last = v;
  }
  return count;
}
}  // namespace

int count_roots(const QPoly& p, const Rational& a, const Rational& b) {
  assert(!p.is_zero());
  const QPoly f = square_free(p);
  if (f.degree() <= 0) return 0;
  const auto seq = sturm_sequence(f);
  // Sturm counts roots in (a, b]; add a root at a itself.
  return sign_variations(seq, a) - sign_variations(seq, b) + (f(a) == 0 ? 1 : 0);
}

int sign_right_of(const QPoly& p, const Rational& s) {
  for (QPoly d = p; !d.is_zero(); d = d.derivative())
    if (const int v = sign(d(s))) return v;
  return 0;
}

int sign_left_of(const QPoly& p, const Rational& s) {
  int flip = 1;
  for (QPoly d = p; !d.is_zero(); d = d.derivative(), flip = -flip)
    if (const int v = sign(d(s))) return v * flip;
  return 0;
}

std::vector<IsolatingInterval> isolate_roots(const QPoly& f, const Rational& a, const Rational& b) {
  std::vector<IsolatingInterval> roots;
  if (f.degree() <= 0) return roots;
  const auto seq = sturm_sequence(f);
  // Bisection on Sturm counts of the half-open (lo, hi]; roots at a and b are excluded by the caller's interval.
  struct Piece {
    Rational lo, hi;
    int count;
  };
  std::vector<Piece> stack{{a, b, sign_variations(seq, a) - sign_variations(seq, b) - (f(b) == 0 ? 1 : 0)}};
  while (!stack.empty()) {
    Piece piece = stack.back();
    stack.pop_back();
    if (piece.count == 0) continue;
    if (piece.count == 1 && f(piece.hi) != 0 && f(piece.lo) != 0) {
      roots.push_back({piece.lo, piece.hi});
      continue;
    }
    const Rational mid = (piece.lo + piece.hi) / 2;
    const int right = sign_variations(seq, mid) - sign_variations(seq, piece.hi) - (f(piece.hi) == 0 ? 1 : 0);
    const bool at_mid = f(mid) == 0;
    if (at_mid) roots.push_back({mid, mid});
    const int left = piece.count - right - (at_mid ? 1 : 0);
    stack.push_back({mid, piece.hi, right});
    stack.push_back({piece.lo, mid, left});
  }
  std::sort(roots.begin(), roots.end(), [](const auto& x, const auto& y) { return x.lo < y.lo; });
  return roots;
}

void refine(const QPoly& f, IsolatingInterval& root, const Rational& width) {
  if (root.lo == root.hi) return;
  int sign_lo = sign(f(root.lo));
  while (root.hi - root.lo > width) {
    const Rational mid = (root.lo + root.hi) / 2;
    const int v = sign(f(mid));
    if (v == 0) {
      root.lo = root.hi = mid;
      return;
    }
    if (v == sign_lo) root.lo = mid;
    else root.hi = mid;
  }
}

}  // namespace gsm
