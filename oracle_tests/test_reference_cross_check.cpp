// The second exact solver (CGAL's algebraic kernels) against the subdivision solver: agreement on every fixture
// curve's golden result, and disagreement reported when the point set is wrong.
#include <doctest/doctest.h>

#include <filesystem>

#include "oracle_tests/cli_run.hpp"
#include "reference/cross_check/cross_check.hpp"
#include "reference/core/json_exact.hpp"

using namespace gsm;
using gsm::testing::fixture;
using gsm::testing::run_cli;

namespace {

struct Fixture {
  std::string name;
  LoadedCurve curve;
  MedialResult golden;  // the exact path's result as the golden files hold it
};

Fixture load(const std::string& name) {
  const std::string base = fixture("curves/" + name);
  return {name, load_curve_file(base + ".curve.json"),
          medial_result_from_json_text(read_text_file(base + ".expected.json"), base + ".expected.json")};
}

std::vector<std::string> fixture_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(fixture("curves"))) {
    const std::string file = entry.path().filename().string();
    if (file.ends_with(".curve.json")) names.push_back(file.substr(0, file.size() - std::string(".curve.json").size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

int certified(const MedialResult& r, PointType type) {
  int k = 0;
  for (const auto& p : r.points) k += p.type == type && p.status == Status::certified;
  return k;
}

std::string describe(const CrossCheckReport& report) {
  std::string text;
  for (const auto& d : report.differences) text += d.type + " " + d.id + ": " + d.what + "\n";
  return text;
}

// The (one) point with this id.
TransitionPoint& point(MedialResult& r, const std::string& id) {
  for (auto& p : r.points)
    if (p.id == id) return p;
  FAIL("no point " << id);
  throw;
}

}  // namespace

TEST_CASE("the algebraic cross-check agrees with every fixture curve's golden result") {
  const auto names = fixture_names();
  REQUIRE(names.size() >= 20);
  int ends = 0, dcs = 0;
  for (const auto& name : names) {
    CAPTURE(name);
    const Fixture f = load(name);
    const CrossCheckReport report = cross_check(f.curve, f.golden, ExactLimits{});
    INFO(describe(report));
    CHECK(report.agree());
    // Every certified point was compared, and each found its own exact solution.
    CHECK(report.end_compared == certified(f.golden, PointType::end));
    CHECK(report.dc_compared == certified(f.golden, PointType::distance_critical));
    CHECK(report.end_solutions >= report.end_compared);
    CHECK(report.dc_solutions >= report.dc_compared);
    ends += report.end_compared;
    dcs += report.dc_compared;
  }
  MESSAGE("certified points cross-checked: " << ends << " end, " << dcs << " distance-critical");
  CHECK(ends >= 40);
  CHECK(dcs >= 10);
}

TEST_CASE("a certified foot moved off its exact root is a disagreement naming the point") {
  Fixture f = load("dumbbell-neck-source");
  REQUIRE(certified(f.golden, PointType::distance_critical) >= 1);
  MedialResult wrong = f.golden;
  std::string moved;
  for (auto& p : wrong.points)
    if (moved.empty() && p.type == PointType::distance_critical && p.status == Status::certified) {
      // Shift the enclosure by 1e-20 of the parameter: still a tiny interval, but no longer around the root.
      auto& u = p.enclosure->feet[0].u;
      Rational lo, hi;
      REQUIRE(parse_rational(u.lo, false, lo));
      REQUIRE(parse_rational(u.hi, false, hi));
      const Rational shift(1, mpz_class("100000000000000000000"));
      u = {to_decimal_down(lo + shift, 60), to_decimal_up(hi + shift, 60)};
      moved = p.id;
    }
  const CrossCheckReport report = cross_check(f.curve, wrong, ExactLimits{});
  CHECK_FALSE(report.dc_agree);
  CHECK(report.end_agree);
  REQUIRE(report.differences.size() >= 1);
  bool named = false;
  for (const auto& d : report.differences)
    named = named || (d.id == moved && d.what.find("without an exact solution") != std::string::npos);
  CHECK(named);
  // The root it lost is now a maximal solution nobody reports.
  bool orphan = false;
  for (const auto& d : report.differences)
    orphan = orphan || (d.id.empty() && d.type == "distance_critical" && d.what.find("does not report") != std::string::npos);
  CHECK(orphan);
}

TEST_CASE("a missing end point is a disagreement") {
  Fixture f = load("ellipse-two-ends-one-sink");
  REQUIRE(certified(f.golden, PointType::end) == 2);
  MedialResult wrong = f.golden;
  wrong.points.erase(std::find_if(wrong.points.begin(), wrong.points.end(),
                                  [](const TransitionPoint& p) { return p.type == PointType::end; }));
  const CrossCheckReport report = cross_check(f.curve, wrong, ExactLimits{});
  CHECK_FALSE(report.end_agree);
  CHECK(report.dc_agree);
  REQUIRE(report.differences.size() == 1);
  CHECK(report.differences[0].what.find("does not report") != std::string::npos);
}

TEST_CASE("a curvature minimum claimed as a certified end point is a disagreement") {
  Fixture f = load("dumbbell-neck-source");
  // The curvature minima inside spans are roots of dκ/du too: one of them, exactly enclosed, claimed certified.
  const LoadedCurve unit = f.curve.unit_view();
  SolverContext ctx(unit.spans, unit.diagonal);
  AlgebraicSolutions ends = algebraic_end_points(unit, ctx);
  const auto minimum = std::find_if(ends.solutions.begin(), ends.solutions.end(), [](const AlgebraicSolution& s) {
    return s.verdict == AlgebraicVerdict::rejected && s.reason.find("not a curvature maximum") != std::string::npos;
  });
  REQUIRE(minimum != ends.solutions.end());
  MedialResult wrong = f.golden;
  TransitionPoint fake = point(wrong, "E0");
  AlgebraicSolution root = *minimum;
  root.refine(root.feet, 200);
  // The same exact map from (span, s) to the input's u the comparison uses, written out here.
  const RationalSpan& span = f.curve.unit_spans[static_cast<std::size_t>(root.feet[0].span)];
  auto input_u = [&](const Rational& s) {
    return f.curve.input_parameter(f.curve.frame.t0 + f.curve.frame.step * (span.t0 + s * (span.t1 - span.t0)));
  };
  Rational a = input_u(root.feet[0].s.lo), b = input_u(root.feet[0].s.hi);
  if (b < a) std::swap(a, b);
  fake.enclosure->feet[0].u = {to_decimal_down(a, 50), to_decimal_up(b, 50)};
  fake.id = "E9";
  wrong.points.push_back(fake);
  const CrossCheckReport report = cross_check(f.curve, wrong, ExactLimits{});
  CHECK_FALSE(report.end_agree);
  bool named = false;
  for (const auto& d : report.differences)
    named = named || (d.id == "E9" && d.what.find("rejects") != std::string::npos);
  CHECK(named);
}

TEST_CASE("gsm medial --cross-check writes the verdict, and refuses the fast mode") {
  const auto r = run_cli("medial " + fixture("curves/dumbbell-neck-source.curve.json") + " --cross-check");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  const JsonValue j = parse_json_text(r.out, "stdout");
  const JsonValue* c = j.find("cross_check");
  REQUIRE(c);
  CHECK(c->find("end")->text == "agree");
  CHECK(c->find("distance_critical")->text == "agree");
  CHECK(c->find("differences")->items.empty());
  CHECK(medial_result_from_json_text(r.out, "stdout").points.size() ==
        medial_result_from_json_text(run_cli("medial " + fixture("curves/dumbbell-neck-source.curve.json")).out,
                                     "stdout").points.size());

  const auto fast = run_cli("medial " + fixture("curves/dumbbell-neck-source.curve.json") +
                            " --mode fast --cross-check");
  CHECK(fast.exit_code == 2);
  CHECK(fast.err.rfind("error: --cross-check", 0) == 0);
  CHECK(fast.out.empty());
}
