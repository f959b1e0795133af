#pragma once
// Plain mesh data passed between the pipeline stages; CGAL types stay inside the .cpp files that need them.
#include <array>
#include <vector>

#include "reference/core/vec2.hpp"

namespace gsm::mesh {

using Point3 = std::array<double, 3>;

struct SurfaceMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 3>> triangles;  // consistently oriented, outward normals
};

// The similarity the pipeline computes in: mesh space moved so the bounding box's centre is the origin and divided by
// half its largest extent (coordinates in [-1, 1]). Scaled and translated copies of a mesh then give TetGen, the
// skeleton and the solver the same numbers up to rounding (which slices.cpp clears), and no product of coordinates
// overflows.
struct Similarity {
  Point3 centre{0, 0, 0};
  double scale = 1;
  Point3 to_frame(const Point3& p) const {
    return {(p[0] - centre[0]) / scale, (p[1] - centre[1]) / scale, (p[2] - centre[2]) / scale};
  }
  Point3 to_mesh(const Point3& p) const {
    return {centre[0] + p[0] * scale, centre[1] + p[1] * scale, centre[2] + p[2] * scale};
  }
};
Similarity unit_frame_of(const std::vector<Point3>& points);

struct TetMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 4>> tets;            // positively oriented: det(x1-x0, x2-x0, x3-x0) > 0
  std::vector<std::array<int, 3>> boundary_faces;  // faces of exactly one tet
};

}  // namespace gsm::mesh
