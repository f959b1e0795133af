#pragma once
// Plain mesh data passed between the pipeline stages; CGAL types stay inside the .cpp files that need them.
#include <array>
#include <vector>

namespace gsm::mesh {

using Point3 = std::array<double, 3>;
using Point2 = std::array<double, 2>;

struct SurfaceMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 3>> triangles;  // consistently oriented, outward normals
};

struct TetMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 4>> tets;            // positively oriented: det(x1-x0, x2-x0, x3-x0) > 0
  std::vector<std::array<int, 3>> boundary_faces;  // faces of exactly one tet
};

}  // namespace gsm::mesh
