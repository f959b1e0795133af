// Slice boundaries with needles, near-touching and self-crossing parts (fixtures/shapes/slices): `gsm fit` writes a
// curve for each, and this test measures the written curves with its own evaluation, crossing test and distances;
// the exact loader then accepts them.
// Also: a curve whose simplicity the exact loader cannot decide quickly is refused, and the refusal comes (no hang).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "oracle_tests/cli_run.hpp"

using gsm::testing::fixture;
using gsm::testing::run_cli;
using P = std::array<double, 2>;

namespace {

struct Curve {
  std::vector<P> control;
  std::vector<double> knots;  // t_0..t_n, periodic
};

double knot(const Curve& c, long i) {
  const long n = static_cast<long>(c.control.size());
  const long r = ((i % n) + n) % n, q = (i - r) / n;
  return c.knots[r] + q * (c.knots[n] - c.knots[0]);
}

// Point and first derivative on span k at u (de Boor on the periodic extension, degree 3).
std::array<P, 2> evaluate(const Curve& c, long k, double u) {
  const long n = static_cast<long>(c.control.size());
  auto de_boor = [&](int degree, std::vector<P> d, long first) {
    for (int r = 1; r <= degree; ++r)
      for (int j = degree; j >= r; --j) {
        const long i = first + j;
        const double a = (u - knot(c, i)) / (knot(c, i + degree + 1 - r) - knot(c, i));
        for (int x = 0; x < 2; ++x) d[j][x] = (1 - a) * d[j - 1][x] + a * d[j][x];
      }
    return d[degree];
  };
  std::vector<P> d(4), q(3);
  for (int j = 0; j < 4; ++j) d[j] = c.control[((k - 3 + j) % n + n) % n];
  // The derivative is the degree-2 spline on the differences 3 (P_i - P_{i-1}) / (t_{i+3} - t_i).
  for (int j = 0; j < 3; ++j) {
    const long i = k - 2 + j;
    const double w = 3 / (knot(c, i + 3) - knot(c, i));
    for (int x = 0; x < 2; ++x) q[j][x] = w * (d[j + 1][x] - d[j][x]);
  }
  return {de_boor(3, d, k - 3), de_boor(2, q, k - 2)};
}

Curve curve_of(const nlohmann::json& j) {
  REQUIRE(j.at("degree") == 3);
  Curve c;
  for (const auto& p : j.at("control_points")) c.control.push_back({p[0].get<double>(), p[1].get<double>()});
  for (const auto& t : j.at("knots")) c.knots.push_back(t.get<double>());
  REQUIRE(c.knots.size() == c.control.size() + 1);
  return c;
}

double cross(const P& a, const P& b, const P& c) { return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); }

double point_segment(const P& p, const P& a, const P& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

double nearest_on_loop(const P& p, const std::vector<P>& loop) {
  double best = INFINITY;
  for (std::size_t i = 0; i < loop.size(); ++i) best = std::min(best, point_segment(p, loop[i], loop[(i + 1) % loop.size()]));
  return best;
}

// Some two non-adjacent edges of the closed polygon cross or touch (brute force over bounding-box overlaps).
bool crosses_itself(const std::vector<P>& p) {
  const std::size_t m = p.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      const P &a = p[i], &b = p[(i + 1) % m], &c = p[j], &d = p[(j + 1) % m];
      if (std::max(a[0], b[0]) < std::min(c[0], d[0]) || std::max(c[0], d[0]) < std::min(a[0], b[0]) ||
          std::max(a[1], b[1]) < std::min(c[1], d[1]) || std::max(c[1], d[1]) < std::min(a[1], b[1]))
        continue;
      if ((cross(a, b, c) > 0) != (cross(a, b, d) > 0) && (cross(c, d, a) > 0) != (cross(c, d, b) > 0)) return true;
    }
  return false;
}

struct Measured {
  double curve_to_polygon = 0, polygon_to_curve = 0, min_speed = INFINITY;
  bool simple = false;
};

