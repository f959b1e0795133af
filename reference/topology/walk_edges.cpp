#include "reference/topology/walk_edges.hpp"

#include <map>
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

WalkedEdges walk_region_edges(const LoadedRegion& region, MedialResult& result) {
  WalkedEdges report;
  std::vector<Rational> periods;
  for (const auto& c : region.curves) periods.push_back(c.exact.period());
  const TourTopology walk = region_tour_topology(result, periods);
  result.edges.clear();
  if (!walk.valid) {
    report.notes.push_back("boundary walk: " + walk.reason + "; no edges");
    return report;
  }
  for (const auto& w : walk.edges) result.edges.push_back({result.points[w.from].id, result.points[w.to].id, {}});
  report.notes.push_back("edges from the boundary walks of the " + std::to_string(region.curves.size()) +
                         " curves, not confirmed by tracing (the tracer follows a single curve) and without samples");
  return report;
}

}  // namespace gsm
