#pragma once
// Distances to the solid's surface for the GSM's radii (CGAL AABB tree; kept out of every other file for compile
// time), and the reconstruction error of the medial balls.
#include <memory>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::sweep {

// Euclidean distances to the nearest point of a surface's triangles: the tree is built once, when constructed (the
// sweep builds it beside the mid-structures), and queried in parallel.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const mesh::SurfaceMesh& surface);
  ~SurfaceDistance();
  SurfaceDistance(SurfaceDistance&&) noexcept;
  SurfaceDistance& operator=(SurfaceDistance&&) noexcept;
  std::vector<double> distances(const std::vector<mesh::Point3>& points) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

// max over samples s of the distance from s to the union of the balls (centre, radius): min over balls of
// max(0, |s - c| - r). Exact (no sampling of the balls), accelerated by a uniform grid over the centres.
double distance_to_ball_union(const std::vector<mesh::Point3>& samples, const std::vector<mesh::Point3>& centres,
                              const std::vector<double>& radii);

}  // namespace gsm::sweep
