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
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numeric>

#include "reference/core/input_error.hpp"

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

  // Edge manifoldness, closedness and orientation from directed-edge counts: the edges sorted by (min, max) corner,
  // each with its direction, so every test below meets them in the order of their corners.
  struct DirectedEdge {
    std::pair<int, int> key;  // (min, max)
    int forward;              // 1 when it runs from min to max
    bool operator<(const DirectedEdge& o) const { return key < o.key; }
  };
  std::vector<DirectedEdge> directed;
  directed.reserve(3 * T.size());
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      directed.push_back({{std::min(a, b), std::max(a, b)}, a < b ? 1 : 0});
    }
  std::sort(directed.begin(), directed.end());
  struct EdgeCount {
    std::pair<int, int> key;
    std::array<int, 2> count;  // {runs a < b, runs b < a}
  };
  std::vector<EdgeCount> edges;
  for (std::size_t i = 0, j; i < directed.size(); i = j) {
    EdgeCount e{directed[i].key, {0, 0}};
    for (j = i; j < directed.size() && directed[j].key == e.key; ++j) ++e.count[directed[j].forward ? 0 : 1];
    edges.push_back(e);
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

  // Vertex manifoldness: the link of every vertex (opposite edges of its faces) is one cycle. Each of its edges
  // starts at a distinct vertex here (every directed edge is in one face), so a short list is the map.
  std::vector<std::vector<std::pair<int, int>>> link(P.size());
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) link[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  for (std::size_t v = 0; v < P.size(); ++v) {
    const auto& around = link[v];
    auto next = [&](int a) {
      for (const auto& [from, to] : around)
        if (from == a) return to;
      return -1;
    };
    int steps = 0, x = around[0].first;
    do { x = next(x); ++steps; } while (x != around[0].first && x >= 0 && steps <= static_cast<int>(around.size()));
    if (steps != static_cast<int>(around.size()))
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

  // In the unit frame, so neither 1e300 nor 1e-300 coordinates overflow the products.
  const Similarity frame = unit_frame_of(P);
  double volume = 0, area = 0;
  Point3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& t : T) {
    const Point3 a = frame.to_frame(P[t[0]]), b = frame.to_frame(P[t[1]]), c = frame.to_frame(P[t[2]]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
    volume += (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]) / 6;
    for (int k = 0; k < 3; ++k) lo[k] = std::min({lo[k], a[k], b[k], c[k]}), hi[k] = std::max({hi[k], a[k], b[k], c[k]});
  }
  const double diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const double thickness = 3 * std::abs(volume) / area / diagonal;
  if (!(thickness >= min_relative_thickness)) {
    char text[160];
    std::snprintf(text, sizeof text, "too thin to tetrahedralize: mean thickness 3 * volume / area is %.3g of the "
                  "bounding-box diagonal (at least %g needed)", thickness, min_relative_thickness);
    fail(origin, text);
  }
}

