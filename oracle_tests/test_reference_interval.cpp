// Rigorous intervals and Krawczyk (reference/numbers/interval.hpp, reference/certification/krawczyk.hpp).
#include <doctest/doctest.h>

#include "reference/numbers/interval.hpp"
#include "reference/certification/krawczyk.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

using namespace gsm;

TEST_CASE("double intervals enclose 1/3 and 0.1 exactly") {
  const UpwardRounding upward;
  const Ivl third = Ivl(1.0) / Ivl(3.0);
  CHECK(third.inf() < third.sup());  // 1/3 is not a double: the enclosure cannot be a point
  CHECK(Rational(third.inf()) < Rational(1, 3));
  CHECK(Rational(third.sup()) > Rational(1, 3));
  const Ivl tenth = ivl_of(Rational(1, 10));
  CHECK(Rational(tenth.inf()) < Rational(1, 10));
  CHECK(Rational(tenth.sup()) > Rational(1, 10));
  // 0.1 + 0.2 computed in intervals contains the exact 3/10 (round-to-nearest alone gives 0.30000000000000004).
  const Ivl sum = ivl_of(Rational(1, 10)) + ivl_of(Rational(2, 10));
  CHECK(Rational(sum.inf()) <= Rational(3, 10));
  CHECK(Rational(sum.sup()) >= Rational(3, 10));
  // sqrt(2) enclosure: lo^2 <= 2 <= hi^2 exactly.
  const Ivl r = sqrt(Ivl(2.0));
  CHECK(Rational(r.inf()) * Rational(r.inf()) <= 2);
  CHECK(Rational(r.sup()) * Rational(r.sup()) >= 2);
  // Division by an interval holding zero gives the whole line, never a wrong finite answer.
  CHECK(std::isinf((Ivl(1.0) / Ivl(-1.0, 1.0)).sup()));
}

// The rounding measured from outside: each result checked against its exact rational value (GMP), not against
// another floating-point computation. Directed rounding gives the tightest double enclosure, the two neighbouring
// doubles of an exact value that is not a double (the former round-to-nearest-then-one-ulp widening gave up to two
// ulps per side); an exact double result stays a point.
TEST_CASE("under UpwardRounding, Ivl operations enclose the exact result by its neighbouring doubles") {
  auto tight = [](const Ivl& v, const Rational& exact) {
    return Rational(v.inf()) < exact && exact < Rational(v.sup()) && std::nextafter(v.inf(), INFINITY) == v.sup();
  };
  volatile double one = 1.0, two = 2.0, three = 3.0, tenth = 0.1, fifth = 0.2, tiny = 1e-30;
  {
    const UpwardRounding upward;
    CHECK(tight(Ivl(one) / Ivl(three), Rational(1, 3)));
    CHECK(tight(Ivl(two) / Ivl(three), Rational(2, 3)));
    CHECK(tight(-Ivl(one) / Ivl(three), Rational(-1, 3)));
    CHECK(tight(Ivl(tenth) + Ivl(fifth), Rational(0.1) + Rational(0.2)));  // the doubles 0.1 and 0.2, added exactly
    CHECK(tight(Ivl(tenth) * Ivl(three), Rational(0.1) * 3));
    CHECK(tight(Ivl(one) + Ivl(tiny), 1 + Rational(1e-30)));
    CHECK(tight(Ivl(one) - Ivl(tiny), 1 - Rational(1e-30)));
    CHECK(tight(sqr(Ivl(tenth)), Rational(0.1) * Rational(0.1)));
    const Ivl r = sqrt(Ivl(two));
    CHECK(Rational(r.inf()) * Rational(r.inf()) < 2);
    CHECK(Rational(r.sup()) * Rational(r.sup()) > 2);
    CHECK(std::nextafter(r.inf(), INFINITY) == r.sup());
    const Ivl exact = Ivl(0.5) * Ivl(three) + Ivl(0.25);  // 1.75: a double, so a point
    CHECK(exact.inf() == 1.75);
    CHECK(exact.sup() == 1.75);
    // Inside the scope plain doubles round upward too (why plain-double output stays outside the scopes).
    CHECK(one / three == 0.33333333333333337);
  }
  // The scope restores round-to-nearest: 1/3 to nearest is 0.3333333333333333, below 1/3.
  CHECK(one / three == 0.3333333333333333);
  CHECK(Rational(one / three) < Rational(1, 3));
  // Nested scopes restore the mode they found.
  {
    const UpwardRounding outer;
    { const UpwardRounding inner; }
    CHECK(one / three == 0.33333333333333337);
  }
  CHECK(one / three == 0.3333333333333333);
}

