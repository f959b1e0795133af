#include "reference/topology/medial_topology.hpp"

#include <algorithm>
#include <map>

namespace gsm {

namespace {
Rational bound(const std::string& text) {
  Rational q;
  parse_rational(text, false, q);
  return q;
}

std::string name(const MedialResult& r, const FootRef& f) {
  return r.points[f.point].id + " (foot u = " + std::to_string(r.points[f.point].feet[f.foot].u) + ")";
}
}  // namespace

TourTopology tour_topology(const MedialResult& exact, const Rational& period) {
  TourTopology t;
  struct Entry {
    FootRef ref;
    Rational lo, hi;
  };
  std::vector<Entry> feet;
  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    const auto& p = exact.points[i];
    if (!p.enclosure || p.enclosure->feet.size() != p.feet.size()) {
      t.reason = p.id + " has no foot enclosures: the tour needs an exact result";
      return t;
    }
    for (std::size_t k = 0; k < p.feet.size(); ++k)
      feet.push_back({{i, k}, bound(p.enclosure->feet[k].u.lo), bound(p.enclosure->feet[k].u.hi)});
  }
  if (feet.size() < 2) {
    t.reason = "fewer than two feet";
    return t;
  }
  std::sort(feet.begin(), feet.end(), [](const Entry& a, const Entry& b) { return a.lo < b.lo; });
  // Consecutive feet must be certainly ordered, including across the period's seam.
  for (std::size_t k = 0; k < feet.size(); ++k) {
    const Entry& a = feet[k];
    const Entry& b = feet[(k + 1) % feet.size()];
    const bool ordered = k + 1 < feet.size() ? a.hi < b.lo : a.hi < b.lo + period;
    if (!ordered) {
      t.reason = "feet " + name(exact, a.ref) + " and " + name(exact, b.ref) + " cannot be separated";
      return t;
    }
  }
  for (const auto& f : feet) t.tour.push_back(f.ref);

  // Each unordered pair of consecutive owners is one edge, met once from each side.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> sides;
  const std::size_t m = t.tour.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t a = t.tour[k].point, b = t.tour[(k + 1) % m].point;
    if (a == b) {
      t.reason = "two consecutive feet of " + exact.points[a].id + " with no other foot between: not a tree";
      return t;
    }
    sides[{std::min(a, b), std::max(a, b)}].push_back(k);
  }
  for (const auto& [pair, at] : sides) {
    if (at.size() != 2) {
      t.reason = "edge " + exact.points[pair.first].id + "-" + exact.points[pair.second].id + " met " +
                 std::to_string(at.size()) + " times on the boundary walk (a tree edge is met twice)";
      return t;
    }
    TourEdge e;
    e.from = pair.first;
    e.to = pair.second;
    for (int side = 0; side < 2; ++side) {
      const FootRef x = t.tour[at[side]], y = t.tour[(at[side] + 1) % m];
      e.start[side] = x.point == e.from ? x : y;
      e.end[side] = x.point == e.from ? y : x;
    }
    t.edges.push_back(e);
  }
  if (t.edges.size() + 1 != exact.points.size()) {
    t.reason = std::to_string(t.edges.size()) + " edges on " + std::to_string(exact.points.size()) +
               " points: not a tree";
    t.edges.clear();
    return t;
  }
  // Degrees: end 1, distance-critical 2, junction 3, unless a point is degenerate (e.g. four contacts).
  for (const auto& p : exact.points) {
    const std::size_t expected = p.type == PointType::end ? 1 : p.type == PointType::distance_critical ? 2 : 3;
    if (p.status == Status::certified && p.feet.size() != expected) {
      t.reason = p.id + " has " + std::to_string(p.feet.size()) + " feet; a certified " + to_string(p.type) +
                 " has " + std::to_string(expected);
      t.edges.clear();
      return t;
    }
  }
  t.valid = true;
  return t;
}

}  // namespace gsm
