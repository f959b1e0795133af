#pragma once
// Level sets of a piecewise linear function on a tet mesh by marching tetrahedra (paper Sec. 4.1).
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

struct SliceMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 3>> triangles;  // normals point towards increasing f
  // From level_set (empty for a slice built by hand): per point the tet-mesh edge (below, above) it lies on, per
  // triangle the tet it was cut from.
  std::vector<std::array<int, 2>> edges;
  std::vector<int> tets;
};

// Vertices with f >= c count as above the level (simulation of simplicity), so a vertex exactly on the level
// never creates a non-manifold piece: every output vertex lies on a tet edge with one end strictly below c.
SliceMesh level_set(const TetMesh& mesh, const std::vector<double>& f, double c);

struct SliceComponent {
  SliceMesh mesh;
  std::vector<std::vector<int>> boundary_loops;  // closed vertex cycles, triangles on their left
  int genus = 0;                                 // from chi = V - E + F = 2 - 2g - b
  int holes() const { return static_cast<int>(boundary_loops.size()) - 1; }
  bool is_disk() const { return genus == 0 && boundary_loops.size() == 1; }
};

// Connected components (through shared vertices) with their boundary loops. Throws std::logic_error if a
// component is not a manifold with boundary (cannot happen for level_set output on a valid tet mesh).
std::vector<SliceComponent> split_components(const SliceMesh& slice);

}  // namespace gsm::mesh
