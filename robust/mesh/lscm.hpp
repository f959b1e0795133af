#pragma once
// LSCM flattening of one slice component.
#include <string>

#include "robust/mesh/level_set.hpp"

namespace gsm::mesh {

struct Flattening {
  std::vector<Vec2> uv;     // one per component vertex, same units as the 3D mesh (total areas equal)
  std::size_t flipped = 0;    // triangles with non-positive signed area in uv
  std::string failure;        // non-empty when no map could be computed
  std::string method = "lscm";  // "lscm", "mean_value" or "tutte" (see flatten_convex)
  double lscm_blend = 0;      // convex fallbacks: weight t of the LSCM map in (1 - t) convex + t LSCM (0: none)
  bool ok() const { return failure.empty() && flipped == 0; }
};

// The component must have at least one boundary loop (holes allowed: LSCM has a free boundary). The result is
// oriented so that uv triangles are counter-clockwise.
Flattening flatten_lscm(const SliceMesh& mesh);

// Flip-free fallback for a genus-0 component (one or more boundary loops, as split_components gives them):
// holes are closed by a virtual fan vertex each, the longest loop (3D length) goes onto a circle by arc length,
// and every other vertex is the mean-value (Floater 2003) convex combination of its neighbours. Positive weights
// and a convex boundary make this a bijection onto the disk (Tutte/Floater); if rounding still leaves a flipped
// triangle, uniform (Tutte) weights are tried. When `lscm` holds a map (with flips), the result is then moved
// towards it: uv = (1 - t) convex + t LSCM (LSCM aligned by a similarity first), with t the largest value, from
// the exact per-triangle area quadratics, keeping every triangle (fan ones included) positive and the outer
// loop simple, so the map stays injective. Same units and orientation as flatten_lscm.
Flattening flatten_convex(const SliceMesh& mesh, const std::vector<std::vector<int>>& boundary_loops,
                          const Flattening* lscm = nullptr);

// Whether the closed polygon through uv[loop[0]], uv[loop[1]], ... has no two non-adjacent edges that meet.
bool polygon_is_simple(const std::vector<Vec2>& uv, const std::vector<int>& loop);

}  // namespace gsm::mesh
