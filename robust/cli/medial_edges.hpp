#pragma once
// Where the exact and fast paths meet (the CLI's, and the suites comparing the paths): a result's medial edges
// for either path. Fast results get their topology from tracing alone (robust/medial/medial_graph.hpp); exact
// results from the boundary walk, and tracing, an independent construction, must confirm every edge: the traced
// curve leaving one end of each walk edge arrives at its other end (reference/topology/walk_edges.hpp).
#include "reference/core/medial_result.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "robust/medial/medial_graph.hpp"

namespace gsm {

GraphReport add_medial_edges(const LoadedCurve& curve, MedialResult& result, const TraceOptions& options = {});

// A region with holes, the same way: the boundary walk over all its curves (walk_region_edges), every edge
// confirmed by a traced one sweeping the same two arcs; fast results get the traced edges alone. A region of one
// curve is the overload above on it.
GraphReport add_medial_edges(const LoadedRegion& region, MedialResult& result, const TraceOptions& options = {});

}  // namespace gsm
