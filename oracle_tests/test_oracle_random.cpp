// Seeded random star-shaped curves of degrees 2..5 with non-uniform knots: fast path against exact path.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "robust/medial/fast_medial.hpp"

using namespace gsm;

namespace {

// Control points on a wobbly circle, coordinates rounded to 1/1000 so the exact input is a short decimal.
RationalCurve random_star(std::mt19937& rng, int degree, int count) {
  std::uniform_real_distribution<double> radius(1.4, 2.6), step(0.6, 1.4);
  RationalCurve c;
  c.degree = degree;
  for (int k = 0; k < count; ++k) {
    const double angle = 2 * M_PI * k / count, r = radius(rng);
    c.control_points.push_back({Rational(std::lround(1000 * r * std::cos(angle)), 1000),
                                Rational(std::lround(1000 * r * std::sin(angle)), 1000)});
  }
  Rational t = 0;
  c.knots.push_back(t);
  for (int k = 0; k < count; ++k) c.knots.push_back(t += Rational(std::lround(100 * step(rng)), 100));
  return c;
}

}  // namespace

TEST_CASE("random curves: every certified exact point is found by the fast path, nothing extra") {
  std::mt19937 rng(20261214);
  int curves = 0;
  for (int degree = 2; degree <= 5; ++degree)
    for (int trial = 0; trial < 3; ++trial) {
      const int count = 8 + 4 * trial;
      const RationalCurve input = random_star(rng, degree, count);
      const std::string name = "random degree " + std::to_string(degree) + " with " + std::to_string(count) + " spans #" +
                               std::to_string(trial);
      INFO(name);
      LoadedCurve curve;
      try {
        curve = load_curve(input, name);
      } catch (const InputError& e) {
        MESSAGE(name << " refused by validation: " << e.what());  // a random wobble may self-intersect
        continue;
      }
      ++curves;
      const MedialResult exact = solve_exact(curve);
      const MedialResult fast = solve_fast(curve.fast_view());
      gsm::oracle::check_fast_against_exact(fast, exact);
      gsm::oracle::check_tree_count(exact);
      gsm::oracle::check_tree_count(fast);
    }
  CHECK(curves >= 10);
}