Similarity unit_frame_of(const std::vector<Point3>& points) {
  // Working unit: half the largest extent of the input's own box, so squares neither overflow nor underflow.
  Point3 lo = points.at(0), hi = points.at(0);
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  double unit = 0;
  for (int k = 0; k < 3; ++k) unit = std::max(unit, hi[k] / 2 - lo[k] / 2);
  if (!(unit > 0)) unit = 1;
  Point3 mean{0, 0, 0};
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) mean[k] += p[k] / static_cast<double>(points.size());
  std::vector<Point3> d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) d[i][k] = (points[i][k] - mean[k]) / unit;
  auto dot = [](const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto unit_vector = [&](const Point3& a) {
    const double n = std::sqrt(dot(a, a));
    return Point3{a[0] / n, a[1] / n, a[2] / n};
  };
  // The lowest index whose measure is within 1e-3 of the largest; -1 when every measure is 0. On a symmetric shape
  // (a torus's outer ring) many points nearly tie; the loose margin keeps the choice, hence the frame and TetGen's
  // tets, the same under rounding and under small perturbations of the input (a copy translated by 1e12, whose
  // coordinates are rounded by 1e-4).
  auto farthest = [&](auto&& measure) {
    double best = 0;
    for (const auto& q : d) best = std::max(best, measure(q));
    if (!(best > 0)) return -1;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (measure(d[i]) >= best * (1 - 1e-3)) return static_cast<int>(i);
    return -1;
  };
  Similarity frame;
  const int a = farthest([&](const Point3& q) { return dot(q, q); });
  if (a >= 0) {
    const Point3 x = unit_vector(d[a]);
    auto off_axis = [&](const Point3& q) {
      const double t = dot(q, x);
      return Point3{q[0] - t * x[0], q[1] - t * x[1], q[2] - t * x[2]};
    };
    const int b = farthest([&](const Point3& q) { const Point3 w = off_axis(q); return dot(w, w); });
    if (b >= 0) {
      const Point3 y = unit_vector(off_axis(d[b]));
      frame.axes = {x, y, {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]}};
    }
  }
  // The box on the canonical axes, in the working unit; its centre back in mesh space.
  Point3 rlo{INFINITY, INFINITY, INFINITY}, rhi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& q : d)
    for (int k = 0; k < 3; ++k) {
      const double r = dot(frame.axes[k], q);
      rlo[k] = std::min(rlo[k], r), rhi[k] = std::max(rhi[k], r);
    }
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, rhi[k] / 2 - rlo[k] / 2);
  for (int j = 0; j < 3; ++j) {
    double offset = 0;
    for (int k = 0; k < 3; ++k) offset += frame.axes[k][j] * (rlo[k] / 2 + rhi[k] / 2);
    frame.centre[j] = mean[j] + offset * unit;
  }
  frame.scale = extent > 0 ? extent * unit : 1;
  return frame;
}

namespace {

// Lower bounds on the bytes of one vertex and one face in any encoding of the format (ASCII: a digit and a separator
// per number; binary: at least one byte per property), so a header claiming 10^9 vertices in a small file is refused
// before the reader reserves memory for them.
void check_header_counts(const std::string& path, const std::string& ext, std::uintmax_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  auto refuse = [&](const std::string& what, unsigned long long vertices, unsigned long long faces, unsigned long long need) {
    fail(path, "header claims " + std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces" + what +
                   ", which need at least " + std::to_string(need) + " bytes; the file has " + std::to_string(file_size));
  };
  if (ext == ".off") {
    std::string word;
    std::vector<unsigned long long> counts;
    bool binary = false;
    while (counts.size() < 2 && in >> word) {
      if (word[0] == '#') { std::getline(in, line); continue; }
      if (word.find("OFF") != std::string::npos) continue;
      if (word == "BINARY") { binary = true; break; }
      char* end = nullptr;
      const unsigned long long n = std::strtoull(word.c_str(), &end, 10);
      if (*end != '\0' || word[0] == '-') return;  // not a count: the reader reports the malformed header
      counts.push_back(n);
    }
    if (binary || counts.size() < 2) return;
    const long double need = 6.0L * counts[0] + 8.0L * counts[1] - 1;
    if (need > file_size) refuse("", counts[0], counts[1], static_cast<unsigned long long>(need));
  } else if (ext == ".ply") {
    unsigned long long vertices = 0, faces = 0, vertex_properties = 0;
    std::string current;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
      std::istringstream words(line);
      std::string a, b;
      unsigned long long n = 0;
      words >> a;
      if (a == "element" && words >> b >> n) {
        current = b;
        if (b == "vertex") vertices = n;
        if (b == "face") faces = n;
      } else if (a == "property" && current == "vertex") {
        ++vertex_properties;
      }
    }
    const long double need = (long double)vertices * std::max<unsigned long long>(3, vertex_properties) + 4.0L * faces;
    if (need > file_size) refuse(" (" + std::to_string(vertex_properties) + " properties per vertex)", vertices, faces,
                                 static_cast<unsigned long long>(need));
  }
}

}  // namespace

SurfaceMesh parse_surface(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(path, "no such file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (size == 0) fail(path, "empty file");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
    fail(path, "unsupported extension '" + ext + "' (expected .off, .obj, .ply, .stl or .mesh)");
  check_header_counts(path, ext, size);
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
