#pragma once
// Medial edges of a fast result: tracing (medial_trace.hpp) is its topology. An exact result's edges come from the
// boundary walk, confirmed by tracing: robust/cli/medial_edges.hpp composes the two.
#include <string>
#include <vector>

#include "reference/core/fast_curve.hpp"
#include "reference/core/medial_result.hpp"
#include "robust/medial/medial_trace.hpp"

namespace gsm {

struct GraphReport {
  std::string topology_source;  // "tracing" or "boundary walk"
  bool complete = false;        // every point's every branch accounted for, the graph a tree (h cycles)
  std::vector<std::string> notes;  // lost branches, walk/trace disagreements, why the walk failed
};

// Replaces result.edges by the traced ones, the topology of a fast result (topology_source "tracing").
GraphReport add_medial_edges(const FastCurve& curve, MedialResult& result, const TraceOptions& options = {});

// A region with holes: the traced edges (trace_medial_edges above), complete when every branch is accounted for
// and the graph is connected with exactly h independent cycles (#edges = #points - 1 + h).
GraphReport add_medial_edges(const FastRegion& region, MedialResult& result, const TraceOptions& options = {});

}  // namespace gsm
