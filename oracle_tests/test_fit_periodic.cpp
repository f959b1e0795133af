// Periodic cubic B-spline fit: tolerance, orientation, simplicity, the knot convention, JSON, invariance.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "reference/core/curve_eval.hpp"
#include "robust/fit/periodic_fit.hpp"
#include "robust/fit/region_fit.hpp"
#include "robust/fit/shape_input.hpp"

using gsm::fit::FitOptions;
using gsm::fit::fit_periodic_cubic;
using Poly = std::vector<gsm::Vec2>;

namespace {
Poly flower(int m, double a = 0.3, int petals = 5) {
  Poly p;
  for (int i = 0; i < m; ++i) {
    const double t = 2 * M_PI * i / m, r = 1 + a * std::cos(petals * t);
    p.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return p;
}
double sampled_area(const gsm::BSplineCurve<double>& c) {
  const gsm::CurveEvaluator eval(c);
  double area = 0;
  const int k = 64 * static_cast<int>(c.span_count());
  for (int i = 0; i < k; ++i) {
    const auto a = eval.point(c.period() * i / k), b = eval.point(c.period() * (i + 1) / k);
    area += a[0] * b[1] - a[1] * b[0];
  }
  return area / 2;
}
}  // namespace

TEST_CASE("circle and flowers fit within tolerance as simple counter-clockwise curves of positive speed") {
  for (const Poly& p : {flower(200, 0.0), flower(300), flower(400, 0.45, 7)}) {
    const auto r = fit_periodic_cubic(p, FitOptions{});
    CHECK(r.converged);
    CHECK(r.max_error <= r.tolerance);
    CHECK(r.simple);
    CHECK(r.min_speed > 0);
    CHECK(sampled_area(r.curve) > 0);
    CHECK(r.control_points == static_cast<int>(r.curve.control_points.size()));
    CHECK(r.curve.knots.size() == r.curve.control_points.size() + 1);
  }
  // A wavier shape needs more control points than a circle at the same relative tolerance.
  CHECK(fit_periodic_cubic(flower(400, 0.45, 7), {}).control_points > fit_periodic_cubic(flower(200, 0.0), {}).control_points);
}

TEST_CASE("a clockwise polyline gives a counter-clockwise curve") {
  Poly p = flower(300);
  std::reverse(p.begin(), p.end());
  const auto r = fit_periodic_cubic(p, {});
  CHECK(r.converged);
  CHECK(sampled_area(r.curve) > 0);
}

TEST_CASE("tighter tolerance gives more control points and smaller error") {
  FitOptions loose, tight;
  loose.relative_tolerance = 1e-2;
  tight.relative_tolerance = 1e-4;
  const auto a = fit_periodic_cubic(flower(500), loose), b = fit_periodic_cubic(flower(500), tight);
  CHECK(a.converged);
  CHECK(b.converged);
  CHECK(b.control_points > a.control_points);
  CHECK(b.max_error < a.max_error);
}

TEST_CASE("fits are degree-3 curves with knots 0, 1, ..., n (gsm.curve/1)") {
  const auto r = fit_periodic_cubic(flower(300), {});
  CHECK(r.curve.degree == 3);
  REQUIRE(r.curve.knots.size() == r.curve.control_points.size() + 1);
  for (std::size_t i = 0; i < r.curve.knots.size(); ++i) CHECK(r.curve.knots[i] == static_cast<double>(i));
}

TEST_CASE("rigid motion and uniform scaling keep the control count and scale the error") {
  const Poly p = flower(300);
  const auto base = fit_periodic_cubic(p, {});
  Poly q;
  const double c = std::cos(0.7), s = std::sin(0.7), k = 37.5;
  for (const auto& x : p) q.push_back({k * (c * x[0] - s * x[1]) + 100, k * (s * x[0] + c * x[1]) - 3});
  const auto moved = fit_periodic_cubic(q, {});
  CHECK(moved.control_points == base.control_points);
  CHECK(moved.max_error == doctest::Approx(k * base.max_error).epsilon(1e-3));
}

TEST_CASE("polylines no curve fits are refused, saying why") {
  CHECK_THROWS_WITH_AS(fit_periodic_cubic(Poly{{0, 0}, {1, 0}}, {}), "fewer than 3 distinct points",
                       gsm::fit::UnfittablePolyline);
  CHECK_THROWS_WITH_AS(fit_periodic_cubic(Poly{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {}), "the outline encloses zero area",
                       gsm::fit::UnfittablePolyline);
  CHECK_THROWS_WITH_AS(fit_periodic_cubic(Poly{{0, 0}, {1, NAN}, {0, 1}}, {}), "a non-finite coordinate",
                       gsm::fit::UnfittablePolyline);
}

TEST_CASE("gsm.curve/1 JSON round trip with exact doubles") {
  const auto r = fit_periodic_cubic(flower(300), {});
  const auto path = (std::filesystem::temp_directory_path() / "gsm_fit_curve_test.json").string();
  gsm::fit::write_curve_json(path, r);
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["schema"] == "gsm.curve/1");
  CHECK(j["degree"] == 3);
  REQUIRE(j["control_points"].size() == r.curve.control_points.size());
  for (std::size_t i = 0; i < r.curve.control_points.size(); ++i) {
    CHECK(j["control_points"][i][0].get<double>() == r.curve.control_points[i][0]);
    CHECK(j["control_points"][i][1].get<double>() == r.curve.control_points[i][1]);
  }
  CHECK(j["knots"].size() == r.curve.control_points.size() + 1);
  CHECK(j["fit_error"].get<double>() == r.max_error);
  std::filesystem::remove(path);
}

TEST_CASE("max_vertex_deviation (grid search) equals the brute-force nearest-vertex distance") {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<gsm::Vec2> a, b;
    const int na = 1 + trial * 7, nb = 1 + (trial * 13) % 97;
    for (int i = 0; i < nb; ++i) b.push_back({next() * 10 - 5, next() * (trial % 3 == 0 ? 0.01 : 3)});
    for (int i = 0; i < na; ++i) a.push_back({next() * 30 - 15, next() * 12 - 6});  // many outside b's box
    double brute = 0;
    for (const auto& p : a) {
      double best = INFINITY;
      for (const auto& q : b) best = std::min(best, std::hypot(p[0] - q[0], p[1] - q[1]));
      brute = std::max(brute, best);
    }
    CHECK(gsm::max_vertex_deviation(a, b) == brute);
  }
}

