#include "robust/mesh/auto_pins.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <utility>
#include <vector>

namespace gsm::mesh {
namespace {

double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// The lowest index among the vertices whose value is within 1e-9 (relative) of the largest: a rotated or scaled copy
// of the mesh, whose values differ only by rounding, picks the same vertex.
int farthest(const std::vector<double>& value, const std::vector<int>& used) {
  double best = -std::numeric_limits<double>::infinity();
  for (int v : used)
    if (std::isfinite(value[v])) best = std::max(best, value[v]);
  for (int v : used)
    if (std::isfinite(value[v]) && value[v] >= best - 1e-9 * std::abs(best)) return v;
  return used.front();
}

}  // namespace

AutoConstraints auto_constraints(const SurfaceMesh& surface) {
  const std::size_t n = surface.points.size();
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (const auto& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      // Each edge of a closed oriented surface is a -> b in one triangle and b -> a in the other: keep one direction.
      if (a < b) {
        const double w = distance(surface.points[a], surface.points[b]);
        adjacent[a].push_back({b, w});
        adjacent[b].push_back({a, w});
      }
    }
  std::vector<int> used;
  for (std::size_t v = 0; v < n; ++v)
    if (!adjacent[v].empty()) used.push_back(static_cast<int>(v));
  AutoConstraints out;
  if (used.size() < 2) return out;

  auto along_edges = [&](int source) {
    std::vector<double> d(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    d[source] = 0;
    queue.push({0, source});
    while (!queue.empty()) {
      const auto [dv, v] = queue.top();
      queue.pop();
      if (dv > d[v]) continue;
      for (const auto& [w, len] : adjacent[v])
        if (dv + len < d[w]) d[w] = dv + len, queue.push({d[w], w});
    }
    return d;
  };

  Point3 centroid{0, 0, 0};
  for (int v : used)
    for (int k = 0; k < 3; ++k) centroid[k] += surface.points[v][k] / static_cast<double>(used.size());
  std::vector<double> from_centroid(n, -std::numeric_limits<double>::infinity());
  for (int v : used) from_centroid[v] = distance(surface.points[v], centroid);
  const int start = farthest(from_centroid, used);

  int a = start;
  std::vector<double> d = along_edges(a);
  int b = farthest(d, used);
  double length = d[b];
  int sweeps = 2;
  for (; sweeps < 8; ++sweeps) {
    const std::vector<double> e = along_edges(b);
    const int c = farthest(e, used);
    if (!(e[c] > length * (1 + 1e-9))) break;
    a = b, b = c, length = e[c];
  }
  out.min_vertex = a;
  out.max_vertex = b;
  std::ostringstream why;
  why << "geodesic diameter along the surface's edges: vertices " << a << " and " << b << ", " << length
      << " apart in the unit frame (" << sweeps << " farthest-vertex sweeps from vertex " << start
      << ", the farthest from the centroid)";
  out.reason = why.str();
  return out;
}

}  // namespace gsm::mesh
