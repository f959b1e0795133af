#pragma once
// An exact result's medial edges: the boundary walk's (medial_topology.hpp), each confirmed by a traced one, the
// samples then refined on the exact curve in MPFR (edge_refinement.hpp). The tracing is the fast path's; the
// caller (robust/cli/medial_edges.hpp) runs it first, so this layer needs nothing above it.
#include <string>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"

namespace gsm {

struct WalkedEdges {
  bool confirmed = false;          // the walk gave a tree and tracing found exactly its edges
  std::vector<std::string> notes;  // why the walk failed, walk/trace disagreements, samples left unrefined
};

// `result` (exact, with the traced edges) and `curve` in the same frame. Replaces the edges by the walk's, keeping
// each one's traced samples (none when tracing missed it); leaves the traced edges when the walk fails.
WalkedEdges walk_medial_edges(const LoadedCurve& curve, MedialResult& result);

// A region with holes (`result` its exact result, feet on their curves, with the traced edges, each with its
// `curves`, all in the input frame): the edges of the region's boundary walk (medial_topology.hpp), each keeping
// the traced edge between its two points whose feet run on the two boundary arcs it sweeps (none when tracing
// missed it). Samples stay as traced, in double precision (the refinement above takes one curve). Leaves the
// traced edges when the walk fails.
WalkedEdges walk_region_edges(const LoadedRegion& region, MedialResult& result);

}  // namespace gsm
