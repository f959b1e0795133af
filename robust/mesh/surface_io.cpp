// CGAL translation unit: polygon-soup reading (OFF/OBJ/PLY/STL) and PMP checks.
#include "robust/mesh/surface_io.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <unordered_map>

#include "reference/input_error.hpp"

namespace gsm::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

[[noreturn]] void fail(const std::string& origin, const std::string& what) { throw InputError(origin + ": " + what); }

std::string edge_name(int a, int b) { return std::to_string(a) + "-" + std::to_string(b); }

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

void validate_surface(SurfaceMesh& mesh, const std::string& origin) {
  const auto& P = mesh.points;
  auto& T = mesh.triangles;
  if (P.empty() || T.empty()) fail(origin, "no vertices or no faces");
  for (std::size_t i = 0; i < P.size(); ++i)
    for (double c : P[i])
      if (!std::isfinite(c)) fail(origin, "vertex " + std::to_string(i) + " has a non-finite (NaN or infinite) coordinate");
  std::vector<char> used(P.size(), 0);
  for (std::size_t f = 0; f < T.size(); ++f) {
    const auto& t = T[f];
    for (int v : t) {
      if (v < 0 || static_cast<std::size_t>(v) >= P.size())
        fail(origin, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", out of range");
      used[v] = 1;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) fail(origin, "face " + std::to_string(f) + " repeats a vertex");
    const K::Point_3 a(P[t[0]][0], P[t[0]][1], P[t[0]][2]), b(P[t[1]][0], P[t[1]][1], P[t[1]][2]),
        c(P[t[2]][0], P[t[2]][1], P[t[2]][2]);
    if (CGAL::collinear(a, b, c)) fail(origin, "face " + std::to_string(f) + " is degenerate (zero area)");
  }
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!used[i]) fail(origin, "vertex " + std::to_string(i) + " is not used by any face");

  // Edge manifoldness, closedness and orientation from directed-edge counts.
  std::map<std::pair<int, int>, std::array<int, 2>> edges;  // (min,max) -> {count a<b direction, count b<a}
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}][a < b ? 0 : 1];
    }
  std::size_t boundary = 0;
  std::pair<int, int> first_boundary{};
  for (const auto& [e, c] : edges) {
    const int n = c[0] + c[1];
    if (n > 2) fail(origin, "non-manifold edge " + edge_name(e.first, e.second) + " shared by " + std::to_string(n) + " faces");
    if (n == 1 && boundary++ == 0) first_boundary = e;
  }
  if (boundary > 0)
    fail(origin, "not closed: " + std::to_string(boundary) + " boundary edges (first: " +
                     edge_name(first_boundary.first, first_boundary.second) + ")");
  for (const auto& [e, c] : edges)
    if (c[0] != 1 || c[1] != 1) fail(origin, "inconsistently oriented faces at edge " + edge_name(e.first, e.second));

  // Vertex manifoldness: the link of every vertex (opposite edges of its faces) is one cycle.
  std::vector<std::vector<std::pair<int, int>>> link(P.size());
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (std::size_t v = 0; v < P.size(); ++v) {
    std::unordered_map<int, int> next;
    for (auto [a, b] : link[v]) next[a] = b;
    int steps = 0, x = link[v][0].first;
    do { x = next[x]; ++steps; } while (x != link[v][0].first && steps <= static_cast<int>(link[v].size()));
    if (steps != static_cast<int>(link[v].size()))
      fail(origin, "non-manifold vertex " + std::to_string(v) + " (its faces form more than one fan)");
  }

  std::vector<int> parent(P.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : T) {
    parent[find_root(parent, t[1])] = find_root(parent, t[0]);
    parent[find_root(parent, t[2])] = find_root(parent, t[0]);
  }
  std::size_t components = 0;
  for (std::size_t v = 0; v < P.size(); ++v) components += find_root(parent, static_cast<int>(v)) == static_cast<int>(v);
  if (components != 1) fail(origin, "has " + std::to_string(components) + " connected components (need exactly 1)");

  std::vector<K::Point_3> points;
  points.reserve(P.size());
  for (const auto& p : P) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(T.size());
  for (const auto& t : T) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  // Only the first pair is reported; stopping early is not offered by the API, so collect and name one.
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (!pairs.empty())
    fail(origin, "self-intersecting (" + std::to_string(pairs.size()) + " face pairs intersect, e.g. faces " +
                     std::to_string(std::size_t(pairs[0].first)) + " and " + std::to_string(std::size_t(pairs[0].second)) + ")");
  if (!PMP::is_outward_oriented(sm))
    for (auto& t : T) std::swap(t[1], t[2]);
}

SurfaceMesh parse_surface(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "no such file");
  if (fs::file_size(path, ec) == 0) fail(path, "empty file");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
    fail(path, "unsupported extension '" + ext + "' (expected .off, .obj, .ply, .stl or .mesh)");
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)) || polygons.empty())
    fail(path, "cannot be parsed as " + ext.substr(1) + " (malformed, non-numeric or truncated content)");
  // STL stores each triangle with its own corners; identical corners are one vertex.
  if (ext == ".stl") PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  SurfaceMesh mesh;
  mesh.points.reserve(points.size());
  for (const auto& p : points) mesh.points.push_back({p.x(), p.y(), p.z()});
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() != 3)
      fail(path, "face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) + " vertices (only triangles are supported)");
    mesh.triangles.push_back({int(polygons[f][0]), int(polygons[f][1]), int(polygons[f][2])});
  }
  return mesh;
}

SurfaceMesh read_surface(const std::string& path) {
  SurfaceMesh mesh = parse_surface(path);
  validate_surface(mesh, path);
  return mesh;
}

}  // namespace gsm::mesh
