#pragma once
// The fast path against the exact path on a region with holes (test_oracle_region_fast, test_oracle_mpeg7): points
// matched by type, centre and radius, feet by curve index and position. gsm check's comparison (reference/checker)
// compares feet within one parameter period; this one knows the curves.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm::oracle {

// How close the matched points came, relative to the diagonal (the largest over all certified exact points).
struct RegionAgreement {
  double center = 0, radius = 0, foot = 0;
};

inline std::vector<int> foot_curves(const TransitionPoint& p) {
  std::vector<int> curves;
  for (const auto& f : p.feet) curves.push_back(f.curve);
  std::sort(curves.begin(), curves.end());
  return curves;
}

// Every certified exact point has a fast point of the same type, kind and role with centre and radius within
// relative_tolerance x diagonal, and as many feet, each exact foot matched by a fast foot on the same curve within
// that distance. Every fast point is converged or degenerate (never certified) and explained: it matches a certified
// exact point, or lies in an area the exact path left degenerate, which is within 1e-2 x diagonal of a degenerate
// exact point (an undecided cluster, see check_fast_against_exact) or, for a point the fast path itself calls
// degenerate, on a plateau the exact path reports degenerate: the same type and radius, feet on the same curves (a
// non-isolated family of distance-critical points has one radius, its exact representative sits anywhere on it).
// With no degenerate exact point, the fast result has h independent cycles (#end - #junction = 2 - 2h) and no note.
inline RegionAgreement check_region_fast_against_exact(const MedialResult& fast, const MedialResult& exact,
                                                       double relative_tolerance = 1e-7) {
  const double diagonal = exact.diagonal, tolerance = relative_tolerance * diagonal;
  RegionAgreement agreement;
  CHECK(fast.mode == "fast");
  CHECK(fast.reversed == exact.reversed);
  CHECK(fast.holes_reversed == exact.holes_reversed);
  CHECK(fast.diagonal == exact.diagonal);
  int degenerate_exact = 0;
  for (const auto& e : exact.points) {
    if (e.status != Status::certified) {
      ++degenerate_exact;
      continue;
    }
    INFO("exact point: " << describe(e));
    const TransitionPoint* match = nullptr;
    for (const auto& f : fast.points)
      if (same_point(e, f, tolerance) && (!match || distance(f.center, e.center) < distance(match->center, e.center)))
        match = &f;
    CHECK_MESSAGE(match != nullptr, "no fast point of the same type within " << tolerance);
    if (!match) continue;
    INFO("fast point: " << describe(*match));
    CHECK(match->kind == e.kind);
    CHECK(match->role == e.role);
    agreement.center = std::max(agreement.center, distance(match->center, e.center) / diagonal);
    agreement.radius = std::max(agreement.radius, std::fabs(match->radius - e.radius) / diagonal);
    REQUIRE(match->feet.size() == e.feet.size());
    for (const auto& ef : e.feet) {
      double nearest = INFINITY;
      for (const auto& ff : match->feet)
        if (ff.curve == ef.curve) nearest = std::min(nearest, distance(ff.point, ef.point));
      CHECK_MESSAGE(nearest <= tolerance, "exact foot on curve " << ef.curve << " at u = " << ef.u << ": nearest fast "
                                                                 << "foot on that curve " << nearest << " away");
      agreement.foot = std::max(agreement.foot, nearest / diagonal);
    }
  }
  for (const auto& f : fast.points) {
    INFO("fast point: " << describe(f));
    CHECK(f.status != Status::certified);
    bool explained = false, undecided = false;
    for (const auto& e : exact.points) {
      if (e.status == Status::certified) {
        explained = explained || same_point(e, f, tolerance);
        continue;
      }
      const bool cluster = distance(e.center, f.center) <= undecided_region * diagonal;
      const bool plateau = f.status == Status::degenerate && e.type == f.type &&
                           std::fabs(e.radius - f.radius) <= tolerance && foot_curves(e) == foot_curves(f);
      undecided = undecided || cluster || plateau;
    }
    if (!explained && undecided) {
      MESSAGE("fast point " << describe(f) << " lies in an area the exact path left degenerate");
      continue;
    }
    CHECK_MESSAGE(explained, "extra fast point: no certified exact point of the same type near it, no degenerate area");
  }
  if (degenerate_exact == 0) {
    int ends = 0, junctions = 0;
    for (const auto& p : fast.points) ends += p.type == PointType::end, junctions += p.type == PointType::junction;
    const int holes = static_cast<int>(exact.holes_reversed.size());
    CHECK_MESSAGE(ends - junctions == 2 - 2 * holes, ends << " end points, " << junctions << " junctions, " << holes
                                                          << " holes");
    CHECK(fast.notes.empty());
  }
  return agreement;
}

}  // namespace gsm::oracle
