#pragma once
// CGAL's mean-curvature-flow skeleton, kept only as the reference scripts/bench_mesh and scripts/bench_gsm time the
// pipeline against (`gsm skeleton MESH`). --auto does not use it (auto_pins.hpp): its result depended on heap
// addresses (CGAL orders an internal Polyhedron_3's edges by handle) and changed from run to run.
#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

// Seconds CGAL's mean-curvature-flow skeleton takes on the whole surface.
double full_skeleton_seconds(const SurfaceMesh& surface);

}  // namespace gsm::mesh
