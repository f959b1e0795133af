// The exact path against independent results (fixtures/oracle-examples, computed by a separate program that shares
// no code with this project): every listed point found with the same type, centers and radii within
// 1e-9 x diagonal, all certified, nothing extra.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reference/solvers/exact_medial.hpp"

using namespace gsm;

namespace {
void check_example(const std::string& name) {
  const std::string dir = std::string(GSM_FIXTURES) + "/oracle-examples/";
  const LoadedCurve curve = load_curve_file(dir + name + ".curve.json");
  std::ifstream in(dir + name + ".expected.json");
  REQUIRE(in.good());
  const nlohmann::json expected = nlohmann::json::parse(in);
  ExactStats st;
  const MedialResult r = solve_exact(curve, {}, &st);
  // The oracle's diagonal is that of the curve's bounding box (ours: the control polygon's); the tolerance uses
  // the smaller of the two.
  const double tol = 1e-9 * std::min(r.diagonal, expected["diagonal"].get<double>());
  CHECK(r.diagonal >= expected["diagonal"].get<double>());
  std::vector<bool> used(r.points.size(), false);
  for (const auto& e : expected["points"]) {
    const std::string type = e["type"];
    const double ex = e["center"][0], ey = e["center"][1], er = e["radius"];
    int found = -1;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const auto& p = r.points[i];
      if (used[i] || to_string(p.type) != type) continue;
      if (std::hypot(p.center[0] - ex, p.center[1] - ey) <= tol && std::fabs(p.radius - er) <= tol) found = static_cast<int>(i);
    }
    INFO(name << ": expected " << type << " at (" << ex << ", " << ey << ") r = " << er);
    REQUIRE(found >= 0);
    used[static_cast<std::size_t>(found)] = true;
    const auto& p = r.points[static_cast<std::size_t>(found)];
    CHECK(p.status == Status::certified);
    REQUIRE(p.feet.size() == e["feet_u"].size());
    for (std::size_t k = 0; k < p.feet.size(); ++k) {
      const double u = e["feet_u"][k];
      const double period = static_cast<double>(curve.spans.size());
      const double du = std::fabs(std::remainder(p.feet[k].u - u, period));
      CHECK(du < 1e-9);
    }
    if (type == "distance_critical") {
      REQUIRE(p.role);
      CHECK(to_string(*p.role) == e["role"].get<std::string>());
    }
    if (type == "end" && e.value("at_knot", false)) {
      REQUIRE(p.kind);
      CHECK(*p.kind == EndKind::knot);
    }
  }
  CHECK(r.points.size() == expected["points"].size());  // nothing extra
  CHECK(st.krawczyk_proofs > 0);
}
}  // namespace

TEST_CASE("oracle example: ellipse") { check_example("ellipse"); }
TEST_CASE("oracle example: star") { check_example("star"); }
TEST_CASE("oracle example: dumbbell") { check_example("dumbbell"); }
