#pragma once
// Exact topology of the medial axis from the boundary walk: sorting all feet by their certified parameters,
// the cyclic sequence of their owners is an Euler tour of the medial tree (the arc between consecutive feet is
// swept by one foot of one medial edge). No tracing needed.
#include <string>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm {

struct FootRef {
  std::size_t point = 0, foot = 0;  // index into MedialResult::points and that point's feet
};

// Medial edge between points[from] and points[to]; its two feet run from `start[k]` (a foot of `from`) to `end[k]`
// (a foot of `to`), k = 0, 1, along the two boundary arcs the edge sweeps.
struct TourEdge {
  std::size_t from = 0, to = 0;
  FootRef start[2], end[2];
};

struct TourTopology {
  bool valid = false;
  std::string reason;  // why no tree came out: feet that cannot be separated, a tour that is not a tree, ...
  std::vector<FootRef> tour;  // all feet in boundary order
  std::vector<TourEdge> edges;
};

// Requires an exact result (feet enclosures); `period` is t_n - t_0 of the curve.
TourTopology tour_topology(const MedialResult& exact, const Rational& period);

// The boundary walk of a region with holes (feet carry their curve; `periods[k]`: t_n - t_0 of curve k): one cyclic
// order of feet per curve, the walks glued at the points whose feet lie on several curves. Consecutive owners on a
// curve are the two ends of the edge sweeping the arc between them (one point twice: a loop, a cycle through that
// point alone). Valid when every edge is met twice over all walks, the graph is connected with exactly h
// independent cycles (#edges = #points - 1 + h) and the degrees are end 1, distance-critical 2, junction 3 (a loop
// counts twice); `tour` is the walks one after the other.
TourTopology region_tour_topology(const MedialResult& exact, const std::vector<Rational>& periods);

}  // namespace gsm
