#pragma once
// --auto constraints from the extremities of CGAL's mean-curvature-flow skeleton (the paper's hint).
#include <cstddef>
#include <string>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

struct AutoConstraints {
  int min_vertex = -1, max_vertex = -1;  // surface vertex ids
  std::string reason;                    // what was chosen and why, for the report
};

// Surfaces with more than skeleton_full_faces faces are first simplified by edge collapse to about
// skeleton_simplified_faces faces; the chosen tips are mapped to the nearest vertices of the original surface.
inline constexpr std::size_t skeleton_full_faces = 24000, skeleton_simplified_faces = 16000;

// Takes the two skeleton end points farthest apart along the skeleton and, for each, the surface vertex in
// its correspondence set farthest from the adjacent skeleton node (the tip). Skeletons without two end points
// (sphere, torus) fall back to a diameter pair: the vertex farthest from the centroid and the one farthest
// from it. Vertices not used by any triangle are ignored.
AutoConstraints auto_constraints(const SurfaceMesh& surface);

// Seconds CGAL's mean-curvature-flow skeleton takes on the whole surface (no simplified copy): the reference
// scripts/bench_mesh compares `gsm slices` with.
double full_skeleton_seconds(const SurfaceMesh& surface);

}  // namespace gsm::mesh
