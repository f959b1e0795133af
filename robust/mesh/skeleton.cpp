// CGAL translation unit (heavy, ~30 s): mean-curvature-flow skeleton.
#include "robust/mesh/skeleton.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace gsm::mesh {
namespace {
using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SM>;
using Skeleton = Skeletonization::Skeleton;

double dist(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

std::string point_text(const Point3& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

// The surface as a CGAL Surface_mesh over its used vertices; global[i] is the surface id of mesh vertex i.
SM surface_mesh(const SurfaceMesh& surface, std::vector<int>& global) {
  std::vector<int> local(surface.points.size(), -1);
  SM sm;
  for (const auto& t : surface.triangles)
    for (int v : t)
      if (local[v] < 0) {
        local[v] = static_cast<int>(global.size());
        global.push_back(v);
        sm.add_vertex(K::Point_3(surface.points[v][0], surface.points[v][1], surface.points[v][2]));
      }
  for (const auto& t : surface.triangles)
    sm.add_face(SM::Vertex_index(local[t[0]]), SM::Vertex_index(local[t[1]]), SM::Vertex_index(local[t[2]]));
  return sm;
}

}  // namespace

double full_skeleton_seconds(const SurfaceMesh& surface) {
  std::vector<int> global;
  const SM sm = surface_mesh(surface, global);
  const auto start = std::chrono::steady_clock::now();
  Skeleton skel;
  CGAL::extract_mean_curvature_flow_skeleton(sm, skel);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

AutoConstraints auto_constraints(const SurfaceMesh& surface) {
  std::vector<int> global;
  SM sm = surface_mesh(surface, global);

  // Large surfaces: the skeleton of an edge-collapsed copy (Lindstrom-Turk cost and placement) is nearly the same
  // and much cheaper; its vertices are mapped back to the nearest original surface vertex.
  const bool simplified = sm.number_of_faces() > skeleton_full_faces;
  if (simplified) {
    namespace SMS = CGAL::Surface_mesh_simplification;
    SMS::Count_stop_predicate<SM> stop(skeleton_simplified_faces * 3 / 2);  // edges = 3/2 faces on a closed mesh
    SMS::edge_collapse(sm, stop);
    sm.collect_garbage();
  }
  auto original = [&](SM::Vertex_index sv) {
    if (!simplified) return global[std::size_t(sv)];
    const auto& q = sm.point(sv);
    const Point3 p{q.x(), q.y(), q.z()};
    int best = global[0];
    for (int g : global)
      if (dist(surface.points[g], p) < dist(surface.points[best], p)) best = g;
    return best;
  };

  Skeleton skel;
  CGAL::extract_mean_curvature_flow_skeleton(sm, skel);
  auto pt = [&](Skeleton::vertex_descriptor v) { return Point3{skel[v].point.x(), skel[v].point.y(), skel[v].point.z()}; };
  std::vector<Skeleton::vertex_descriptor> ends;
  for (auto v : boost::make_iterator_range(boost::vertices(skel)))
    if (boost::degree(v, skel) == 1) ends.push_back(v);

  AutoConstraints out;
  if (ends.size() >= 2) {
    // Dijkstra along the skeleton from every end point; keep the pair farthest apart.
    const std::size_t nv = boost::num_vertices(skel);
    double best = -1;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      std::vector<double> d(nv, std::numeric_limits<double>::infinity());
      using Item = std::pair<double, std::size_t>;
      std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
      d[ends[i]] = 0;
      queue.push({0, ends[i]});
      while (!queue.empty()) {
        auto [dv, v] = queue.top();
        queue.pop();
        if (dv > d[v]) continue;
        for (auto w : boost::make_iterator_range(boost::adjacent_vertices(v, skel))) {
          const double nd = dv + dist(pt(v), pt(w));
          if (nd < d[w]) d[w] = nd, queue.push({nd, w});
        }
      }
      for (std::size_t j = i + 1; j < ends.size(); ++j)
        if (d[ends[j]] > best && std::isfinite(d[ends[j]])) best = d[ends[j]], bi = i, bj = j;
    }
    auto tip = [&](Skeleton::vertex_descriptor e) {
      const Point3 inner = pt(*boost::adjacent_vertices(e, skel).first);
      int chosen = -1;
      double far = -1;
      SM::Vertex_index tip_vertex;
      for (auto sv : skel[e].vertices) {
        const auto& q = sm.point(sv);
        const double d = dist(Point3{q.x(), q.y(), q.z()}, inner);
        if (d > far) far = d, tip_vertex = sv, chosen = 0;
      }
      if (chosen == 0) chosen = original(tip_vertex);
      if (chosen < 0)  // an end without correspondences: the surface vertex nearest to it
        for (std::size_t k = 0; k < global.size(); ++k)
          if (chosen < 0 || dist(surface.points[global[k]], pt(e)) < dist(surface.points[chosen], pt(e))) chosen = global[k];
      return chosen;
    };
    if (best >= 0) {
      out.min_vertex = tip(ends[bi]);
      out.max_vertex = tip(ends[bj]);
      out.reason = std::string(simplified ? "skeleton of a copy simplified to " + std::to_string(sm.number_of_faces()) + " faces" : "skeleton") +
                   " has " + std::to_string(ends.size()) + " end points; the two farthest apart along it (" +
                   std::to_string(best) + ") are at " + point_text(pt(ends[bi])) + " and " + point_text(pt(ends[bj]));
    }
  }
  if (out.min_vertex < 0 || out.min_vertex == out.max_vertex) {
    Point3 c{0, 0, 0};
    for (int g : global)
      for (int k = 0; k < 3; ++k) c[k] += surface.points[g][k] / global.size();
    auto farthest = [&](const Point3& from) {
      int f = global[0];
      for (int g : global)
        if (dist(surface.points[g], from) > dist(surface.points[f], from)) f = g;
      return f;
    };
    out.min_vertex = farthest(c);
    out.max_vertex = farthest(surface.points[out.min_vertex]);
    out.reason = "skeleton has " + std::to_string(ends.size()) +
                 " end point(s), fewer than two distinct tips; using a diameter pair of surface vertices instead";
  }
  return out;
}

}  // namespace gsm::mesh
