// CGAL translation unit (heavy, ~30 s): mean-curvature-flow skeleton, the reference scripts/bench_mesh times against.
#include "robust/mesh/skeleton.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <chrono>

namespace gsm::mesh {

double full_skeleton_seconds(const SurfaceMesh& surface) {
  using K = CGAL::Simple_cartesian<double>;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  // The surface over its used vertices.
  std::vector<int> local(surface.points.size(), -1);
  SM sm;
  for (const auto& t : surface.triangles)
    for (int v : t)
      if (local[v] < 0) local[v] = static_cast<int>(sm.add_vertex(K::Point_3(surface.points[v][0], surface.points[v][1], surface.points[v][2])));
  for (const auto& t : surface.triangles)
    sm.add_face(SM::Vertex_index(local[t[0]]), SM::Vertex_index(local[t[1]]), SM::Vertex_index(local[t[2]]));
  const auto start = std::chrono::steady_clock::now();
  CGAL::Mean_curvature_flow_skeletonization<SM>::Skeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(sm, skeleton);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace gsm::mesh
