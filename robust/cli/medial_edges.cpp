#include "robust/cli/medial_edges.hpp"

#include "reference/topology/walk_edges.hpp"

namespace gsm {

GraphReport add_medial_edges(const LoadedCurve& curve, MedialResult& result, const TraceOptions& options) {
  const FastCurve fast = curve.fast_view();
  if (result.mode != "exact") return add_medial_edges(fast, result, options);
  // Traced, walked and refined in the unit frame, like the points; the enclosures mapped exactly for the walk.
  MedialResult unit = curve.frame.to_unit(result);
  const TraceReport traced = trace_medial_edges(fast.unit_view(), unit, options);
  GraphReport report;
  report.topology_source = "boundary walk";
  report.notes = traced.lost;
  const WalkedEdges walked = walk_medial_edges(curve.unit_view(), unit);
  report.notes.insert(report.notes.end(), walked.notes.begin(), walked.notes.end());
  report.complete = walked.confirmed && traced.complete();
  result.edges = curve.frame.to_input(unit).edges;
  return report;
}

GraphReport add_medial_edges(const LoadedRegion& region, MedialResult& result, const TraceOptions& options) {
  if (region.hole_count() == 0) return add_medial_edges(region.outer(), result, options);
  const FastRegion fast = region.fast_view();
  if (result.mode != "exact") return add_medial_edges(fast, result, options);
  // Traced in the shared unit frame (trace_medial_edges maps back per curve); walked in the input's parameters.
  const TraceReport traced = trace_medial_edges(fast, result, options);
  GraphReport report;
  report.topology_source = "boundary walk";
  report.notes = traced.lost;
  const WalkedEdges walked = walk_region_edges(region, result);
  report.notes.insert(report.notes.end(), walked.notes.begin(), walked.notes.end());
  report.complete = walked.confirmed && traced.complete();
  return report;
}

}  // namespace gsm
