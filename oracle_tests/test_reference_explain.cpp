// Candidate log of the exact solver (gsm explain): on the dumbbell, near the neck and near a junction, the
// certified points appear with their certificate and rejected candidates with the exclusion test that removed them.
#include <doctest/doctest.h>

#include <cmath>

#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/explain_log.hpp"

using namespace gsm;

namespace {
const std::string dumbbell = std::string(GSM_FIXTURES) + "/curves/dumbbell-neck-source.curve.json";

const TransitionPoint* find_point(const MedialResult& r, PointType t) {
  for (const auto& p : r.points)
    if (p.type == t && p.status == Status::certified) return &p;
  return nullptr;
}
int count(const ExplainLog& log, const std::string& stage, ExplainOutcome o) {
  int k = 0;
  for (const auto& r : log.records)
    if (r.stage == stage && r.outcome == o) ++k;
  return k;
}
bool all_reasons_given(const ExplainLog& log) {
  for (const auto& r : log.records)
    if (r.reason.empty()) return false;
  return true;
}
}  // namespace

TEST_CASE("explain near the dumbbell's neck: the certified source and rejected boxes with reasons") {
  const LoadedCurve c = load_curve_file(dumbbell);
  const MedialResult plain = solve_exact(c);
  const TransitionPoint* neck = find_point(plain, PointType::distance_critical);
  REQUIRE(neck);
  REQUIRE(neck->role);
  CHECK(*neck->role == Role::source);

  ExplainLog log;
  log.at = neck->center;  // radius 0: 2% of the diagonal
  ExactOptions options;
  options.explain = &log;
  const MedialResult logged = solve_exact(c, options);
  CHECK(log.radius == doctest::Approx(0.02 * c.diagonal));
  // The log changes nothing in the answer.
  REQUIRE(logged.points.size() == plain.points.size());
  for (std::size_t i = 0; i < plain.points.size(); ++i) CHECK(logged.points[i].center == plain.points[i].center);

  bool source_certified = false;
  for (const auto& r : log.records)
    if (r.stage == "distance-critical" && r.outcome == ExplainOutcome::certified) {
      source_certified = true;
      CHECK(std::hypot(r.center[0] - neck->center[0], r.center[1] - neck->center[1]) < 1e-12);
      CHECK(r.reason.find("source") != std::string::npos);
      CHECK(r.reason.find("maximality certified") != std::string::npos);
    }
  CHECK(source_certified);
  CHECK(count(log, "distance-critical search", ExplainOutcome::certified) >= 1);  // the Krawczyk proof
  CHECK(count(log, "distance-critical search", ExplainOutcome::rejected) >= 1);
  bool excluded_by_equations = false;
  for (const auto& r : log.records)
    if (r.outcome == ExplainOutcome::rejected && r.reason.find("0 not in F") != std::string::npos)
      excluded_by_equations = true;
  CHECK(excluded_by_equations);
  CHECK(all_reasons_given(log));
  // Every record is near the point (its center enclosure within the radius).
  for (const auto& r : log.records)
    CHECK(std::hypot(r.center[0] - log.at[0], r.center[1] - log.at[1]) <= log.radius + r.center_halfwidth);
  const std::string text = format_explain(log);
  CHECK(text.find("certified") != std::string::npos);
  CHECK(text.find("rejected") != std::string::npos);
}

TEST_CASE("explain near a dumbbell junction: the certified junction and rejected triples") {
  const LoadedCurve c = load_curve_file(dumbbell);
  const MedialResult plain = solve_exact(c);
  const TransitionPoint* j = find_point(plain, PointType::junction);
  REQUIRE(j);
  ExplainLog log;
  log.at = j->center;
  log.radius = 0.05;
  ExactOptions options;
  options.explain = &log;
  solve_exact(c, options);
  bool junction_certified = false;
  for (const auto& r : log.records)
    if (r.stage == "junction" && r.outcome == ExplainOutcome::certified) {
      junction_certified = true;
      CHECK(r.feet.size() == 3);
      CHECK(std::fabs(r.radius - j->radius) < 1e-12);
      CHECK(r.reason.find("Krawczyk") != std::string::npos);
    }
  CHECK(junction_certified);
  CHECK(count(log, "junction search", ExplainOutcome::certified) >= 1);
  CHECK(count(log, "junction search", ExplainOutcome::rejected) >= 1);
  CHECK(all_reasons_given(log));
  // Nothing near a point far outside the shape.
  ExplainLog far;
  far.at = {1e6, 1e6};
  far.radius = 1;
  options.explain = &far;
  solve_exact(c, options);
  CHECK(far.records.empty());
}
