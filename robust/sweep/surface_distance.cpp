#include "robust/sweep/surface_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsm::sweep {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
}  // namespace

struct SurfaceDistance::Tree {
  Triangles triangles;
  AabbTree tree;
};

SurfaceDistance::SurfaceDistance(const mesh::SurfaceMesh& surface) : tree_(std::make_unique<Tree>()) {
  tree_->triangles.reserve(surface.triangles.size());
  auto P = [&](int i) { return K::Point_3(surface.points[i][0], surface.points[i][1], surface.points[i][2]); };
  for (const auto& t : surface.triangles) tree_->triangles.emplace_back(P(t[0]), P(t[1]), P(t[2]));
  tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
}

SurfaceDistance::~SurfaceDistance() = default;
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;
SurfaceDistance& SurfaceDistance::operator=(SurfaceDistance&&) noexcept = default;

std::vector<double> SurfaceDistance::distances(const std::vector<mesh::Point3>& points) const {
  std::vector<double> out(points.size());
  // Queries only read the tree, so they run in parallel.
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t k) {
    out[k] = std::sqrt(tree_->tree.squared_distance(K::Point_3(points[k][0], points[k][1], points[k][2])));
  });
  return out;
}

double distance_to_ball_union(const std::vector<mesh::Point3>& samples, const std::vector<mesh::Point3>& centres,
                              const std::vector<double>& radii) {
  if (centres.empty() || samples.empty()) return samples.empty() ? 0 : std::numeric_limits<double>::infinity();
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& c : centres)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  const int n = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(centres.size()) / 4)));
  const double cell = extent / n + 1e-300;
  auto index = [&](int a, double x) { return std::clamp(static_cast<int>((x - lo[a]) / cell), 0, n - 1); };
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(n) * n * n);
  for (std::size_t k = 0; k < centres.size(); ++k)
    grid[(index(0, centres[k][0]) * n + index(1, centres[k][1])) * n + index(2, centres[k][2])].push_back(static_cast<int>(k));
  const double r_max = *std::max_element(radii.begin(), radii.end());
  // Each sample's distance on its own (in parallel: the sweep's last serial stage before the picture), then the
  // largest.
  std::vector<double> nearest(samples.size());
  tbb::parallel_for(std::size_t(0), samples.size(), [&](std::size_t q) {
    const mesh::Point3& s = samples[q];
    // Visit shells of cells around the sample's (clamped) cell; stop once every unvisited centre is farther than
    // the best value found plus the largest radius.
    const int c0 = index(0, s[0]), c1 = index(1, s[1]), c2 = index(2, s[2]);
    double outside = 0;  // distance from s to the grid's box, a lower bound for every centre
    for (int a = 0; a < 3; ++a) outside = std::hypot(outside, std::max({lo[a] - s[a], s[a] - hi[a], 0.0}));
    double best = INFINITY;
    for (int ring = 0; ring < n; ++ring) {
      if (ring > 0 && std::max(outside, (ring - 1) * cell) - r_max > best) break;
      for (int i = c0 - ring; i <= c0 + ring; ++i)
        for (int j = c1 - ring; j <= c1 + ring; ++j)
          for (int k = c2 - ring; k <= c2 + ring; ++k) {
            if (i < 0 || j < 0 || k < 0 || i >= n || j >= n || k >= n) continue;
            if (std::max({std::abs(i - c0), std::abs(j - c1), std::abs(k - c2)}) != ring) continue;
            for (int b : grid[(i * n + j) * n + k]) {
              const double d = std::hypot(s[0] - centres[b][0], s[1] - centres[b][1], s[2] - centres[b][2]) - radii[b];
              best = std::min(best, std::max(0.0, d));
            }
          }
    }
    nearest[q] = best;
  });
  return *std::max_element(nearest.begin(), nearest.end());
}

}  // namespace gsm::sweep