TEST_CASE("curve evaluation refuses double intervals outside an UpwardRounding scope") {
  CHECK_THROWS_AS(require_upward_rounding(), std::logic_error);
  const UpwardRounding upward;
  CHECK_NOTHROW(require_upward_rounding());
}

TEST_CASE("MPFI intervals enclose 1/3 at high precision") {
  const MpPrecision scope(200);
  const Mp third = Mp(1.0) / Mp(3.0);
  CHECK(third.bits() == 200);
  CHECK(has_zero(third - Mp::of(Rational(1, 3))));
  CHECK(width(third) > 0);
  CHECK(width(third) < 1e-55);
  CHECK(decimal_down(third, 20) == "3.3333333333333333333e-1");
  CHECK(decimal_up(third, 20) == "3.3333333333333333334e-1");
}

TEST_CASE("MPFI precision: per thread for new values, the highest of the operands for results") {
  CHECK(MpPrecision::bits() == 128);
  Mp wide;
  {
    const MpPrecision outer(300);
    wide = Mp(1.0) / Mp(3.0);
    {
      const MpPrecision inner(60);
      CHECK(Mp::of(Rational(1, 3)).bits() == 60);
      CHECK((Mp(1.0) + wide).bits() == 300);  // the result keeps the wider operand's precision
      mpfr_prec_t elsewhere = 0;
      std::thread([&] { elsewhere = MpPrecision::bits(); }).join();
      CHECK(elsewhere == 128);  // other threads are not affected
    }
    CHECK(MpPrecision::bits() == 300);
  }
  CHECK(MpPrecision::bits() == 128);
  CHECK(Mp(wide, 64).bits() == 64);
  CHECK(has_zero(Mp(wide, 64) - Mp::of(Rational(1, 3))));  // rounded outward
  const Mp& same = wide;
  wide = same;  // self-assignment keeps the value
  CHECK(has_zero(wide - Mp::of(Rational(1, 3))));
  CHECK(width(wide) < 1e-85);
}

TEST_CASE("dual numbers carry interval derivatives") {
  const UpwardRounding upward;
  using D = Dual<1, Ivl>;
  const D x = D::variable(Ivl(2.0), 0);
  const D f = x * x * x - x * Ivl(2.0);  // f' = 3x^2 - 2 = 10
  CHECK(f.v.inf() <= 4.0);
  CHECK(f.v.sup() >= 4.0);
  CHECK(f.d[0].inf() <= 10.0);
  CHECK(f.d[0].sup() >= 10.0);
}

namespace {
// F(x, y) = (x^2 + y^2 - 4, x - y): roots (±sqrt 2, ±sqrt 2).
void circle_line(const Box<Ivl, 2>& X, Box<Ivl, 2>& F, IMat<Ivl, 2>* J) {
  F = {sqr(X[0]) + sqr(X[1]) - Ivl(4.0), X[0] - X[1]};
  if (J) *J = {{{Ivl(2.0) * X[0], Ivl(2.0) * X[1]}, {Ivl(1.0), Ivl(-1.0)}}};
}
}  // namespace

TEST_CASE("Krawczyk proves a known root and refuses a box with two roots") {
  const UpwardRounding upward;
  const Box<Ivl, 2> near{Ivl(1.3, 1.5), Ivl(1.3, 1.5)};
  auto k = krawczyk_step<Ivl, 2>(near, circle_line);
  REQUIRE(k.status == KStatus::proven);
  CHECK(Rational(k.K[0].inf()) * Rational(k.K[0].inf()) <= 2);
  CHECK(Rational(k.K[0].sup()) * Rational(k.K[0].sup()) >= 2);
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
