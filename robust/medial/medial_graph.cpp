#include "robust/medial/medial_graph.hpp"

#include <map>
#include <numeric>

namespace gsm {

GraphReport add_medial_edges(const FastCurve& curve, MedialResult& result, const TraceOptions& options) {
  // Traced in the unit frame, like the points: double steps there do not depend on position or size.
  MedialResult unit = curve.to_unit.apply(result);
  const TraceReport traced = trace_medial_edges(curve.unit_view(), unit, options);
  GraphReport report;
  report.notes = traced.lost;
  report.topology_source = "tracing";
  report.complete = traced.complete() && unit.edges.size() + 1 == unit.points.size();
  if (traced.complete() && !report.complete)
    report.notes.push_back(std::to_string(unit.edges.size()) + " traced edges on " +
                           std::to_string(unit.points.size()) + " points: not a tree");
  result.edges = curve.to_input.apply(unit).edges;
  return report;
}

GraphReport add_medial_edges(const FastRegion& region, MedialResult& result, const TraceOptions& options) {
  const TraceReport traced = trace_medial_edges(region, result, options);
  GraphReport report;
  report.notes = traced.lost;
  report.topology_source = "tracing";
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < result.points.size(); ++i) index[result.points[i].id] = i;
  std::vector<std::size_t> parent(result.points.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::size_t components = result.points.size();
  for (const auto& e : result.edges) {
    const std::size_t a = find(index.at(e.from)), b = find(index.at(e.to));
    if (a != b) parent[a] = b, --components;
  }
  const std::size_t holes = region.hole_count();
  const bool graph = components == 1 && result.edges.size() + 1 == result.points.size() + holes;
  report.complete = traced.complete() && graph;
  if (traced.complete() && !graph)
    report.notes.push_back(std::to_string(result.edges.size()) + " traced edges on " +
                           std::to_string(result.points.size()) + " points in " + std::to_string(components) +
                           " component(s): not a connected graph with " + std::to_string(holes) +
                           " independent cycles");
  return report;
}

}  // namespace gsm
