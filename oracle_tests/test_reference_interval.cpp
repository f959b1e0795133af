// Rigorous intervals and Krawczyk (reference/interval.hpp, reference/krawczyk.hpp).
#include <doctest/doctest.h>

#include "reference/numbers/interval.hpp"
#include "reference/certification/krawczyk.hpp"

using namespace gsm;

TEST_CASE("double intervals enclose 1/3 and 0.1 exactly") {
  const Ivl third = Ivl(1.0) / Ivl(3.0);
  CHECK(third.lo < third.hi);  // 1/3 is not a double: the enclosure cannot be a point
  CHECK(Rational(third.lo) < Rational(1, 3));
  CHECK(Rational(third.hi) > Rational(1, 3));
  const Ivl tenth = Ivl::of(Rational(1, 10));
  CHECK(Rational(tenth.lo) < Rational(1, 10));
  CHECK(Rational(tenth.hi) > Rational(1, 10));
  // 0.1 + 0.2 computed in intervals contains the exact 3/10 (round-to-nearest alone gives 0.30000000000000004).
  const Ivl sum = Ivl::of(Rational(1, 10)) + Ivl::of(Rational(2, 10));
  CHECK(Rational(sum.lo) <= Rational(3, 10));
  CHECK(Rational(sum.hi) >= Rational(3, 10));
  // sqrt(2) enclosure: lo^2 <= 2 <= hi^2 exactly.
  const Ivl r = sqrt(Ivl(2.0));
  CHECK(Rational(r.lo) * Rational(r.lo) <= 2);
  CHECK(Rational(r.hi) * Rational(r.hi) >= 2);
  // Division by an interval holding zero gives the whole line, never a wrong finite answer.
  CHECK(std::isinf((Ivl(1.0) / Ivl(-1.0, 1.0)).hi));
}

TEST_CASE("MPFI intervals enclose 1/3 at high precision") {
  mp_precision() = 200;
  const Mp third = Mp(1.0) / Mp(3.0);
  CHECK(has_zero(third - Mp::of(Rational(1, 3))));
  CHECK(width(third) > 0);
  CHECK(width(third) < 1e-55);
  CHECK(decimal_down(third, 20) == "3.3333333333333333333e-1");
  CHECK(decimal_up(third, 20) == "3.3333333333333333334e-1");
  mp_precision() = 128;
}

TEST_CASE("dual numbers carry interval derivatives") {
  using D = Dual<1, Ivl>;
  const D x = D::variable(Ivl(2.0), 0);
  const D f = x * x * x - x * Ivl(2.0);  // f' = 3x^2 - 2 = 10
  CHECK(f.v.lo <= 4.0);
  CHECK(f.v.hi >= 4.0);
  CHECK(f.d[0].lo <= 10.0);
  CHECK(f.d[0].hi >= 10.0);
}

namespace {
// F(x, y) = (x^2 + y^2 - 4, x - y): roots (±sqrt 2, ±sqrt 2).
void circle_line(const Box<Ivl, 2>& X, Box<Ivl, 2>& F, IMat<Ivl, 2>* J) {
  F = {sqr(X[0]) + sqr(X[1]) - Ivl(4.0), X[0] - X[1]};
  if (J) *J = {{{Ivl(2.0) * X[0], Ivl(2.0) * X[1]}, {Ivl(1.0), Ivl(-1.0)}}};
}
}  // namespace

TEST_CASE("Krawczyk proves a known root and refuses a box with two roots") {
  const Box<Ivl, 2> near{Ivl(1.3, 1.5), Ivl(1.3, 1.5)};
  auto k = krawczyk_step<Ivl, 2>(near, circle_line);
  REQUIRE(k.status == KStatus::proven);
  CHECK(k.K[0].lo <= std::sqrt(2.0));
  CHECK(k.K[0].hi >= std::sqrt(2.0));
  // Iterating contracts to a tight enclosure.
  for (int i = 0; i < 5; ++i) k = krawczyk_step<Ivl, 2>(k.K, circle_line);
  CHECK(width(k.K[0]) < 1e-13);
  // Both roots inside: no proof (and no false exclusion).
  const Box<Ivl, 2> both{Ivl(-2, 2), Ivl(-2, 2)};
  CHECK(krawczyk_step<Ivl, 2>(both, circle_line).status != KStatus::proven);
  CHECK(krawczyk_step<Ivl, 2>(both, circle_line).status != KStatus::excluded);
  // A box without roots is excluded.
  const Box<Ivl, 2> none{Ivl(0.2, 0.3), Ivl(0.2, 0.3)};
  CHECK(krawczyk_step<Ivl, 2>(none, circle_line).status != KStatus::proven);
}
