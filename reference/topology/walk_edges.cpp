#include "reference/topology/walk_edges.hpp"

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "reference/topology/edge_refinement.hpp"
#include "reference/topology/medial_topology.hpp"

namespace gsm {

namespace {
using Pair = std::pair<std::string, std::string>;
Pair key(const std::string& a, const std::string& b) { return a < b ? Pair{a, b} : Pair{b, a}; }
}  // namespace

WalkedEdges walk_medial_edges(const LoadedCurve& curve, MedialResult& result) {
  WalkedEdges report;
  const TourTopology walk = tour_topology(result, curve.exact.period());
  if (!walk.valid) {
    report.notes.push_back("boundary walk: " + walk.reason + "; edges are the traced ones");
    return report;
  }
  std::map<Pair, MedialEdge> by_pair;
  for (auto& e : result.edges) by_pair[key(e.from, e.to)] = std::move(e);
  std::vector<MedialEdge> edges;
  std::set<Pair> walk_pairs;
  bool confirmed = true;
  for (const auto& w : walk.edges) {
    const std::string& a = result.points[w.from].id;
    const std::string& b = result.points[w.to].id;
    walk_pairs.insert(key(a, b));
    const auto it = by_pair.find(key(a, b));
    if (it == by_pair.end()) {
      confirmed = false;
      report.notes.push_back("edge " + a + " - " + b + " of the boundary walk was not confirmed by tracing");
      edges.push_back({a, b, {}});
      continue;
    }
    edges.push_back(std::move(it->second));
  }
  for (const auto& [pair, e] : by_pair)
    if (!walk_pairs.count(pair)) {
      confirmed = false;
      report.notes.push_back("tracing found an edge " + pair.first + " - " + pair.second + " the boundary walk does not have");
    }
  result.edges = std::move(edges);
  report.confirmed = confirmed;
  const RefinementReport refined = refine_edge_samples(curve, result);
  if (refined.kept)
    report.notes.push_back(std::to_string(refined.kept) + " of " + std::to_string(refined.kept + refined.refined) +
                           " edge samples kept at double precision (refinement singular next to end points)");
  return report;
}

namespace {
// u inside the arc from `lo` forward to `hi` on a curve of period T (the whole curve when they coincide).
bool inside_arc(double u, double lo, double hi, double period) {
  auto ahead = [&](double x) {
    const double d = std::fmod(x - lo, period);
    return d < 0 ? d + period : d;
  };
  const double length = ahead(hi);
  return ahead(u) > 0 && ahead(u) < (length > 0 ? length : period);
}
}  // namespace

WalkedEdges walk_region_edges(const LoadedRegion& region, MedialResult& result) {
  WalkedEdges report;
  std::vector<Rational> periods;
  for (const auto& c : region.curves) periods.push_back(c.exact.period());
  const TourTopology walk = region_tour_topology(result, periods);
  if (!walk.valid) {
    report.notes.push_back("boundary walk: " + walk.reason + "; edges are the traced ones");
    return report;
  }
  auto foot = [&](const FootRef& f) -> const Foot& { return result.points[f.point].feet[f.foot]; };
  auto reversed = [&](int curve) {
    return curve == 0 ? result.reversed : static_cast<bool>(result.holes_reversed.at(static_cast<std::size_t>(curve - 1)));
  };
  // Each foot's successor on its curve's walk (the tour is the walks one after the other, each cyclic).
  std::map<std::pair<std::size_t, std::size_t>, FootRef> next;
  for (std::size_t k = 0; k < walk.tour.size();) {
    std::size_t end = k;
    while (end < walk.tour.size() && foot(walk.tour[end]).curve == foot(walk.tour[k]).curve) ++end;
    for (std::size_t q = k; q < end; ++q)
      next[{walk.tour[q].point, walk.tour[q].foot}] = walk.tour[q + 1 < end ? q + 1 : k];
    k = end;
  }
  struct Arc {
    int curve;
    double lo, hi;  // the arc from the foot at lo forward (in the input's parameter) to the one at hi
  };
  std::vector<MedialEdge> traced = std::move(result.edges);
  std::vector<char> used(traced.size(), false);
  std::vector<MedialEdge> edges;
  bool confirmed = true;
  for (const auto& w : walk.edges) {
    const std::string& a = result.points[w.from].id;
    const std::string& b = result.points[w.to].id;
    // Each side's arc runs between two feet consecutive on its curve, from `from`'s foot on to `to`'s in the input's
    // parameter (up) or back (down); the two sides of an edge run opposite ways with the region on their left, so
    // in the input's parameters the same way when one of the two curves was reversed. Where a curve holds just
    // those two feet both arcs are consecutive, so both ways are tried (two points joined by two edges around a
    // hole).
    std::array<std::array<std::optional<Arc>, 2>, 2> side_arcs;  // [side][up, down]
    for (std::size_t side = 0; side < 2; ++side) {
      const FootRef& s = w.start[side];
      const FootRef& e = w.end[side];
      auto follows = [&](const FootRef& x, const FootRef& y) {
        const FootRef& after = next.at({x.point, x.foot});
        return after.point == y.point && after.foot == y.foot;
      };
      if (follows(s, e)) side_arcs[side][0] = Arc{foot(s).curve, foot(s).u, foot(e).u};
      if (follows(e, s)) side_arcs[side][1] = Arc{foot(s).curve, foot(e).u, foot(s).u};
    }
    const bool same_way = reversed(foot(w.start[0]).curve) != reversed(foot(w.start[1]).curve);
    std::vector<std::array<Arc, 2>> ways;
    for (std::size_t up = 0; up < 2; ++up) {
      const std::size_t other = same_way ? up : 1 - up;
      if (side_arcs[0][up] && side_arcs[1][other]) ways.push_back({*side_arcs[0][up], *side_arcs[1][other]});
    }
    auto sweeps = [&](const Arc& arc, int curve, double u) {
      return arc.curve == curve &&
             (std::isnan(u) || inside_arc(u, arc.lo, arc.hi, to_double(periods[static_cast<std::size_t>(curve)])));
    };
    // A traced edge between the same points whose feet run on the walk edge's two arcs (judged at its middle
    // sample; an edge of two samples has only its ends, the points themselves, and is judged by its curves).
    int match = -1;
    for (std::size_t t = 0; t < traced.size() && match < 0; ++t) {
      const MedialEdge& e = traced[t];
      if (used[t] || !((e.from == a && e.to == b) || (e.from == b && e.to == a))) continue;
      const bool inner = e.samples.size() >= 3;
      const double u1 = inner ? e.samples[e.samples.size() / 2][3] : std::nan("");
      const double u2 = inner ? e.samples[e.samples.size() / 2][4] : std::nan("");
      for (const auto& arcs : ways)
        if ((sweeps(arcs[0], e.curves[0], u1) && sweeps(arcs[1], e.curves[1], u2)) ||
            (sweeps(arcs[1], e.curves[0], u1) && sweeps(arcs[0], e.curves[1], u2)))
          match = static_cast<int>(t);
    }
    if (match < 0) {
      confirmed = false;
      report.notes.push_back("edge " + a + " - " + b + " of the boundary walk was not confirmed by tracing");
      MedialEdge e{a, b, {}};
      e.curves = {foot(w.start[0]).curve, foot(w.start[1]).curve};
      edges.push_back(e);
      continue;
    }
    used[static_cast<std::size_t>(match)] = true;
    edges.push_back(std::move(traced[static_cast<std::size_t>(match)]));
  }
  for (std::size_t t = 0; t < traced.size(); ++t)
    if (!used[t]) {
      confirmed = false;
      report.notes.push_back("tracing found an edge " + traced[t].from + " - " + traced[t].to +
                             " the boundary walk does not have");
    }
  result.edges = std::move(edges);
  report.confirmed = confirmed;
  return report;
}

}  // namespace gsm