TEST_CASE("a needle narrower than the tolerance fits on refined knots, also as a hole run clockwise") {
  // A unit square with a needle 0.4 long and 1e-4 wide (the tolerance is 3.4e-3): no uniform fit up to 400 control
  // points follows it without looping.
  const Poly needle{{0, 0}, {1, 0}, {1, 0.5 - 0.5e-4}, {1.4, 0.5}, {1, 0.5 + 0.5e-4}, {1, 1}, {0, 1}};
  const auto r = fit_periodic_cubic(needle, {});
  CHECK(r.converged);
  CHECK(r.simple);
  CHECK(r.max_error <= r.tolerance);
  CHECK(r.control_points <= FitOptions{}.max_control_points);
  std::vector<double> spans;
  for (std::size_t k = 0; k + 1 < r.curve.knots.size(); ++k) spans.push_back(r.curve.knots[k + 1] - r.curve.knots[k]);
  CHECK(*std::min_element(spans.begin(), spans.end()) < *std::max_element(spans.begin(), spans.end()));
  CHECK(sampled_area(r.curve) > 0);

  const Poly outer{{-1, -1}, {3, -1}, {3, 3}, {-1, 3}};
  FitOptions options;
  options.tolerance = r.tolerance;
  const auto region = gsm::fit::fit_region({outer, needle}, {"outer", "holes[0]"}, options);
  CHECK(region.problem.empty());
  REQUIRE(region.holes.size() == 1);
  const auto& hole = region.holes[0].curve;
  CHECK(sampled_area(hole) < 0);
  CHECK(sampled_area(hole) == doctest::Approx(-sampled_area(r.curve)).epsilon(1e-9));
  // Run backwards over the same parameter range: the clockwise hole passes the counter-clockwise fit's points.
  const gsm::CurveEvaluator forward(r.curve), backward(hole);
  std::vector<gsm::Vec2> dense;
  for (int j = 0; j < 100000; ++j) dense.push_back(forward.point(r.curve.knots.front() + r.curve.period() * j / 100000));
  for (int i = 0; i < 50; ++i) {
    const auto p = backward.point(hole.knots.front() + hole.period() * i / 50);
    double nearest = INFINITY;
    for (const auto& q : dense) nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
    CHECK(nearest < 1e-4);
  }
}
