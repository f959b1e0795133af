#pragma once
// Medial edges for either path's result. Fast results get their topology from tracing alone; exact results get it
// from the boundary walk (reference/medial_topology.hpp), and tracing, an independent construction, must confirm
// every edge: the traced curve leaving one end of each walk edge arrives at its other end. Exact results' samples
// are then refined on the exact curve in MPFR (reference/edge_refinement.hpp).
#include <string>
#include <vector>

#include "reference/input/curve_input.hpp"
#include "reference/core/medial_result.hpp"
#include "robust/medial/medial_trace.hpp"

namespace gsm {

struct GraphReport {
  std::string topology_source;  // "tracing" or "boundary walk"
  bool complete = false;        // every point's every branch accounted for, the graph a tree
  std::vector<std::string> notes;  // lost branches, walk/trace disagreements, why the walk failed
};

GraphReport add_medial_edges(const LoadedCurve& curve, MedialResult& result, const TraceOptions& options = {});

}  // namespace gsm
