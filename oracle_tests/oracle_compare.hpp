#pragma once
// The one comparison every oracle test uses (fast path against exact path), and the golden-file comparison.
// Tolerances are relative to the bounding-box diagonal, as the project's contract states them.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "reference/core/medial_result.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm::oracle {

inline double distance(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

inline std::string describe(const TransitionPoint& p) {
  std::ostringstream s;
  s.precision(17);
  s << p.id << " " << to_string(p.type) << " center (" << p.center[0] << ", " << p.center[1] << ") r " << p.radius
    << " " << to_string(p.status) << (p.reason.empty() ? "" : " (" + p.reason + ")");
  return s.str();
}

inline bool same_point(const TransitionPoint& a, const TransitionPoint& b, double tolerance) {
  return a.type == b.type && distance(a.center, b.center) <= tolerance && std::abs(a.radius - b.radius) <= tolerance;
}

// Each certified exact point has a fast point of the same type (and kind/role) within 1e-9 x diagonal;
// every fast point lies near some exact point: nothing extra. "Near" is 1e-9 x diagonal for a certified exact
// point; a degenerate one marks a region the exact path could not decide (a cluster of undecided boxes, whose
// representative may sit anywhere in it), so a fast point within 1e-2 x diagonal of it is reported, not failed:
// the contract is no disagreement on non-degenerate points.
constexpr double undecided_region = 1e-2;
inline void check_fast_against_exact(const MedialResult& fast, const MedialResult& exact,
                                     double relative_tolerance = 1e-9) {
  const double tolerance = relative_tolerance * exact.diagonal;
  for (const auto& e : exact.points) {
    if (e.status != Status::certified) continue;
    const TransitionPoint* match = nullptr;
    for (const auto& f : fast.points)
      if (same_point(e, f, tolerance)) match = &f;
    INFO("exact point: " << describe(e));
    CHECK_MESSAGE(match != nullptr, "no fast point of the same type within " << tolerance);
    if (!match) continue;
    CHECK(match->kind == e.kind);
    CHECK(match->role == e.role);
  }
  for (const auto& f : fast.points) {
    bool explained = false, undecided = false;
    for (const auto& e : exact.points) {
      if (e.status == Status::certified && same_point(e, f, tolerance)) explained = true;
      if (e.status == Status::degenerate && distance(e.center, f.center) <= undecided_region * exact.diagonal)
        undecided = true;
    }
    if (!explained && undecided) {
      MESSAGE("fast point " << describe(f) << " lies in a region the exact path left degenerate");
      continue;
    }
    INFO("fast point: " << describe(f));
    CHECK_MESSAGE(explained, "extra fast point: no certified exact point of the same type near it, no undecided region");
  }
}

// #end - #junction = 2: the medial axis of a simply connected region is a tree with end points as leaves.
inline void check_tree_count(const MedialResult& r) {
  int ends = 0, junctions = 0, degenerate = 0;
  for (const auto& p : r.points) {
    ends += p.type == PointType::end;
    junctions += p.type == PointType::junction;
    degenerate += p.status == Status::degenerate;
  }
  if (degenerate == 0) CHECK_MESSAGE(ends - junctions == 2, r.mode << ": " << ends << " end points, " << junctions << " junctions");
}

inline Rational decimal(const std::string& text) {
  Rational q;
  REQUIRE_MESSAGE(parse_rational(text, false, q), "enclosure bound " << text << " is not a decimal");
  return q;
}

inline bool overlaps(const DecimalInterval& a, const DecimalInterval& b) {
  return decimal(a.lo) <= decimal(b.hi) && decimal(b.lo) <= decimal(a.hi);
}

// The exact result reproduces the golden one: same points in the same order, same classification, and
// enclosures that overlap (both contain the true value, so disjoint ones prove one of them wrong).
inline void check_against_golden(const MedialResult& actual, const MedialResult& golden) {
  REQUIRE(actual.points.size() == golden.points.size());
  CHECK(actual.reversed == golden.reversed);
  for (std::size_t i = 0; i < actual.points.size(); ++i) {
    const auto& a = actual.points[i];
    const auto& g = golden.points[i];
    INFO("actual: " << describe(a) << " golden: " << describe(g));
    CHECK(a.id == g.id);
    CHECK(a.type == g.type);
    CHECK(a.kind == g.kind);
    CHECK(a.role == g.role);
    CHECK(a.status == g.status);
    CHECK(a.feet.size() == g.feet.size());
    CHECK(distance(a.center, g.center) <= 1e-12 * golden.diagonal);
    if (a.enclosure && g.enclosure) {
      CHECK(overlaps(a.enclosure->center[0], g.enclosure->center[0]));
      CHECK(overlaps(a.enclosure->center[1], g.enclosure->center[1]));
      CHECK(overlaps(a.enclosure->radius, g.enclosure->radius));
    }
  }
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gsm::oracle
