#include "robust/medial/medial_graph.hpp"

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

}  // namespace gsm