// 64 samples per span; the polygon side densified to a twentieth of the tolerance.
Measured measure(const Curve& c, const std::vector<P>& polygon, double tolerance) {
  Measured m;
  std::vector<P> samples;
  const long n = static_cast<long>(c.control.size());
  for (long k = 0; k < n; ++k)
    for (int s = 0; s < 64; ++s) {
      const auto [point, derivative] = evaluate(c, k, c.knots[k] + (c.knots[k + 1] - c.knots[k]) * s / 64);
      samples.push_back(point);
      m.min_speed = std::min(m.min_speed, std::hypot(derivative[0], derivative[1]));
    }
  m.simple = !crosses_itself(samples);
  for (const P& q : samples) m.curve_to_polygon = std::max(m.curve_to_polygon, nearest_on_loop(q, polygon));
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const P &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    const int pieces = static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / (tolerance / 20))) + 1;
    for (int s = 0; s < pieces; ++s) {
      const P q{a[0] + (b[0] - a[0]) * s / pieces, a[1] + (b[1] - a[1]) * s / pieces};
      m.polygon_to_curve = std::max(m.polygon_to_curve, nearest_on_loop(q, samples));
    }
  }
  return m;
}

std::vector<P> loop_of(const nlohmann::json& points) {
  std::vector<P> loop;
  for (const auto& p : points) loop.push_back({p[0].get<double>(), p[1].get<double>()});
  return loop;
}

}  // namespace

// The four outlines LSCM maps gave that cross themselves bound no region: gsm fit refuses them, naming it (gsm slices
// now replaces such a map by the convex-combination one, injective by construction).
TEST_CASE("slice outlines that cross themselves are refused, naming the crossing") {
  for (const char* name : {"kitten5", "fertility15", "fertility21", "elephant22"}) {
    CAPTURE(name);
    const std::string input = fixture(std::string("shapes/slices/") + name + ".json");
    const auto r = run_cli("fit " + input + " -o " + (gsm::testing::fresh_scratch("fit-needles", name) / "out.json").string());
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("error: " + input + ": points crosses itself", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("a slice hole with a slit narrower than the tolerance fits as a simple curve within tolerance") {
  const auto dir = gsm::testing::fresh_scratch("fit-needles", "fits");
  for (const char* name : {"coupling90"}) {
    CAPTURE(name);
    const std::string input = fixture(std::string("shapes/slices/") + name + ".json");
    const auto out = dir / (std::string(name) + ".json");
    const auto r = run_cli("fit " + input + " -o " + out.string());
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json polygon = nlohmann::json::parse(gsm::testing::slurp(input));
    const nlohmann::json written = nlohmann::json::parse(gsm::testing::slurp(out));
    std::vector<std::vector<P>> loops{loop_of(polygon.at("points"))};
    for (const auto& hole : polygon.value("holes", nlohmann::json::array())) loops.push_back(loop_of(hole));
    std::vector<Curve> curves;
    if (loops.size() == 1) {
      curves.push_back(curve_of(written));
    } else {
      REQUIRE(written.at("schema") == "gsm.region/1");
      curves.push_back(curve_of(written.at("outer")));
      for (const auto& hole : written.at("holes")) curves.push_back(curve_of(hole));
    }
    REQUIRE(curves.size() == loops.size());
    // gsm fit's default for polygons: 2e-3 of the outer loop's bounding-box diagonal, for the holes too.
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const P& p : loops[0])
      for (int x = 0; x < 2; ++x) lo[x] = std::min(lo[x], p[x]), hi[x] = std::max(hi[x], p[x]);
    const double tolerance = 2e-3 * std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
    for (std::size_t k = 0; k < loops.size(); ++k) {
      CAPTURE(k);
      const Measured m = measure(curves[k], loops[k], tolerance);
      CHECK(m.simple);
      CHECK(m.curve_to_polygon <= tolerance);
      CHECK(m.polygon_to_curve <= tolerance);
      CHECK(m.min_speed > 0);
    }
    // The exact loader certifies the written curves simple (and the hole inside the outer curve) on their knots.
    const auto exact = run_cli("medial " + out.string() + " -o " + (dir / (std::string(name) + ".medial.json")).string());
    INFO("gsm medial stderr: " << exact.err);
    CHECK(exact.exit_code == 0);
  }
}

TEST_CASE("a thin spike whose simplicity the exact loader cannot decide quickly is refused, naming the curve") {
  const std::string path = fixture("bad-curves/thin-spike-simplicity-undecided.curve.json");
  const auto r = run_cli("medial " + path);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: " + path + ": curve comes so near itself near u = ", 0) == 0);
  CHECK(r.err.find("that its simplicity was not decided within") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}
