#pragma once
// --auto pins: the two ends of an approximate geodesic diameter of the surface, found by repeated farthest-vertex
// sweeps (Dijkstra along the surface's edges). Deterministic and independent of the mesh's placement: distances are
// intrinsic, near-ties (within 1e-9 relative) go to the lowest vertex index.
#include <string>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

struct AutoConstraints {
  int min_vertex = -1, max_vertex = -1;  // surface vertex ids
  std::string reason;                    // what was chosen and why, for the report
};

// Starts at the vertex farthest from the centroid of the used vertices, goes to the vertex farthest from it along
// the edges, and from there on to the farthest vertex while that lengthens the path (at most 8 sweeps); the last
// two are the pins (min first). Vertices not used by any triangle are ignored.
AutoConstraints auto_constraints(const SurfaceMesh& surface);

}  // namespace gsm::mesh
