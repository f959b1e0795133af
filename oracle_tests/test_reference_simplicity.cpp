// Certified simplicity (reference/simplicity.cpp): accepts simple curves, refuses crossings and touchings.
#include <doctest/doctest.h>

#include <string>
#include <utility>

#include "reference/core/bspline_spans.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/core/input_error.hpp"
#include "reference/input/simplicity.hpp"
#include "reference/numbers/qpoly.hpp"

using namespace gsm;

namespace {
std::vector<RationalSpan> spans_of(const std::string& points) {
  const std::string doc = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": )" + points + "}";
  return power_spans(parse_curve(parse_json_text(doc, "test"), "test"));
}
std::string refusal(const std::vector<RationalSpan>& spans) {
  try {
    require_simple(spans, "test.json", UnitFrame{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const char* ellipse = "[[4, 0], [2.8, 1.6], [0, 2], [-2.8, 1.6], [-4, 0], [-2.8, -1.6], [0, -2], [2.8, -1.6]]";
const char* dumbbell =
    "[[4, 0], [3.5, 2], [1.5, 2], [0, 0.6], [-1.5, 2], [-3.5, 2], [-4, 0], [-3.5, -2], [-1.5, -2], [0, -0.6], "
    "[1.5, -2], [3.5, -2]]";
}  // namespace

TEST_CASE("simplicity accepts simple curves") {
  CHECK(refusal(spans_of(ellipse)) == "");
  CHECK(refusal(spans_of(dumbbell)) == "");
  // A thin hairpin whose two sides come within 0.02 of each other without meeting.
  CHECK(refusal(spans_of("[[0, 0], [4, 0], [8, 0], [8, 0.3], [4, 0.3], [0, 0.3], [-1, 0.15]]")) == "");
  // The ellipse squeezed to 1e-9 and 1e-12 of its width: its tips turn within ~1e-18 of the span, so telling the
  // two sides apart needs boxes far below 2^-30 of a span.
  for (const char* thin : {"[[4, 0], [2.8, 1.6e-9], [0, 2e-9], [-2.8, 1.6e-9], [-4, 0], [-2.8, -1.6e-9], [0, -2e-9], "
                           "[2.8, -1.6e-9]]",
                           "[[4, 0], [2.8, 1.6e-12], [0, 2e-12], [-2.8, 1.6e-12], [-4, 0], [-2.8, -1.6e-12], "
                           "[0, -2e-12], [2.8, -1.6e-12]]"}) {
    INFO(thin);
    CHECK(refusal(spans_of(thin)) == "");
  }
  // Through load_curve as the CLI does it (clockwise input is reversed after the check).
  const std::string cw = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": [[0, 0], [0, 2], [2, 2], [2, 0]]})";
  CHECK_NOTHROW(load_curve(parse_json_text(cw, "cw"), "cw"));
}

TEST_CASE("simplicity refuses a figure-eight with a proven crossing") {
  // Lobes of different sizes so the signed area is not zero.
  const std::string r = refusal(spans_of("[[1, 1], [3, 0], [1, -1], [-1, 1.5], [-2, 0], [-1, -1.5]]"));
  CHECK(r.find("test.json: curve self-intersects near u = ") == 0);
}

TEST_CASE("simplicity refuses a small loop inside one region of the curve") {
  // A curl: the control polygon doubles back so the curve makes a little loop.
  const std::string r =
      refusal(spans_of("[[0, 0], [4, 0], [6, 0], [5, 1.2], [4.2, -0.6], [7, 0.5], [8, 3], [0, 3]]"));
  CHECK(r.find("self-intersects") != std::string::npos);
}

TEST_CASE("simplicity refuses a self-touching curve") {
  // Dumbbell whose neck closes: by symmetry the top and bottom arcs touch tangentially at the origin
  // (C(knot) = (P2 + 4 P3 + P4) / 6 = (0, 0) for both, both arcs horizontal there, top above, bottom below).
  const std::string r = refusal(spans_of(
      "[[4, 0], [3.5, 2], [1.5, 2], [0, -1], [-1.5, 2], [-3.5, 2], [-4, 0], [-3.5, -2], [-1.5, -2], [0, 1], "
      "[1.5, -2], [3.5, -2]]"));
  CHECK(r.find("test.json: curve self-touches or nearly does near u = ") == 0);
}

TEST_CASE("the area's sign from intervals is the exact area's sign, and undecided intervals fall back to it") {
  const char* clockwise = "[[4, 0], [2.8, -1.6], [0, -2], [-2.8, -1.6], [-4, 0], [-2.8, 1.6], [0, 2], [2.8, 1.6]]";
  const char* squeezed = "[[4, 0], [2.8, 1.6e-300], [0, 2e-300], [-2.8, 1.6e-300], [-4, 0], [-2.8, -1.6e-300], "
                         "[0, -2e-300], [2.8, -1.6e-300]]";
  const char* flat = "[[0, 0], [1, 0], [2, 0], [1, 0]]";                   // along a line: zero area
  // A figure-eight its mirror image maps onto itself half a period on: the lobes' areas cancel exactly.
  const char* eight = "[[1, 1], [2, 0], [1, -1], [0, 0], [-1, 1], [-2, 0], [-1, -1], [0, 0]]";
  const std::pair<const char*, int> cases[] = {{ellipse, 1}, {dumbbell, 1}, {clockwise, -1}, {squeezed, 1}, {flat, 0},
                                               {eight, 0}};
  for (const auto& [points, expected] : cases) {
    INFO(std::string(points));
    const auto spans = spans_of(points);
    CHECK(sign(signed_area(spans)) == expected);
    CHECK(signed_area_sign(spans) == expected);
  }
}

TEST_CASE("zero speed: refused where the curve stops, accepted where it only slows down") {
  auto load = [](const std::string& points) {
    const std::string doc = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": )" + points + "}";
    return load_curve(parse_json_text(doc, "test"), "test");
  };
  // Three equal control points stop a cubic B-spline at one parameter: the interval filter cannot prove it moves
  // there, and the exact gcd of x' and y' has the root.
  CHECK_THROWS_WITH_AS(load("[[4, 0], [0, 2], [0, 2], [0, 2], [-4, 0], [0, -2]]"), doctest::Contains("zero speed"),
                       InputError);
  // Two equal ones only slow it down: accepted.
  CHECK_NOTHROW(load("[[4, 0], [0, 2], [0, 2], [-4, 0], [0, -2]]"));
  CHECK_NOTHROW(load(ellipse));
}
