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

// The similarity the pipeline computes in: mesh space moved to the centre of the bounding box of the mesh's canonical
// axes, turned onto those axes and divided by half the box's largest extent (coordinates in [-1, 1]). The axes come
// from the points themselves (unit_frame_of), so scaled, translated and rotated copies of a mesh give TetGen, the
// skeleton and the solver the same numbers up to rounding (which slices.cpp clears), and no product of coordinates
// overflows.
struct Similarity {
  Point3 centre{0, 0, 0};
  double scale = 1;
  std::array<Point3, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // the frame's x, y, z in mesh space: orthonormal, right-handed
  Point3 to_frame(const Point3& p) const {
    const Point3 d{p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    Point3 q;
    for (int k = 0; k < 3; ++k) q[k] = (axes[k][0] * d[0] + axes[k][1] * d[1] + axes[k][2] * d[2]) / scale;
    return q;
  }
  Point3 to_mesh(const Point3& q) const {
    Point3 p;
    for (int j = 0; j < 3; ++j) p[j] = centre[j] + (axes[0][j] * q[0] + axes[1][j] * q[1] + axes[2][j] * q[2]) * scale;
    return p;
  }
};
// Canonical axes: x towards the point farthest from the points' mean, y towards the point farthest from that axis,
// z = x × y; near-ties (within 1e-3 relative) go to the lowest index, so a rotated copy picks the same points.
Similarity unit_frame_of(const std::vector<Point3>& points);

struct TetMesh {
  std::vector<Point3> points;
  std::vector<std::array<int, 4>> tets;            // positively oriented: det(x1-x0, x2-x0, x3-x0) > 0
  std::vector<std::array<int, 3>> boundary_faces;  // faces of exactly one tet
};

}  // namespace gsm::mesh
