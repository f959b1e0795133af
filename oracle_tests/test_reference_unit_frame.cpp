// The unit frame (reference/unit_frame.hpp) and the exact path's post-condition: the frame is exact (centre, power
// of two, knot map), enclosures mapped there and back still contain what they contained, and a result with one
// point certified twice, or a point with coincident feet, is an internal error, never output.
#include <doctest/doctest.h>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/core/bspline_spans.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"

using namespace gsm;

namespace {
LoadedCurve fixture_curve(const std::string& name) {
  return load_curve_file(std::string(GSM_FIXTURES) + "/curves/" + name + ".curve.json");
}
}  // namespace

TEST_CASE("the unit frame of a far, large curve: exact centre, power-of-two scale, knots on unit spacing") {
  const LoadedCurve c = fixture_curve("ellipse-translated-1e12-x-one-sink");
  CHECK(c.frame.centre[0] == Rational(1000000000000));
  CHECK(c.frame.centre[1] == 0);
  CHECK(c.frame.scale == 8);  // the control box's largest extent
  for (const auto& p : c.unit_exact.control_points)
    for (const Rational& x : p) CHECK(abs(x) <= Rational(1, 2));
  CHECK(c.unit_exact.knots.front() == 0);
  CHECK(c.unit_exact.knots.back() == Rational(static_cast<long>(c.unit_exact.span_count())));
  CHECK(c.frame.offset_ratio() == doctest::Approx(1.25e11));
  // A translated, scaled, re-knotted copy has the very same unit curve.
  const LoadedCurve base = fixture_curve("ellipse-two-ends-one-sink");
  CHECK(base.unit_exact.control_points == c.unit_exact.control_points);
  CHECK(base.unit_exact.knots == c.unit_exact.knots);
}

TEST_CASE("enclosures mapped to the unit frame and back contain the original ones") {
  const LoadedCurve c = fixture_curve("nonuniform-knots-dumbbell");
  const MedialResult r = solve_exact(c);
  const MedialResult back = c.frame.to_input(c.frame.to_unit(r));
  REQUIRE(back.points.size() == r.points.size());
  auto contains = [](const DecimalInterval& outer, const DecimalInterval& inner) {
    return gsm::oracle::decimal(outer.lo) <= gsm::oracle::decimal(inner.lo) &&
           gsm::oracle::decimal(inner.hi) <= gsm::oracle::decimal(outer.hi);
  };
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    if (!r.points[i].enclosure) continue;
    const Enclosure &a = *r.points[i].enclosure, &b = *back.points[i].enclosure;
    INFO(gsm::oracle::describe(r.points[i]));
    CHECK(contains(b.center[0], a.center[0]));
    CHECK(contains(b.center[1], a.center[1]));
    CHECK(contains(b.radius, a.radius));
    for (std::size_t k = 0; k < a.feet.size(); ++k) {
      CHECK(contains(b.feet[k].u, a.feet[k].u));
      CHECK(contains(b.feet[k].point[0], a.feet[k].point[0]));
    }
    CHECK(gsm::oracle::distance(back.points[i].center, r.points[i].center) <= 1e-14 * r.diagonal);
  }
}

TEST_CASE("post-condition: one point certified twice, or coincident feet, is an internal error") {
  const MedialResult r = solve_exact(fixture_curve("ellipse-two-ends-one-sink"));
  CHECK_NOTHROW(require_distinct_certified(r));
  const TransitionPoint* sink = nullptr;
  for (const auto& p : r.points)
    if (p.type == PointType::distance_critical) sink = &p;
  REQUIRE(sink != nullptr);

  MedialResult twice = r;
  TransitionPoint copy = *sink;
  copy.id = "D1";
  twice.points.push_back(copy);
  CHECK_THROWS_WITH_AS(require_distinct_certified(twice), doctest::Contains("D0 and D1"), InternalError);

  MedialResult one_degenerate = twice;
  one_degenerate.points.back().status = Status::degenerate;  // an undecided region may overlap a certified point
  CHECK_NOTHROW(require_distinct_certified(one_degenerate));

  MedialResult same_feet = r;
  for (auto& p : same_feet.points)
    if (p.type == PointType::distance_critical) p.enclosure->feet[1] = p.enclosure->feet[0];
  CHECK_THROWS_WITH_AS(require_distinct_certified(same_feet), doctest::Contains("feet 0 and 1"), InternalError);
}

TEST_CASE("degenerate points from undecided boxes are approximate, with the box as enclosure") {
  const MedialResult r = solve_exact(fixture_curve("rounded-square-center-four-contacts"));
  int approximate = 0;
  for (const auto& p : r.points) {
    if (p.status == Status::certified) {
      CHECK_FALSE(p.approximate);
      continue;
    }
    if (!p.approximate) continue;
    ++approximate;
    REQUIRE(p.enclosure);
    // The square's centre (0, 0) with radius 2 is the configuration left undecided: the box must hold it.
    const Enclosure& e = *p.enclosure;
    CHECK(gsm::oracle::decimal(e.center[0].lo) <= 0);
    CHECK(gsm::oracle::decimal(e.center[0].hi) >= 0);
    CHECK(gsm::oracle::decimal(e.center[1].lo) <= 0);
    CHECK(gsm::oracle::decimal(e.center[1].hi) >= 0);
    CHECK(p.feet.size() == e.feet.size());
  }
  CHECK(approximate >= 1);
}

TEST_CASE("the unit frame's power forms are those of the unit curve, also for non-uniform knots and reversal") {
  for (const char* name : {"nonuniform-knots-dumbbell", "clockwise-ellipse-reversed", "ellipse-translated-1e12-x-one-sink"}) {
    INFO(name);
    const LoadedCurve c = fixture_curve(name);
    const std::vector<RationalSpan> direct = power_spans(c.unit_exact);
    REQUIRE(direct.size() == c.unit_spans.size());
    for (std::size_t j = 0; j < direct.size(); ++j) {
      CHECK(direct[j].t0 == c.unit_spans[j].t0);
      CHECK(direct[j].t1 == c.unit_spans[j].t1);
      CHECK(direct[j].coeff[0] == c.unit_spans[j].coeff[0]);
      CHECK(direct[j].coeff[1] == c.unit_spans[j].coeff[1]);
    }
  }
}
