#pragma once
// Distances to the solid's surface for the GSM's radii (CGAL AABB tree; kept out of every other file for compile
// time), and the reconstruction error of the medial balls.
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::sweep {

// Euclidean distance from each point to the nearest point of the triangles.
std::vector<double> surface_distances(const mesh::SurfaceMesh& surface, const std::vector<mesh::Point3>& points);

// max over samples s of the distance from s to the union of the balls (centre, radius): min over balls of
// max(0, |s - c| - r). Exact (no sampling of the balls), accelerated by a uniform grid over the centres.
double distance_to_ball_union(const std::vector<mesh::Point3>& samples, const std::vector<mesh::Point3>& centres,
                              const std::vector<double>& radii);

}  // namespace gsm::sweep
