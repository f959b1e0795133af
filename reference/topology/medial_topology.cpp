#include "reference/topology/medial_topology.hpp"

#include <algorithm>
#include <array>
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

TourTopology region_tour_topology(const MedialResult& exact, const std::vector<Rational>& periods) {
  TourTopology t;
  struct Entry {
    FootRef ref;
    Rational lo, hi;
  };
  std::vector<std::vector<Entry>> walks(periods.size());
  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    const auto& p = exact.points[i];
    if (!p.enclosure || p.enclosure->feet.size() != p.feet.size()) {
      t.reason = p.id + " has no foot enclosures: the tour needs an exact result";
      return t;
    }
    for (std::size_t k = 0; k < p.feet.size(); ++k) {
      const auto c = static_cast<std::size_t>(p.feet[k].curve);
      if (c >= walks.size()) {
        t.reason = p.id + " has a foot on curve " + std::to_string(c) + " of a region of " +
                   std::to_string(walks.size()) + " curves";
        return t;
      }
      walks[c].push_back({{i, k}, bound(p.enclosure->feet[k].u.lo), bound(p.enclosure->feet[k].u.hi)});
    }
  }
  // Sides of edges: the ordered owner pairs of consecutive feet on each curve's walk (the lower point's foot first),
  // and whether the walk ran from the lower point to the higher.
  struct Side {
    FootRef low, high;
    bool upward;
  };
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Side>> sides;
  for (std::size_t c = 0; c < walks.size(); ++c) {
    auto& feet = walks[c];
    if (feet.empty()) {
      t.reason = "no foot on curve " + std::to_string(c) + ": no maximal disk touches it";
      return t;
    }
    std::sort(feet.begin(), feet.end(), [](const Entry& a, const Entry& b) { return a.lo < b.lo; });
    for (std::size_t k = 0; k < feet.size(); ++k) {
      const Entry& a = feet[k];
      const Entry& b = feet[(k + 1) % feet.size()];
      const bool ordered = k + 1 < feet.size() ? a.hi < b.lo : a.hi < b.lo + periods[c];
      if (!ordered) {
        t.reason = "feet " + name(exact, a.ref) + " and " + name(exact, b.ref) + " cannot be separated";
        return t;
      }
      t.tour.push_back(a.ref);
      const std::size_t x = a.ref.point, y = b.ref.point;
      sides[{std::min(x, y), std::max(x, y)}].push_back(x <= y ? Side{a.ref, b.ref, true} : Side{b.ref, a.ref, false});
    }
  }
  std::vector<std::size_t> degree(exact.points.size(), 0), parent(exact.points.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [pair, at] : sides) {
    // Two sides bound one edge. Two points joined by several edges (a cycle of two points around a hole) are met
    // more often: the walk runs along the two sides of an edge in opposite directions, and leaves each end point
    // by different feet on them (where it has more than one); a side pairs with the one side that does so.
    std::vector<std::array<std::size_t, 2>> edge_sides;
    if (at.size() == 2) {
      edge_sides.push_back({0, 1});
    } else if (pair.first != pair.second && at.size() % 2 == 0) {
      const bool low_one = exact.points[pair.first].feet.size() == 1, high_one = exact.points[pair.second].feet.size() == 1;
      std::vector<bool> taken(at.size(), false);
      for (std::size_t i = 0; i < at.size(); ++i) {
        if (taken[i] || !at[i].upward) continue;
        std::vector<std::size_t> partners;
        for (std::size_t j = 0; j < at.size(); ++j)
          if (!taken[j] && !at[j].upward && (low_one || at[j].low.foot != at[i].low.foot) &&
              (high_one || at[j].high.foot != at[i].high.foot))
            partners.push_back(j);
        if (partners.size() != 1) break;
        taken[i] = taken[partners[0]] = true;
        edge_sides.push_back({i, partners[0]});
      }
    }
    if (edge_sides.size() * 2 != at.size()) {
      t.reason = "edge " + exact.points[pair.first].id + "-" + exact.points[pair.second].id + " met " +
                 std::to_string(at.size()) + " times on the boundary walks (an edge is met twice)";
      t.edges.clear();
      return t;
    }
    for (const auto& two : edge_sides) {
      TourEdge e;
      e.from = pair.first;
      e.to = pair.second;
      for (int side = 0; side < 2; ++side) {
        e.start[side] = at[two[static_cast<std::size_t>(side)]].low;
        e.end[side] = at[two[static_cast<std::size_t>(side)]].high;
      }
      t.edges.push_back(e);
      ++degree[e.from];
      ++degree[e.to];
      parent[find(e.from)] = find(e.to);
    }
  }
  const std::size_t holes = periods.size() - 1;
  if (t.edges.size() + 1 != exact.points.size() + holes) {
    t.reason = std::to_string(t.edges.size()) + " edges on " + std::to_string(exact.points.size()) +
               " points: not a graph with " + std::to_string(holes) + " independent cycles";
    t.edges.clear();
    return t;
  }
  for (std::size_t i = 0; i < parent.size(); ++i)
    if (find(i) != find(0)) {
      t.reason = exact.points[i].id + " is not connected to " + exact.points[0].id;
      t.edges.clear();
      return t;
    }
  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    const auto& p = exact.points[i];
    const std::size_t expected = p.type == PointType::end ? 1 : p.type == PointType::distance_critical ? 2 : 3;
    if (p.status == Status::certified && (p.feet.size() != expected || degree[i] != expected)) {
      t.reason = p.id + " has " + std::to_string(p.feet.size()) + " feet and degree " + std::to_string(degree[i]) +
                 "; a certified " + to_string(p.type) + " has " + std::to_string(expected);
      t.edges.clear();
      return t;
    }
  }
  t.valid = true;
  return t;
}

}  // namespace gsm
