#include "robust/sweep/sweep.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unistd.h>

#include "reference/core/curve_eval.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/input/region_input.hpp"
#include "reference/core/input_error.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/medial/medial_graph.hpp"
#include "robust/mesh/flow.hpp"
#include "robust/mesh/union_find.hpp"
#include "robust/medial/midstructure.hpp"
#include "robust/sweep/slices_dir.hpp"
#include "robust/sweep/surface_distance.hpp"

namespace gsm::sweep {
namespace {

namespace fs = std::filesystem;
using mesh::Point3;
using mesh::UnionFind;

// A partition of leaves restricted to the leaves both sides see, parts without such leaves dropped.
std::set<std::set<int>> restricted_partition(const std::vector<std::set<int>>& parts, const std::set<int>& common) {
  std::set<std::set<int>> out;
  for (const auto& s : parts) {
    std::set<int> r;
    std::set_intersection(s.begin(), s.end(), common.begin(), common.end(), std::inserter(r, r.end()));
    if (!r.empty()) out.insert(r);
  }
  return out;
}

Point3 lerp(const Point3& a, const Point3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }
double distance2(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }
double triangle_area(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return 0.5 * std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
}

// Closest point to q on segment ab: the parameter t in [0, 1].
template <class P>
double segment_parameter(const P& a, const P& b, const P& q) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < a.size(); ++k) num += (q[k] - a[k]) * (b[k] - a[k]), den += (b[k] - a[k]) * (b[k] - a[k]);
  return den > 0 ? std::clamp(num / den, 0.0, 1.0) : 0.0;
}

// The slice's 2D -> 3D map (docs/slices.md): a uv point maps by the barycentric coordinates of the uv triangle
// containing it; a point just outside the flattened boundary (a foot on the fitted curve) by the closest point of
// the nearest triangle. A uniform grid over the triangles' boxes keeps lookups local. The flattening is conformal, not
// isometric: near a neck (a slice just short of a split) lengths shrink by a factor of 3 and more on one side of it,
// so the map also gives the local 3D length per uv length, per vertex sqrt(3D area / uv area) of its triangles,
// interpolated as the position is.
class UvMap {
 public:
  UvMap(const std::vector<Vec2>& uv, const std::vector<Point3>& xyz, const std::vector<std::array<int, 3>>& triangles)
      : uv_(uv), xyz_(xyz), tri_(triangles) {
    lo_ = {INFINITY, INFINITY};
    Vec2 hi{-INFINITY, -INFINITY};
    for (const auto& p : uv)
      for (int a = 0; a < 2; ++a) lo_[a] = std::min(lo_[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    n_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(triangles.size()) / 2)));
    cell_ = std::max(hi[0] - lo_[0], hi[1] - lo_[1]) / n_ + 1e-300;
    grid_.resize(static_cast<std::size_t>(n_) * n_);
    std::vector<double> area3(uv.size(), 0), area_uv(uv.size(), 0);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      int i0 = n_, i1 = -1, j0 = n_, j1 = -1;
      for (int c : triangles[t]) {
        i0 = std::min(i0, cell(0, uv[c][0])), i1 = std::max(i1, cell(0, uv[c][0]));
        j0 = std::min(j0, cell(1, uv[c][1])), j1 = std::max(j1, cell(1, uv[c][1]));
      }
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) grid_[i * n_ + j].push_back(static_cast<int>(t));
      const auto& T = triangles[t];
      const double a3 = triangle_area(xyz[T[0]], xyz[T[1]], xyz[T[2]]), a2 = std::abs(uv_area(T));
      for (int c : T) area3[c] += a3, area_uv[c] += a2;
    }
    scale_.resize(uv.size());
    for (std::size_t v = 0; v < uv.size(); ++v) scale_[v] = area_uv[v] > 0 ? std::sqrt(area3[v] / area_uv[v]) : 1;
  }

  Point3 operator()(const Vec2& q) const {
    const Place p = locate(q);
    const Point3 &A = xyz_[p.vertex[0]], &B = xyz_[p.vertex[1]], &C = xyz_[p.vertex[2]];
    Point3 image;
    for (int k = 0; k < 3; ++k) image[k] = A[k] + p.l1 * (B[k] - A[k]) + p.l2 * (C[k] - A[k]);
    return image;
  }

  // 3D length per uv length at q.
  double length_scale(const Vec2& q) const {
    const Place p = locate(q);
    const double a = scale_[p.vertex[0]], b = scale_[p.vertex[1]], c = scale_[p.vertex[2]];
    return a + p.l1 * (b - a) + p.l2 * (c - a);
  }

 private:
  // The point of the slice mesh nearest to a uv point: a + l1 (b - a) + l2 (c - a) over the vertices a, b, c.
  struct Place {
    std::array<int, 3> vertex{0, 0, 0};
    double l1 = 0, l2 = 0;
  };

  Place locate(const Vec2& q) const {
    const int ci = cell(0, q[0]), cj = cell(1, q[1]);
    double best = INFINITY;  // squared
    Place result;
    // Rings of cells until a triangle containing q is found or the ring is farther than the best distance.
    for (int ring = 0; ring <= n_; ++ring) {
      if (ring > 1 && (ring - 1) * cell_ * (ring - 1) * cell_ > best) break;
      for (int i = ci - ring; i <= ci + ring; ++i)
        for (int j = cj - ring; j <= cj + ring; ++j) {
          if (i < 0 || j < 0 || i >= n_ || j >= n_ || std::max(std::abs(i - ci), std::abs(j - cj)) != ring) continue;
          for (int t : grid_[i * n_ + j]) {
            Place p;
            const double d = triangle_distance2(t, q, p);
            if (d == 0) return p;
            if (d < best) best = d, result = p;
          }
        }
    }
    return result;
  }

  int cell(int axis, double x) const { return std::clamp(static_cast<int>((x - lo_[axis]) / cell_), 0, n_ - 1); }

  double uv_area(const std::array<int, 3>& T) const {
    const Vec2 &a = uv_[T[0]], &b = uv_[T[1]], &c = uv_[T[2]];
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }

  // Squared distance from q to uv triangle t, and the closest point of it.
  double triangle_distance2(int t, const Vec2& q, Place& place) const {
    const auto& T = tri_[t];
    const Vec2 &a = uv_[T[0]], &b = uv_[T[1]], &c = uv_[T[2]];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (det != 0) {
      const double l1 = ((q[0] - a[0]) * (c[1] - a[1]) - (q[1] - a[1]) * (c[0] - a[0])) / det;
      const double l2 = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / det;
      if (l1 >= 0 && l2 >= 0 && l1 + l2 <= 1) {
        place = {T, l1, l2};
        return 0;
      }
    }
    double best = INFINITY;
    for (int e = 0; e < 3; ++e) {
      const int i = T[e], j = T[(e + 1) % 3];
      const double s = segment_parameter(uv_[i], uv_[j], q);
      const double dx = uv_[i][0] + s * (uv_[j][0] - uv_[i][0]) - q[0], dy = uv_[i][1] + s * (uv_[j][1] - uv_[i][1]) - q[1];
      const double d = dx * dx + dy * dy;
      if (d < best) best = d, place = {{i, j, j}, s, 0};
    }
    return best;
  }

  const std::vector<Vec2>& uv_;
  const std::vector<Point3>& xyz_;
  const std::vector<std::array<int, 3>>& tri_;
  Vec2 lo_{};
  int n_ = 1;
  double cell_ = 1;
  std::vector<std::vector<int>> grid_;
  std::vector<double> scale_;  // per vertex: 3D length per uv length
};

// A boundary loop of a slice component, with the triangle on the left of each of its segments and the cumulative 3D
// arc length (the parameter feet are compared by, Sec. 6.2).
struct Loop {
  std::vector<int> vertices;   // cycle; segment k runs from vertices[k] to vertices[k + 1 mod n]
  std::vector<int> triangle;   // the slice triangle of segment k
  std::vector<double> arc;     // arc[k]: 3D arc length at vertices[k]; arc[n] = length
  double length() const { return arc.back(); }
};

// Every boundary loop of a slice component, the outer one (largest uv area) first, the holes' after it in the order
// of their smallest vertex id.
std::vector<Loop> boundary_loops(const SlicePly& ply, const std::string& path) {
  // Directed edges sorted by (from, to), the last triangle of a repeated one kept: a sorted list, not a map (this ran
  // for every component of every slice).
  struct Half {
    int from, to, triangle;
  };
  std::vector<Half> half;
  half.reserve(3 * ply.triangles.size());
  for (std::size_t t = 0; t < ply.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) half.push_back({ply.triangles[t][e], ply.triangles[t][(e + 1) % 3], static_cast<int>(t)});
  auto key = [](const Half& h) { return std::make_pair(h.from, h.to); };
  std::stable_sort(half.begin(), half.end(), [&](const Half& a, const Half& b) { return key(a) < key(b); });
  std::vector<Half> unique;
  for (std::size_t i = 0; i < half.size(); ++i)
    if (i + 1 == half.size() || key(half[i + 1]) != key(half[i])) unique.push_back(half[i]);
  auto present = [&](int from, int to) {
    return std::binary_search(unique.begin(), unique.end(), Half{from, to, 0},
                              [&](const Half& a, const Half& b) { return key(a) < key(b); });
  };
  const std::size_t vertex_count = ply.points.size();
  std::vector<std::pair<int, int>> next(vertex_count, {-1, -1});  // boundary: start vertex -> (end vertex, triangle)
  bool any = false;
  for (const Half& h : unique)
    if (!present(h.to, h.from)) {
      if (next[h.from].first >= 0) throw InputError(path + ": boundary is not a set of simple loops");
      next[h.from] = {h.to, h.triangle};
      any = true;
    }
  if (!any) throw InputError(path + ": slice mesh has no boundary");
  std::vector<Loop> loops;
  std::vector<double> areas;
  std::vector<char> seen(vertex_count, 0);
  for (std::size_t start = 0; start < vertex_count; ++start) {  // ascending: each loop found from its smallest vertex id
    if (next[start].first < 0 || seen[start]) continue;
    Loop loop;
    for (int v = static_cast<int>(start); !seen[v];) {
      seen[v] = 1;
      if (next[v].first < 0) throw InputError(path + ": boundary loop is not closed");
      loop.vertices.push_back(v);
      loop.triangle.push_back(next[v].second);
      v = next[v].first;
    }
    double area = 0;
    const std::size_t n = loop.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const int a = loop.vertices[k], b = loop.vertices[(k + 1) % n];
      area += ply.uv.empty() ? distance(ply.points[a], ply.points[b])
                             : ply.uv[a][0] * ply.uv[b][1] - ply.uv[b][0] * ply.uv[a][1];
    }
    loop.arc.assign(1, 0.0);
    for (std::size_t k = 0; k < n; ++k)
      loop.arc.push_back(loop.arc.back() + distance(ply.points[loop.vertices[k]], ply.points[loop.vertices[(k + 1) % n]]));
    loops.push_back(std::move(loop));
    areas.push_back(std::fabs(area));
  }
  const std::size_t outer = std::max_element(areas.begin(), areas.end()) - areas.begin();
  std::rotate(loops.begin(), loops.begin() + outer, loops.begin() + outer + 1);
  return loops;
}

// A foot: on which boundary loop and where on it (arc length), its 3D point, and a tet containing it (start of its
// flow line).
struct FootPosition {
  int loop = 0;
  double arc = 0;
  Point3 point{};
  int tet = -1;
};

struct Node {
  std::string type;  // end, junction, centroid
  int vertex = -1;   // local vertex id
  std::vector<FootPosition> feet;
  std::vector<int> edges;
};

struct Edge {
  int from = -1, to = -1;     // node indices
  std::vector<int> polyline;  // local vertex ids from `from`'s vertex to `to`'s
};

struct Component {
  int slice = 0, id = 0;
  std::vector<int> prev, next;  // linked component ids (manifest)
  ComponentStatus status;
  bool usable = false;  // has a mid-structure
  SlicePly ply;
  std::vector<Loop> loops;       // loops[0] the outer boundary
  std::vector<int> curve_loop;   // the loop of each boundary curve of its region (curve 0, the outer one: loop 0)
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<GsmVertex> vertices;  // local; points in the unit frame
  int vertex_offset = 0;
  int edge_offset = 0;              // index of edges[0] among all edges of all components
  // A single node only by ε (its medial graph has edges): the structure simplified down to one edge instead, for the
  // near_circle_axis rule; a single edge: the structure contracted to its centroid, for the near_circle_point rule.
  std::optional<MidStructure> axis, point;
  double eroded = INFINITY;  // a single edge's eroded_length (ε's units), for the near_circle_run rule
  bool single() const { return usable && edges.empty(); }
};

// Tets around each vertex, to find the tet a slice triangle was cut from.
struct Stars {
  std::vector<int> offset, tets;
  explicit Stars(const mesh::TetMesh& m) : offset(m.points.size() + 1, 0), tets(4 * m.tets.size()) {
    for (const auto& t : m.tets)
      for (int v : t) ++offset[v + 1];
    for (std::size_t i = 0; i < m.points.size(); ++i) offset[i + 1] += offset[i];
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (int v : m.tets[t]) tets[fill[v]++] = static_cast<int>(t);
  }
};

// The tet a slice triangle lies in: the one containing every end of the tet edges its corners lie on.
int containing_tet(const SlicePly& ply, int triangle, const mesh::TetMesh& m, const Stars& stars) {
  std::vector<int> ends;
  for (int c : ply.triangles[triangle])
    for (int v : ply.tet_edge[c]) ends.push_back(v);
  for (int k = stars.offset[ends[0]]; k < stars.offset[ends[0] + 1]; ++k) {
    const auto& tet = m.tets[stars.tets[k]];
    if (std::all_of(ends.begin(), ends.end(), [&](int v) { return std::find(tet.begin(), tet.end(), v) != tet.end(); }))
      return stars.tets[k];
  }
  return stars.tets[stars.offset[ends[0]]];  // not a marching-tets triangle; the flow tracer recovers from a near tet
}

// The point of loop `loop`'s uv polyline closest to q: segment, parameter on it, distance.
struct UvClosest {
  std::size_t segment = 0;
  double t = 0, distance = INFINITY;
};
UvClosest closest_on_uv_loop(const Component& c, int loop, const Vec2& q) {
  const auto& L = c.loops[loop];
  const std::size_t n = L.vertices.size();
  UvClosest best;
  for (std::size_t k = 0; k < n; ++k) {
    const auto &a = c.ply.uv[L.vertices[k]], &b = c.ply.uv[L.vertices[(k + 1) % n]];
    const double t = segment_parameter(a, b, q);
    const double d = distance2({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}, q);
    if (d < best.distance) best = {k, t, d};
  }
  return best;
}

// uv point q on loop `loop`: the closest point of the loop's uv polyline.
FootPosition locate_on_loop(const Component& c, int loop, const Vec2& q, const mesh::TetMesh& m, const Stars& stars) {
  const auto& L = c.loops[loop];
  const std::size_t n = L.vertices.size();
  const UvClosest at = closest_on_uv_loop(c, loop, q);
  const std::size_t seg = at.segment;
  FootPosition f;
  f.loop = loop;
  f.arc = L.arc[seg] + at.t * (L.arc[seg + 1] - L.arc[seg]);
  f.point = lerp(c.ply.points[L.vertices[seg]], c.ply.points[L.vertices[(seg + 1) % n]], at.t);
  f.tet = containing_tet(c.ply, L.triangle[seg], m, stars);
  return f;
}

// Mean uv distance from a curve's points to each loop of c: the loop the curve was fitted to is the nearest.
int nearest_loop(const Component& c, const std::vector<Vec2>& curve_points) {
  int best_loop = 0;
  double best = INFINITY;
  for (std::size_t l = 0; l < c.loops.size(); ++l) {
    double sum = 0;
    for (const Vec2& q : curve_points) sum += closest_on_uv_loop(c, static_cast<int>(l), q).distance;
    if (sum < best) best = sum, best_loop = static_cast<int>(l);
  }
  return best_loop;
}

// Where on c's boundary the 3D point p is closest: (loop, arc length), and that distance.
struct LoopProjection {
  int loop = 0;
  double arc = 0, distance = INFINITY;
};
LoopProjection project_on_loops(const Component& c, const Point3& p) {
  LoopProjection best;
  for (std::size_t l = 0; l < c.loops.size(); ++l) {
    const auto& L = c.loops[l];
    const std::size_t n = L.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto &a = c.ply.points[L.vertices[k]], &b = c.ply.points[L.vertices[(k + 1) % n]];
      const double t = segment_parameter(a, b, p);
      const double d = distance(lerp(a, b, t), p);
      if (d < best.distance) best = {static_cast<int>(l), L.arc[k] + t * (L.arc[k + 1] - L.arc[k]), d};
    }
  }
  return best;
}

std::vector<std::array<double, 5>> resample(const std::vector<std::array<double, 5>>& s, int segments) {
  std::vector<double> arc(1, 0.0);
  for (std::size_t k = 1; k < s.size(); ++k) arc.push_back(arc.back() + std::hypot(s[k][0] - s[k - 1][0], s[k][1] - s[k - 1][1]));
  std::vector<std::array<double, 5>> out;
  std::size_t k = 0;
  for (int i = 0; i <= segments; ++i) {
    const double target = arc.back() * i / segments;
    while (k + 2 < arc.size() && arc[k + 1] < target) ++k;
    const double span = arc[k + 1] - arc[k], t = span > 0 ? std::clamp((target - arc[k]) / span, 0.0, 1.0) : 0.0;
    std::array<double, 5> p{};
    for (int a = 0; a < 5; ++a) p[a] = s[k][a] + t * (s[k + 1][a] - s[k][a]);
    out.push_back(p);
  }
  return out;
}

// The matching needs the medial graph the region has: connected, with one independent cycle per hole (a tree
// without holes), end points as leaves. The tracer's own completeness counts edges only.
bool region_graph(const MedialResult& r, std::size_t holes) {
  if (r.points.size() <= 1 && holes == 0) return true;
  if (r.points.empty() || r.edges.size() + 1 != r.points.size() + holes) return false;
  std::map<std::string, int> index, degree;
  for (const auto& p : r.points) index[p.id] = static_cast<int>(index.size());
  UnionFind parts(r.points.size());
  std::size_t cycles = 0;
  for (const auto& e : r.edges) {
    const auto a = index.find(e.from), b = index.find(e.to);
    if (a == index.end() || b == index.end()) return false;
    if (parts.find(a->second) == parts.find(b->second)) ++cycles;
    parts.join(a->second, b->second);
    ++degree[e.from];
    ++degree[e.to];
  }
  if (cycles != holes) return false;  // with the edge count: connected
  for (const auto& p : r.points)
    if (p.type == PointType::end && degree[p.id] != 1) return false;
  return true;
}

// One path's medial graph for a component.
struct Candidate {
  MedialResult result;
  GraphReport graph;
  bool tree = false, solved = false;  // tree: the graph the region has (region_graph), a tree without holes
  bool traced_tree() const { return graph.complete && tree; }
};

// The fast path's graph of a region.
Candidate solve_fast_candidate(const LoadedRegion& region) {
  Candidate k;
  k.solved = true;
  if (region.hole_count() == 0) {
    const FastCurve fast_curve = region.outer().fast_view();
    k.result = solve_fast(fast_curve);
    k.graph = add_medial_edges(fast_curve, k.result);
  } else {
    const FastRegion fast_region = region.fast_view();
    k.result = solve_fast(fast_region);
    k.graph = add_medial_edges(fast_region, k.result);
  }
  k.tree = region_graph(k.result, region.hole_count());
  return k;
}

}  // namespace

struct SolvesAhead::Solved {
  std::string text;  // the file's, when it was solved
  LoadedRegion region;
  std::optional<Candidate> fast;  // none when the fast solve refused the region (the sweep's own solve says why)
};

namespace {

// Edges of the exact boundary walk that tracing did not confirm have no samples: a straight segment between the two
// points' centres and radii instead (feet parameters interpolated between the points' first feet).
std::size_t straighten_unconfirmed_edges(MedialResult& r) {
  std::map<std::string, const TransitionPoint*> by_id;
  for (const auto& p : r.points) by_id[p.id] = &p;
  std::size_t straightened = 0;
  for (auto& e : r.edges) {
    if (!e.samples.empty()) continue;
    const TransitionPoint &a = *by_id.at(e.from), &b = *by_id.at(e.to);
    auto foot = [](const TransitionPoint& p, std::size_t k) { return p.feet.empty() ? 0.0 : p.feet[std::min(k, p.feet.size() - 1)].u; };
    for (int k = 0; k <= 8; ++k) {
      const double t = k / 8.0;
      e.samples.push_back({a.center[0] + t * (b.center[0] - a.center[0]), a.center[1] + t * (b.center[1] - a.center[1]),
                           a.radius + t * (b.radius - a.radius), foot(a, 0) + t * (foot(b, 0) - foot(a, 0)),
                           foot(a, 1) + t * (foot(b, 1) - foot(a, 1))});
    }
    ++straightened;
  }
  return straightened;
}

void place_midstructure(Component& c, const MidStructure& mid, const UvMap& map, const SliceEntry& slice,
                        const mesh::TetMesh& m, const Stars& stars, const mesh::Similarity& frame);

// Per-slice mid-structure (Sec. 5.4) on the fast path (or the exact one, --exact) with ε_i the regular spacing
// around the slice (SliceEntry::simplify_epsilon), mapped to 3D.
void build_component(Component& c, const ComponentEntry& entry, const SliceEntry& slice, const std::string& dir,
                     const mesh::TetMesh& m, const Stars& stars, const mesh::Similarity& frame,
                     const SweepOptions& options) {
  c.status.id = entry.id;
  c.status.epsilon = slice.simplify_epsilon;
  c.status.note = entry.note;
  if (entry.genus > 0) {
    c.status.status = "gap_genus";
    return;
  }
  if (entry.holes > 0 && !entry.region) {
    c.status.status = "gap_holes";
    return;
  }
  if (!entry.curve) {
    c.status.status = "no_curve";
    return;
  }
  const std::string ply_path = (fs::path(dir) / entry.mesh).string();
  c.ply = read_slice_ply(ply_path, m.points.size());
  if (c.ply.uv.empty()) throw InputError(ply_path + ": component has a curve but no u v (not flattened)");
  for (auto& p : c.ply.points) p = frame.to_frame(p);
  c.loops = boundary_loops(c.ply, ply_path);
  // A component with holes is solved as its region (outer curve and holes); the curve file is its outer curve.
  const std::string curve_path = (fs::path(dir) / (entry.region ? *entry.region : *entry.curve)).string();
  c.status.curve = curve_path;
  SolvesAhead::SolvedPtr ahead;
  if (options.solved_ahead && !options.exact) ahead = options.solved_ahead->take(curve_path);
  const LoadedRegion region = ahead ? std::move(ahead->region) : load_region_file(curve_path);
  const LoadedCurve& curve = region.outer();
  if (region.hole_count() + 1 != c.loops.size()) {
    c.status.status = "failed";
    c.status.note = curve_path + ": " + std::to_string(region.hole_count()) + " holes, but the slice mesh has " +
                    std::to_string(c.loops.size() - 1);
    return;
  }
  // Curve k was fitted to one boundary loop of the slice mesh: the nearest one, in uv.
  for (const LoadedCurve& k : region.curves) {
    const CurveEvaluator g(k.fast);
    std::vector<Vec2> points;
    for (int j = 0; j < 64; ++j) points.push_back(g.point(k.fast.knots.front() + g.period() * j / 64));
    c.curve_loop.push_back(nearest_loop(c, points));
  }
  if (std::set<int>(c.curve_loop.begin(), c.curve_loop.end()).size() != c.loops.size()) {
    c.status.status = "failed";
    c.status.note = curve_path + ": its curves do not lie on distinct boundary loops of the slice mesh";
    return;
  }
  const UvMap map(c.ply.uv, c.ply.points, c.ply.triangles);  // points in the frame: ×frame.scale to mesh units
  MidStructure mid;
  try {
    // The matching needs the graph the region has (a tree without holes). Preferred: the chosen path's traced
    // graph; then the other path's; then the exact boundary walk's graph with the edges tracing did not confirm
    // drawn straight (only centres and radii of edge samples are used downstream); failing all, the chosen path's
    // graph as it is.
    const bool exact_path = options.exact;
    Candidate fast, exact;
    if (ahead && ahead->fast) fast = std::move(*ahead->fast);
    auto solved = [&](Candidate& k, bool use_exact) -> Candidate& {
      if (k.solved) return k;
      if (!use_exact) return k = solve_fast_candidate(region);
      k.solved = true;
      if (!options.solve_exact) return k;  // no exact solver handed in: never a tree
      std::tie(k.result, k.graph) = options.solve_exact(region);
      k.tree = region_graph(k.result, region.hole_count());
      return k;
    };
    if (exact_path)
      for (const auto& p : solved(exact, true).result.points)
        if (p.status == Status::degenerate) c.status.degenerate.push_back({p.id, to_string(p.type), p.reason, p.center});
    Candidate& first = solved(exact_path ? exact : fast, exact_path);
    Candidate* chosen = &first;
    if (!first.traced_tree()) {
      Candidate& second = solved(exact_path ? fast : exact, !exact_path);
      const std::string why = first.graph.notes.empty() ? (first.tree ? "no note" : "not a tree") : first.graph.notes.front();
      if (second.traced_tree()) {
        chosen = &second;
        c.status.note = std::string(exact_path ? "exact" : "fast") + " path incomplete (" + why + "); " +
                        (exact_path ? "fast" : "exact") + " path used";
      } else if (exact.tree) {
        const std::size_t straight = straighten_unconfirmed_edges(exact.result);
        chosen = &exact;
        c.status.note = std::string(exact_path ? "exact" : "fast") + " path incomplete (" + why +
                        "); the exact boundary walk's tree used" +
                        (straight ? ", " + std::to_string(straight) + " edges unconfirmed by tracing drawn straight" : "");
      }
    }
    c.status.mode = chosen == &exact ? "exact" : "fast";
    MedialResult result = std::move(chosen->result);
    GraphReport graph = std::move(chosen->graph);
    if (result.points.size() > 1 && result.edges.empty()) {
      c.status.status = "failed";
      c.status.note = "no medial curves traced" + (graph.notes.empty() ? std::string() : ": " + graph.notes.front());
      return;
    }
    double radius = 0;
    for (const auto& p : result.points) radius = std::max(radius, p.radius);
    const Vec2 centroid = region.hole_count() == 0 ? region_centroid(curve.fast) : region_centroid(region.fast_view());
    // Every hole keeps its cycle (down to a loop): one contracted on one slice and kept on the next would cap the
    // tube it sweeps (elephant at --auto: chi -3 for -2).
    const LengthScale in_3d = [&](const Vec2& q) { return map.length_scale(q) * frame.scale; };
    mid = simplify_medial_graph(result, slice.simplify_epsilon, centroid, radius, options.leaf_measure, true, false, in_3d);
    if (mid.edges.empty() && !result.edges.empty() && region.hole_count() == 0)
      c.axis = simplify_medial_graph(result, slice.simplify_epsilon, centroid, radius, options.leaf_measure, true, true, in_3d);
    if (mid.edges.size() == 1 && mid.edges[0].from != mid.edges[0].to && region.hole_count() == 0) {
      c.point = simplify_medial_graph(result, INFINITY, centroid, radius, options.leaf_measure, true, false, in_3d);
      c.eroded = eroded_length(mid.edges[0], in_3d);
    }
  } catch (const InputError& e) {
    c.status.status = "failed";
    c.status.note = e.what();
    return;
  }
  place_midstructure(c, mid, map, slice, m, stars, frame);
}

// The mid-structure's nodes and edges on c, mapped to 3D by `map` (c's slice mesh): its vertices, node feet on the
// boundary loops, and edge polylines. Replaces whatever structure c had.
void place_midstructure(Component& c, const MidStructure& mid, const UvMap& map, const SliceEntry& slice,
                        const mesh::TetMesh& m, const Stars& stars, const mesh::Similarity& frame) {
  c.nodes.clear();
  c.edges.clear();
  c.vertices.clear();
  std::map<std::string, int> index;
  for (const auto& n : mid.nodes) {
    Node node;
    node.type = n.type;
    node.vertex = static_cast<int>(c.vertices.size());
    c.vertices.push_back({map(n.center), n.radius, slice.value, 0, slice.index});
    for (const auto& f : n.feet) node.feet.push_back(locate_on_loop(c, c.curve_loop.at(f.curve), f.point, m, stars));
    index[n.id] = static_cast<int>(c.nodes.size());
    c.nodes.push_back(std::move(node));
  }
  // Edge polylines at about half the slice spacing (at least 2 segments), so strips have near-square cells.
  const double spacing = slice.epsilon / frame.scale / 2;
  for (const auto& e : mid.edges) {
    Edge edge;
    edge.from = index.at(e.from);
    edge.to = index.at(e.to);
    double length3 = 0;
    const auto coarse = resample(e.samples, 16);
    std::vector<Point3> coarse3;
    for (const auto& s : coarse) coarse3.push_back(map({s[0], s[1]}));
    for (std::size_t k = 1; k < coarse3.size(); ++k) length3 += distance(coarse3[k - 1], coarse3[k]);
    const int segments = std::clamp(static_cast<int>(std::ceil(length3 / spacing)), 2, 256);
    const auto samples = resample(e.samples, segments);
    edge.polyline.push_back(c.nodes[edge.from].vertex);
    for (int k = 1; k < segments; ++k) {
      edge.polyline.push_back(static_cast<int>(c.vertices.size()));
      c.vertices.push_back({map({samples[k][0], samples[k][1]}), samples[k][2], slice.value,
                            static_cast<double>(k) / segments, slice.index});
    }
    edge.polyline.push_back(c.nodes[edge.to].vertex);
    c.nodes[edge.from].edges.push_back(static_cast<int>(c.edges.size()));
    c.nodes[edge.to].edges.push_back(static_cast<int>(c.edges.size()));
    c.edges.push_back(std::move(edge));
  }
  for (auto& n : c.nodes)
    if (!n.edges.empty() && c.edges[n.edges[0]].to == &n - c.nodes.data()) c.vertices[n.vertex].v = 1;
  c.usable = true;
  c.status.status = c.edges.empty() ? "curve" : "sheet";
  c.status.nodes = static_cast<int>(c.nodes.size());
  c.status.edges = static_cast<int>(c.edges.size());
}

struct NearCircleCounts {
  std::size_t axes = 0, points = 0, runs = 0;
};

// The near_circle_axis rule (ours): a slice's section passing through a near-circle (its long axis turning, kitten
// slice 7) has a medial axis shorter than ε for that one slice, and contracting it to a node would cut the sheet its
// neighbours' edge sweeps in two (sheet_to_curve, then curve_to_sheet). Where a component is a single node only by ε,
// linked one to one to a component on each neighbouring slice (no split, merge or other event) that has exactly one
// edge, it keeps its own medial axis simplified down to one edge instead. The near_circle_point rule is the reverse:
// one edge for one slice between single nodes (kitten slice 39 on the tail's near-circular tube, a sheet of 12 faces
// that also cut the tail's curve element in two) is contracted to the region's centroid. Decided on the structures
// as built, so two near-circles (or two edges) in a row stay as they are. Then the near_circle_run rule, on the
// structures those two left: a run of one-edge components linked one to one, each edge shorter than ε once eroded
// from both ends (eroded_length: a near-circle's axis between its two flattest spots), bounded by a single node on
// one side and by a single node or the end of its one-to-one links (a split, merge or the solid's end) on the other,
// is contracted to centroids. The tube the single nodes sweep then reaches the event: kitten-2500's tail was one
// edge for slices 10-14 after the handle's split (eroded 0.47-0.71 ε, lengths 2.8-3.4 ε) where kitten's, read the
// other way, is a single node up to the merge. The simplification contracts a near-circle whose raw medial edges are
// all shorter than ε, but prunes the corner branches of one with a longer raw edge (kitten-2500's there: 1.07-1.38 ε;
// kitten's: 0.53-0.89 ε) and keeps the joined spine by its length. Returns the three rules' counts.
NearCircleCounts smooth_near_circles(std::vector<Component>& comps, const Manifest& manifest, const mesh::TetMesh& m,
                                     const Stars& stars, const mesh::Similarity& frame) {
  std::map<std::pair<int, int>, std::size_t> by_id;  // (slice, component id) -> index
  for (std::size_t k = 0; k < comps.size(); ++k) by_id[{comps[k].slice, comps[k].id}] = k;
  std::set<std::array<int, 3>> in_event;  // (slice pair, slice, component id) of every manifest event
  for (const auto& e : manifest.events) {
    for (int id : e.below) in_event.insert({e.below_slice, e.below_slice, id});
    for (int id : e.above) in_event.insert({e.below_slice, e.below_slice + 1, id});
  }
  // The one component c is linked to on the slice `step` away, linked back to c alone with no event on the pair;
  // null when there is none.
  auto regular_neighbour = [&](const Component& c, int step) -> const Component* {
    const auto& links = step < 0 ? c.prev : c.next;
    if (links.size() != 1) return nullptr;
    const auto it = by_id.find({c.slice + step, links[0]});
    if (it == by_id.end()) return nullptr;
    const Component& n = comps[it->second];
    const auto& back = step < 0 ? n.next : n.prev;
    const int pair = std::min(c.slice, n.slice);
    const bool regular = back == std::vector<int>{c.id} && n.usable && !in_event.count({pair, c.slice, c.id}) &&
                         !in_event.count({pair, n.slice, n.id});
    return regular ? &n : nullptr;
  };
  auto one_edge_neighbour = [&](const Component& c, int step) {  // one edge, not a loop
    const Component* n = regular_neighbour(c, step);
    return n && n->edges.size() == 1 && n->edges[0].from != n->edges[0].to;
  };
  // The reverse: one edge for one slice between single nodes (kitten slice 39, on the tail's near-circular tube).
  auto single_neighbour = [&](const Component& c, int step) {
    const Component* n = regular_neighbour(c, step);
    return n && n->single();
  };
  std::vector<std::size_t> keep, drop;
  for (std::size_t k = 0; k < comps.size(); ++k) {
    if (comps[k].single() && comps[k].axis && comps[k].axis->edges.size() == 1 && one_edge_neighbour(comps[k], -1) &&
        one_edge_neighbour(comps[k], +1))
      keep.push_back(k);
    if (comps[k].point && single_neighbour(comps[k], -1) && single_neighbour(comps[k], +1)) drop.push_back(k);
  }
  // Decided on every component first, then applied: a component's structure in place of the one built, noted why.
  auto replace = [&](std::size_t k, const MidStructure& structure, const std::string& why) {
    Component& c = comps[k];
    place_midstructure(c, structure, UvMap(c.ply.uv, c.ply.points, c.ply.triangles), manifest.slices[c.slice], m, stars,
                       frame);
    c.status.note = c.status.note.empty() ? why : c.status.note + "; " + why;
  };
  for (std::size_t k : keep)
    replace(k, *comps[k].axis, "near_circle_axis: a single node at this epsilon between one-edge slices; its axis kept");
  for (std::size_t k : drop)
    replace(k, *comps[k].point, "near_circle_point: one edge between single-node slices; contracted to its centroid");
  auto eroded_away = [](const Component& c) { return c.point && c.edges.size() == 1 && c.eroded < c.status.epsilon; };
  auto chain_ends = [&](const Component& c, int step) {  // no link that way, or the pair's link is a manifest event
    const auto& links = step < 0 ? c.prev : c.next;
    return links.empty() || in_event.count({step < 0 ? c.slice - 1 : c.slice, c.slice, c.id}) > 0;
  };
  std::vector<std::size_t> runs;
  for (std::size_t k = 0; k < comps.size(); ++k) {
    const Component* before = regular_neighbour(comps[k], -1);
    if (!eroded_away(comps[k]) || (before && eroded_away(*before))) continue;  // not where a run starts
    std::vector<std::size_t> run{k};
    for (const Component* n; (n = regular_neighbour(comps[run.back()], +1)) && eroded_away(*n);)
      run.push_back(static_cast<std::size_t>(n - comps.data()));
    const Component &first = comps[run.front()], &last = comps[run.back()];
    const bool single_below = single_neighbour(first, -1), single_above = single_neighbour(last, +1);
    if ((single_below || single_above) && (single_below || chain_ends(first, -1)) &&
        (single_above || chain_ends(last, +1)))
      runs.insert(runs.end(), run.begin(), run.end());
  }
  for (std::size_t k : runs)
    replace(k, *comps[k].point, "near_circle_run: one edge eroded below epsilon from both ends, in a run next to a "
                                "single node; contracted to its centroid");
  return {keep.size(), drop.size(), runs.size()};
}

// One side of a strip: a node (a single vertex) or a run of an edge's polyline from sample i0 to i1 (i0 > i1 runs
// backwards).
struct Piece {
  int comp = -1, edge = -1, node = -1, i0 = 0, i1 = 0;
};

struct Strip {
  Piece below, above;
  bool own_sheet = false;  // a cell fill (cluster or bifurcation): a sheet of its own, so no sheet gets a third face on an edge
  // A loop edge matched to a loop edge is zipped in two halves cut where each loop's node lies across the other (a
  // zipper started at two far apart points of two closed loops goes round one of them first: a pinched annulus):
  // 1 and 2 for the halves, which together match the whole loops one to one.
  int loop_half = 0;
};

// Matching of the mid-structures of one band component between slices i and i + 1 (Sec. 6.2, 6.3): A the
// components on slice i, B those on slice i + 1, every foot of A carried to B's boundary loops.
class BandMatcher {
 public:
  // A foot's place on the boundary of a component of slice i + 1: the component, its loop, the arc length there.
  struct Position {
    int comp = -1, loop = 0;
    double arc = 0;
  };

  // `pinches`: where the boundary pinched to make or close a hole in this band (the saddles of gsm slices' hole
  // events), in the unit frame.
  BandMatcher(std::vector<Component>& comps, std::vector<int> A, std::vector<int> B, std::vector<Point3> pinches)
      : comps_(comps), A_(std::move(A)), B_(std::move(B)), pinches_(std::move(pinches)) {}

  // Carries A's feet along the flow to slice i + 1 and locates them on B's loops; counts feet and stalled lines.
  void carry(const mesh::FlowTracer& tracer, double target, double max_length, std::size_t& carried, std::size_t& stalled) {
    for (int a : A_) {
      if (!comps_[a].usable) continue;
      auto& per_node = carried_[a];
      per_node.resize(comps_[a].nodes.size());
      for (std::size_t n = 0; n < comps_[a].nodes.size(); ++n)
        for (const auto& f : comps_[a].nodes[n].feet) {
          const mesh::FlowLine line = tracer.trace(f.tet, f.point, target, max_length);
          ++carried;
          if (line.stalled || line.end_value < target) ++stalled;
          double best = INFINITY;
          Position at;
          for (int b : B_) {
            if (!comps_[b].usable) continue;
            const LoopProjection q = project_on_loops(comps_[b], line.end);
            if (q.distance < best) best = q.distance, at = {b, q.loop, q.arc};
          }
          if (at.comp >= 0) per_node[n].push_back(at);
        }
    }
  }

  void match(std::vector<Strip>& strips, std::vector<std::array<int, 2>>& segments, std::vector<Transition>& transitions,
             std::vector<Unresolved>& unresolved, int slice) {
    index_nodes();
    match_ends();
    match_leftover_leaves();
    match_junctions();
    match_bare_cycles();
    match_cycle_junctions();
    match_clusters(transitions, slice);
    match_edges(strips);
    fill_clusters(strips);
    match_leaf_changes(strips, transitions, slice);
    match_cycle_leaf_changes(strips, transitions, slice);
    match_bifurcation_edges(strips);
    match_opened_cycles(strips, transitions, slice);
    match_merging_branches(strips);
    fan_bridges(strips);
    if (cap_new_cycles(strips)) match_edges(strips);  // edges between the cap's apex and matched nodes
    open_bare_cycles(strips);
    single_nodes(strips, segments, transitions, slice);
    join_orphans(segments, transitions, slice);
    report_unmatched(unresolved, slice);
  }

 private:
  struct Ref {
    int comp, node;
  };

  const Node& node(const Ref& r) const { return comps_[r.comp].nodes[r.node]; }
  bool is_leaf(const Ref& r) const { return node(r).edges.size() == 1; }

  void index_nodes() {
    for (int side = 0; side < 2; ++side)
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        for (std::size_t n = 0; n < comps_[c].nodes.size(); ++n) {
          id_[side][{c, static_cast<int>(n)}] = static_cast<int>(refs_[side].size());
          refs_[side].push_back({c, static_cast<int>(n)});
        }
      }
    related_[0].assign(refs_[0].size(), {});
    related_[1].assign(refs_[1].size(), {});
    home_.assign(refs_[0].size(), -1);
    for (std::size_t i = 0; i < refs_[0].size(); ++i) {
      std::map<int, int> votes;
      for (const Position& p : carried(static_cast<int>(i))) ++votes[p.comp];
      int best = 0;
      for (const auto& [b, count] : votes)
        if (count > best) best = count, home_[i] = b;
    }
  }

  // Positions (component, loop, arc) of a node's feet on B's loops: carried for A, its own for B.
  std::vector<Position> positions(int side, int i) const {
    if (side == 0) return carried(i);
    std::vector<Position> out;
    for (const auto& f : node(refs_[1][i]).feet) out.push_back({refs_[1][i].comp, f.loop, f.arc});
    return out;
  }
  std::vector<Position> carried(int i) const {
    const auto it = carried_.find(refs_[0][i].comp);
    if (it == carried_.end()) return {};
    return it->second[refs_[0][i].node];
  }
  // Shorter arc between two positions on one loop; infinite across loops.
  double gap(const Position& x, const Position& y) const {
    if (x.comp != y.comp || x.loop != y.loop) return INFINITY;
    const double L = comps_[x.comp].loops[x.loop].length(), d = std::fabs(x.arc - y.arc);
    return std::min(d, L - d);
  }
  double node_gap(int a, int b) const {
    double best = INFINITY;
    for (const auto& x : positions(0, a))
      for (const auto& y : positions(1, b)) best = std::min(best, gap(x, y));
    return best;
  }
  int comp_of(int side, int i) const { return side == 0 ? home_[i] : refs_[1][i].comp; }
  void relate(int a, int b) {
    if (std::find(related_[0][a].begin(), related_[0][a].end(), b) == related_[0][a].end()) {
      related_[0][a].push_back(b);
      related_[1][b].push_back(a);
    }
  }
  bool related(int a, int b) const {
    return std::find(related_[0][a].begin(), related_[0][a].end(), b) != related_[0][a].end();
  }

  // 1. End points whose feet are each other's closest along the loop.
  void match_ends() {
    auto closest = [&](int side, int i) {
      int best = -1;
      double d = INFINITY;
      for (std::size_t j = 0; j < refs_[1 - side].size(); ++j) {
        if (!is_leaf(refs_[1 - side][j])) continue;
        const double g = side == 0 ? node_gap(i, static_cast<int>(j)) : node_gap(static_cast<int>(j), i);
        if (g < d) d = g, best = static_cast<int>(j);
      }
      return best;
    };
    for (std::size_t a = 0; a < refs_[0].size(); ++a) {
      if (!is_leaf(refs_[0][a])) continue;
      const int b = closest(0, static_cast<int>(a));
      if (b >= 0 && closest(1, b) == static_cast<int>(a)) relate(static_cast<int>(a), b);
    }
  }

  // 1b. (ours) Where both sides have as many leaves, a leaf of each left alone in the same gap between matched leaves
  // along a loop is one leaf that moved too far for the closest-feet rule: the ends of a near-round slice's
  // structure wander along its boundary as the slice's long axis turns. The order of the leaves along the boundary
  // is what a sweep without a leaf change keeps, so they are matched.
  void match_leftover_leaves() {
    std::size_t leaves[2] = {0, 0};
    for (int side = 0; side < 2; ++side)
      for (const Ref& r : refs_[side]) leaves[side] += is_leaf(r);
    if (leaves[0] != leaves[1]) return;
    // The position of node i on its component's loop (its first foot there), or none.
    auto where = [&](int side, int i) -> std::optional<Position> {
      for (const auto& p : positions(side, i))
        if (p.comp == comp_of(side, i)) return p;
      return std::nullopt;
    };
    using LoopKey = std::pair<int, int>;  // (component, loop)
    std::map<LoopKey, std::vector<double>> matched;  // per loop, the positions of B's matched leaves
    for (std::size_t b = 0; b < refs_[1].size(); ++b)
      if (is_leaf(refs_[1][b]) && !related_[1][b].empty())
        if (const auto p = where(1, static_cast<int>(b))) matched[{p->comp, p->loop}].push_back(p->arc);
    for (auto& [loop, arcs] : matched) std::sort(arcs.begin(), arcs.end());
    // Gap of a position: the index of the matched leaf before it along its loop (cyclically), -1 on a loop without.
    auto gap_of = [&](const Position& p) {
      const LoopKey key{p.comp, p.loop};
      const auto it = matched.find(key);
      if (it == matched.end()) return std::make_pair(key, -1);
      const auto& arcs = it->second;
      const long k = std::upper_bound(arcs.begin(), arcs.end(), p.arc) - arcs.begin();
      return std::make_pair(key, static_cast<int>((k + static_cast<long>(arcs.size()) - 1) % arcs.size()));
    };
    std::map<std::pair<LoopKey, int>, std::array<std::vector<int>, 2>> alone;
    for (int side = 0; side < 2; ++side)
      for (std::size_t i = 0; i < refs_[side].size(); ++i)
        if (is_leaf(refs_[side][i]) && related_[side][i].empty())
          if (const auto p = where(side, static_cast<int>(i))) alone[gap_of(*p)][side].push_back(static_cast<int>(i));
    for (const auto& [gap, sides] : alone)
      if (sides[0].size() == 1 && sides[1].size() == 1) relate(sides[0][0], sides[1][0]);
  }

  // A split cuts an edge at the neck and leaves a leaf on each new component, facing each other; a merge, read
  // downwards, does the same. Such a cut leaf is taken as the closest pair of nodes of two components of one side
  // linked to one component of the other, both leaves and neither matched. In a junction's branches it stands for the
  // matched leaves of the component it faces (couplingdown 28->29: the junction above has its two old leaves and the
  // cut; the junction below reaches the other component's leaves through the edge the split cut).
  void find_cut_leaves() {
    for (int side = 0; side < 2; ++side) {
      const std::vector<int>& here = side ? B_ : A_;
      const std::vector<int>& there = side ? A_ : B_;
      for (std::size_t x = 0; x < here.size(); ++x)
        for (std::size_t y = x + 1; y < here.size(); ++y) {
          const int c = here[x], o = here[y];
          if (!comps_[c].usable || comps_[c].single() || !comps_[o].usable || comps_[o].single()) continue;
          const bool siblings = std::any_of(there.begin(), there.end(), [&](int t) {
            return side ? linked(t, c) && linked(t, o) : linked(c, t) && linked(o, t);
          });
          if (!siblings) continue;
          double best = INFINITY;
          std::pair<int, int> pair{-1, -1};
          for (std::size_t n = 0; n < comps_[c].nodes.size(); ++n)
            for (std::size_t m = 0; m < comps_[o].nodes.size(); ++m) {
              const double d = distance(comps_[c].vertices[comps_[c].nodes[n].vertex].point,
                                        comps_[o].vertices[comps_[o].nodes[m].vertex].point);
              if (d < best) best = d, pair = {id_[side].at({c, static_cast<int>(n)}), id_[side].at({o, static_cast<int>(m)})};
            }
          const auto cut = [&](int i) { return is_leaf(refs_[side][i]) && related_[side][i].empty(); };
          if (pair.first >= 0 && cut(pair.first) && cut(pair.second)) {
            cut_faces_[side][pair.first] = o;
            cut_faces_[side][pair.second] = c;
          }
        }
    }
  }

  // Leaf `id` of `side` as B ids: a B leaf itself when it is matched, an A leaf its partners.
  void insert_as_b_ids(int side, int id, std::set<int>& out) const {
    if (side == 1) {
      if (!related_[1][id].empty()) out.insert(id);
    } else {
      out.insert(related_[0][id].begin(), related_[0][id].end());
    }
  }

  // The matched leaves (as B ids) of component c of `side`.
  std::set<int> matched_leaves(int side, int c) const {
    std::set<int> out;
    for (std::size_t n = 0; n < comps_[c].nodes.size(); ++n)
      if (comps_[c].nodes[n].edges.size() == 1) insert_as_b_ids(side, id_[side].at({c, static_cast<int>(n)}), out);
    return out;
  }

  // Leaves (as B ids) reachable through each edge of node i of `side`; A leaves count through their matches, cut
  // leaves for the component they face.
  std::vector<std::set<int>> branches(int side, int i) const {
    const Ref r = refs_[side][i];
    const Component& c = comps_[r.comp];
    std::vector<std::set<int>> out;
    for (int e : c.nodes[r.node].edges) {
      std::set<int> leaves;
      // Visited set as well as the parent: a traced medial graph is not always a tree (GraphReport::complete).
      std::set<int> visited{r.node};
      std::vector<std::pair<int, int>> stack{{c.edges[e].from == r.node ? c.edges[e].to : c.edges[e].from, r.node}};
      while (!stack.empty()) {
        const auto [n, parent] = stack.back();
        stack.pop_back();
        if (!visited.insert(n).second) continue;
        if (c.nodes[n].edges.size() == 1) {
          const int id = id_[side].at({r.comp, n});
          if (const auto cut = cut_faces_[side].find(id); cut != cut_faces_[side].end()) {
            const std::set<int> faced = matched_leaves(side, cut->second);
            leaves.insert(faced.begin(), faced.end());
          } else {
            insert_as_b_ids(side, id, leaves);
          }
        }
        for (int f : c.nodes[n].edges) {
          const int m = c.edges[f].from == n ? c.edges[f].to : c.edges[f].from;
          if (m != parent) stack.push_back({m, n});
        }
      }
      out.push_back(std::move(leaves));
    }
    return out;
  }

  // 2. Junctions: feet pairwise adjacent along the loop, else the same partition of the matched leaves into
  // branches (at least three non-empty ones, which singles out one junction of a tree).
  void match_junctions() {
    find_cut_leaves();
    std::vector<std::pair<int, int>> feet[2];  // (node, foot) of junction feet per side
    std::vector<std::vector<Position>> pos[2];
    for (int side = 0; side < 2; ++side)
      for (std::size_t i = 0; i < refs_[side].size(); ++i) pos[side].push_back(positions(side, static_cast<int>(i)));
    auto nearest_owner = [&](int side, const Position& x) {
      int owner = -1;
      double d = INFINITY;
      for (std::size_t j = 0; j < refs_[side].size(); ++j) {
        if (is_leaf(refs_[side][j])) continue;
        for (const auto& y : pos[side][j])
          if (gap(x, y) < d) d = gap(x, y), owner = static_cast<int>(j);
      }
      return owner;
    };
    std::vector<bool> done_a(refs_[0].size()), done_b(refs_[1].size());
    for (std::size_t a = 0; a < refs_[0].size(); ++a) {
      if (is_leaf(refs_[0][a]) || pos[0][a].empty()) continue;
      int q = -1;
      bool same = true;
      for (const auto& x : pos[0][a]) {
        const int o = nearest_owner(1, x);
        if (q < 0) q = o;
        same = same && o == q && o >= 0;
      }
      if (!same || q < 0 || pos[1][q].size() != pos[0][a].size()) continue;
      for (const auto& y : pos[1][q]) same = same && nearest_owner(0, y) == static_cast<int>(a);
      if (same && !done_b[q]) relate(static_cast<int>(a), q), done_a[a] = true, done_b[q] = true;
    }
    for (std::size_t a = 0; a < refs_[0].size(); ++a) {
      if (done_a[a] || is_leaf(refs_[0][a])) continue;
      const auto pa = branches(0, static_cast<int>(a));
      for (std::size_t b = 0; b < refs_[1].size(); ++b) {
        if (done_b[b] || is_leaf(refs_[1][b]) || refs_[1][b].comp != home_[a]) continue;
        const auto pb = branches(1, static_cast<int>(b));
        std::set<int> in_a, in_b, common;
        for (const auto& s : pa) in_a.insert(s.begin(), s.end());
        for (const auto& s : pb) in_b.insert(s.begin(), s.end());
        std::set_intersection(in_a.begin(), in_a.end(), in_b.begin(), in_b.end(), std::inserter(common, common.end()));
        const auto ra = restricted_partition(pa, common), rb = restricted_partition(pb, common);
        if (ra.size() >= 3 && ra == rb) {
          relate(static_cast<int>(a), static_cast<int>(b));
          done_a[a] = done_b[b] = true;
          break;
        }
      }
    }
  }

  // 2b. (ours) A node whose every edge is a loop is a bare cycle, the structure of an annulus-like region with no
  // branch: no leaf or junction foot pins it, so the one of an A component and the one of the B component its feet
  // went to are matched, when each component has exactly one.
  void match_bare_cycles() {
    auto bare = [&](int side) {
      std::map<int, std::vector<int>> per_comp;
      for (std::size_t i = 0; i < refs_[side].size(); ++i) {
        const Ref r = refs_[side][i];
        const Component& c = comps_[r.comp];
        const auto& edges = c.nodes[r.node].edges;
        if (!edges.empty() && std::all_of(edges.begin(), edges.end(), [&](int e) { return c.edges[e].from == c.edges[e].to; }))
          per_comp[r.comp].push_back(static_cast<int>(i));
      }
      return per_comp;
    };
    const auto a_bare = bare(0), b_bare = bare(1);
    for (const auto& [comp, nodes] : a_bare) {
      if (nodes.size() != 1 || !related_[0][nodes[0]].empty()) continue;
      const auto it = b_bare.find(home_[nodes[0]]);
      if (it != b_bare.end() && it->second.size() == 1 && related_[1][it->second[0]].empty()) relate(nodes[0], it->second[0]);
    }
  }

  // 2c. (ours) Junctions on a hole's cycle left unmatched: feet on the hole's loop rarely pair up one to one (the
  // cycle gains and loses branches as the hole changes shape), and the branch partitions of a graph with a cycle do
  // not single a junction out. The cycle is the hole's on both sides, so its junctions are matched by mutual 3D
  // nearness, between A and B components whose structures have as many cycles; Type 1 then splits the cycle's edges
  // at the junctions left over.
  void match_cycle_junctions() {
    auto on_a_cycle = [&](int side, int i) {
      const Ref r = refs_[side][i];
      const auto& edges = comps_[r.comp].nodes[r.node].edges;
      return !is_leaf(r) && std::any_of(edges.begin(), edges.end(), [&](int e) { return on_cycle(r.comp, e); });
    };
    std::vector<int> free[2];
    for (int side = 0; side < 2; ++side)
      for (std::size_t i = 0; i < refs_[side].size(); ++i)
        if (related_[side][i].empty() && on_a_cycle(side, static_cast<int>(i))) free[side].push_back(static_cast<int>(i));
    // First by the matched leaves beyond their branches off the cycle (as B ids): a junction where a matched leaf
    // joins the cycle is that leaf's junction on the other side too, however near a new junction lies to it.
    std::vector<std::set<int>> beyond[2];
    for (int side = 0; side < 2; ++side)
      for (int i : free[side]) beyond[side].push_back(leaves_off_cycle(side, i));
    auto sole_partner = [&](int side, std::size_t k) {
      int found = -1;
      for (std::size_t l = 0; l < free[1 - side].size(); ++l) {
        const int i = free[side][k], j = free[1 - side][l];
        const int a = side == 0 ? i : j, b = side == 0 ? j : i;
        if (refs_[1][b].comp != home_[a] || cycles(refs_[0][a].comp) != cycles(refs_[1][b].comp)) continue;
        if (beyond[1 - side][l] != beyond[side][k]) continue;
        if (found >= 0) return -1;
        found = static_cast<int>(l);
      }
      return found;
    };
    for (std::size_t k = 0; k < free[0].size(); ++k) {
      if (beyond[0][k].empty()) continue;
      const int l = sole_partner(0, k);
      if (l >= 0 && sole_partner(1, static_cast<std::size_t>(l)) == static_cast<int>(k)) relate(free[0][k], free[1][l]);
    }
    for (int side = 0; side < 2; ++side)
      free[side].erase(std::remove_if(free[side].begin(), free[side].end(), [&](int i) { return !related_[side][i].empty(); }),
                       free[side].end());
    auto nearest = [&](int side, int i) {
      int best = -1;
      double d = INFINITY;
      for (int j : free[1 - side]) {
        const int a = side == 0 ? i : j, b = side == 0 ? j : i;
        if (refs_[1][b].comp != home_[a] || cycles(refs_[0][a].comp) != cycles(refs_[1][b].comp)) continue;
        const double g = distance(node_point(side, i), node_point(1 - side, j));
        if (g < d) d = g, best = j;
      }
      return best;
    };
    for (int a : free[0]) {
      const int b = nearest(0, a);
      if (b >= 0 && nearest(1, b) == a) relate(a, b);
    }
  }

  // The matched leaves reached from node i without crossing a cycle edge, as B ids.
  std::set<int> leaves_off_cycle(int side, int i) const {
    std::set<int> out;
    std::set<int> seen{i};
    std::vector<int> stack{i};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      const Ref r = refs_[side][n];
      if (n != i && is_leaf(r)) insert_as_b_ids(side, n, out);
      for (int e : comps_[r.comp].nodes[r.node].edges) {
        if (on_cycle(r.comp, e)) continue;
        const Edge& E = comps_[r.comp].edges[e];
        const int m = id_[side].at({r.comp, E.from == r.node ? E.to : E.from});
        if (seen.insert(m).second) stack.push_back(m);
      }
    }
    return out;
  }

  std::vector<int> neighbours(int side, int i) const {
    const Ref r = refs_[side][i];
    const Component& c = comps_[r.comp];
    std::vector<int> out;
    for (int e : c.nodes[r.node].edges)
      out.push_back(id_[side].at({r.comp, c.edges[e].from == r.node ? c.edges[e].to : c.edges[e].from}));
    return out;
  }
  // Edge of `side` between nodes i and j, as (component, edge), or (-1, -1).
  std::pair<int, int> edge_between(int side, int i, int j) const {
    const Ref r = refs_[side][i], s = refs_[side][j];
    if (r.comp != s.comp) return {-1, -1};
    for (int e : comps_[r.comp].nodes[r.node].edges) {
      const Edge& E = comps_[r.comp].edges[e];
      if ((E.from == r.node && E.to == s.node) || (E.to == r.node && E.from == s.node)) return {r.comp, e};
    }
    return {-1, -1};
  }

  // Matched leaves (as B ids) beyond each edge leaving a connected set of nodes of `side`.
  std::vector<std::set<int>> cluster_branches(int side, const std::vector<int>& cluster) const {
    std::set<int> inside(cluster.begin(), cluster.end());
    std::vector<std::set<int>> out;
    for (int i : cluster)
      for (int n : neighbours(side, i)) {
        if (inside.count(n)) continue;
        std::set<int> leaves;
        std::set<int> visited = inside;
        std::vector<std::pair<int, int>> stack{{n, i}};
        while (!stack.empty()) {
          const auto [m, parent] = stack.back();
          stack.pop_back();
          if (!visited.insert(m).second) continue;
          if (is_leaf(refs_[side][m])) {
            if (side == 1) {
              if (!related_[1][m].empty()) leaves.insert(m);
            } else {
              leaves.insert(related_[0][m].begin(), related_[0][m].end());
            }
          }
          for (int k : neighbours(side, m))
            if (k != parent) stack.push_back({k, m});
        }
        out.push_back(std::move(leaves));
      }
    return out;
  }

  // Junctions left unmatched form clusters (connected sets of unmatched junctions). A cluster of A and one of B that
  // split the matched leaves the same way are one configuration whose inner edges shrank to a point and regrew:
  // every pair of their junctions is matched and the inner edges end and start sheets. Two and two joined by one
  // edge is the paper's Type 2 flip; k to one (or one to k) is a contraction that ε simplified on one slice only
  // (ε_i varies from slice to slice).
  void match_clusters(std::vector<Transition>& transitions, int slice) {
    std::vector<std::vector<int>> clusters[2];
    for (int side = 0; side < 2; ++side) {
      std::vector<bool> seen(refs_[side].size());
      for (std::size_t i = 0; i < refs_[side].size(); ++i) {
        if (seen[i] || is_leaf(refs_[side][i]) || !related_[side][i].empty()) continue;
        std::vector<int> cluster, stack{static_cast<int>(i)};
        seen[i] = true;
        while (!stack.empty()) {
          const int m = stack.back();
          stack.pop_back();
          cluster.push_back(m);
          for (int n : neighbours(side, m))
            if (!seen[n] && !is_leaf(refs_[side][n]) && related_[side][n].empty()) seen[n] = true, stack.push_back(n);
        }
        clusters[side].push_back(std::move(cluster));
      }
    }
    // A B cluster can take one A cluster per A component: at a merge both components' junctions meet in it.
    std::vector<std::set<int>> used_b(clusters[1].size());
    for (const auto& ca : clusters[0]) {
      const auto pa = cluster_branches(0, ca);
      std::set<int> in_a;
      for (const auto& s : pa) in_a.insert(s.begin(), s.end());
      for (std::size_t k = 0; k < clusters[1].size(); ++k) {
        const auto& cb = clusters[1][k];
        if (used_b[k].count(refs_[0][ca[0]].comp) || refs_[1][cb[0]].comp != home_[ca[0]]) continue;
        const auto pb = cluster_branches(1, cb);
        std::set<int> in_b, common;
        for (const auto& s : pb) in_b.insert(s.begin(), s.end());
        std::set_intersection(in_a.begin(), in_a.end(), in_b.begin(), in_b.end(), std::inserter(common, common.end()));
        const auto ra = restricted_partition(pa, common), rb = restricted_partition(pb, common);
        if (ra.size() < 3 || ra != rb) continue;
        const bool first_for_b = used_b[k].empty();
        used_b[k].insert(refs_[0][ca[0]].comp);
        for (int j : ca)
          for (int q : cb) relate(j, q);
        for (int side = 0; side < 2; ++side) {
          const auto& c = side ? cb : ca;
          for (int x : c)
            for (int y : c)
              if (x < y && edge_between(side, x, y).first >= 0) excluded_[side].insert(edge_between(side, x, y));
        }
        cluster_pairs_.push_back({ca, cb, first_for_b});
        const bool flip = ca.size() == 2 && cb.size() == 2;
        transitions.push_back({flip ? "flip" : "junction_contraction", slice, {comps_[refs_[0][ca[0]].comp].id},
                               {comps_[refs_[1][cb[0]].comp].id},
                               std::to_string(ca.size()) + " junctions below, " + std::to_string(cb.size()) + " above"});
        break;
      }
    }
  }

  Piece full(int comp, int edge, int start_node) const {
    const Edge& E = comps_[comp].edges[edge];
    const int last = static_cast<int>(E.polyline.size()) - 1;
    return E.from == start_node ? Piece{comp, edge, -1, 0, last} : Piece{comp, edge, -1, last, 0};
  }
  // Polyline index of edge (comp, edge) nearest to the 3D point p (interior samples only, so both parts keep a segment).
  int nearest_sample(int comp, int edge, const Point3& p) const {
    const auto& poly = comps_[comp].edges[edge].polyline;
    int best = 1;
    double d = INFINITY;
    for (int k = 1; k + 1 < static_cast<int>(poly.size()); ++k) {
      const double g = distance(comps_[comp].vertices[poly[k]].point, p);
      if (g < d) d = g, best = k;
    }
    return best;
  }
  const Point3& node_point(int side, int i) const {
    const Ref r = refs_[side][i];
    return comps_[r.comp].vertices[comps_[r.comp].nodes[r.node].vertex].point;
  }
  // Whether a piece would cover samples of its edge that another strip on that side already covers: partial
  // matches (bifurcations, Type 1) must not stack two strips on one stretch of an edge.
  bool overlaps(int side, const Piece& p) const {
    if (p.edge < 0) return false;
    const auto it = covered_[side].find({p.comp, p.edge});
    if (it == covered_[side].end()) return false;
    const int lo = std::min(p.i0, p.i1), hi = std::max(p.i0, p.i1);
    for (const auto& [a, b] : it->second)
      if (std::min(hi, b) > std::max(lo, a)) return true;
    return false;
  }
  bool add_strip(std::vector<Strip>& strips, const Piece& a, const Piece& b, bool own_sheet = false) {
    if (overlaps(0, a) || overlaps(1, b)) return false;
    strips.push_back({a, b, own_sheet});
    cover(0, a);
    cover(1, b);
    return true;
  }
  // Piece p of `side` has a strip: its edge is used, its samples covered.
  void cover(int side, const Piece& p) {
    used_[side].insert({p.comp, p.edge});
    if (p.edge >= 0) covered_[side][{p.comp, p.edge}].push_back({std::min(p.i0, p.i1), std::max(p.i0, p.i1)});
  }

  // A's loop `own` (run from its node) against B's loop `other`: two strips, cut at the sample of each loop nearest the
  // other loop's node, B's loop walked the way (of the two) whose halves lie nearer to A's.
  bool add_loop_strips(std::vector<Strip>& strips, const Piece& own, const Piece& other) {
    const auto& P = comps_[own.comp].edges[own.edge].polyline;
    const auto& Q = comps_[other.comp].edges[other.edge].polyline;
    const int n = static_cast<int>(P.size()) - 1, m = static_cast<int>(Q.size()) - 1;
    if (n < 2 || m < 2) return add_strip(strips, own, other);
    if (overlaps(0, own) || overlaps(1, other)) return false;
    auto point = [&](const Piece& p, int k) -> const Point3& { return comps_[p.comp].vertices[comps_[p.comp].edges[p.edge].polyline[k]].point; };
    struct Halves {
      Piece own_first, own_second, other_first, other_second;
      bool aligned = false;  // the nodes lie across each other: one strip, node to node
      double cost = INFINITY;
    };
    auto halves = [&](bool forward) {
      auto q_at = [&](int t) { return forward ? t : m - t; };  // polyline index of step t along B's loop
      int kq = 0, hp = 0;
      for (int t = 1; t <= m; ++t)
        if (distance(point(other, q_at(t)), point(own, 0)) < distance(point(other, q_at(kq)), point(own, 0))) kq = t;
      for (int i = 1; i <= n; ++i)
        if (distance(point(own, i), point(other, q_at(0))) < distance(point(own, hp), point(other, q_at(0)))) hp = i;
      Halves h{{own.comp, own.edge, -1, 0, hp}, {own.comp, own.edge, -1, hp, n},
               {other.comp, other.edge, -1, q_at(kq), q_at(m)}, {other.comp, other.edge, -1, q_at(0), q_at(kq)}};
      h.aligned = kq == 0 || kq == m || hp == 0 || hp == n;
      if (h.aligned) h.other_first = {other.comp, other.edge, -1, q_at(0), q_at(m)};
      h.cost = h.aligned ? piece_distance(own, h.other_first)
                         : piece_distance(h.own_first, h.other_first) + piece_distance(h.own_second, h.other_second);
      return h;
    };
    const Halves a = halves(true), b = halves(false);
    const Halves& h = a.cost <= b.cost ? a : b;
    if (h.aligned) return add_strip(strips, own, h.other_first);
    add_strip(strips, h.own_first, h.other_first);
    strips.back().loop_half = 1;
    add_strip(strips, h.own_second, h.other_second);
    strips.back().loop_half = 2;
    return true;
  }

  // The inner edges of matched clusters shrink to (or grow from) a point: a fan from each to the first junction of
  // the other cluster closes the cells the junction curves of the cluster bound.
  void fill_clusters(std::vector<Strip>& strips) {
    for (const auto& [ca, cb, above_fans] : cluster_pairs_)
      for (int side = 0; side < 1 + above_fans; ++side) {
        const auto& own = side ? cb : ca;
        const Ref apex = refs_[1 - side][(side ? ca : cb)[0]];
        for (int x : own)
          for (int y : own) {
            if (x >= y) continue;
            const auto [c, e] = edge_between(side, x, y);
            if (c < 0) continue;
            const Piece point{apex.comp, -1, apex.node, 0, 0};
            // Where the boundary pinched in this band the fan leaves the cycle's segment at the pinch open.
            for (const Piece& fan : fan_parts(c, e, pinch_cut(c))) {
              if (side == 0) add_strip(strips, fan, point, true);
              else add_strip(strips, point, fan, true);
            }
          }
      }
    // The apex fans close the cells of the rungs a-b0 and a0-b. Every other rung a-b that the outer strips formed
    // (one per junction curve) bounds one more cell, a -> b -> ... -> b0 -> a: a fan from a over B's path b ... b0
    // closes it.
    for (const auto& [ca, cb, above_fans] : cluster_pairs_) {
      const std::set<int> in_a(ca.begin(), ca.end()), in_b(cb.begin(), cb.end());
      std::set<std::pair<int, int>> rungs;
      auto end_node = [&](int side, const Piece& p, bool start) {
        const Edge& E = comps_[p.comp].edges[p.edge];
        const auto it = id_[side].find({p.comp, (start ? p.i0 : p.i1) == 0 ? E.from : E.to});
        return it == id_[side].end() ? -1 : it->second;  // strips of other band components of this slice pair
      };
      for (const auto& st : strips) {
        if (st.below.edge < 0 || st.above.edge < 0 || st.own_sheet) continue;
        for (bool start : {true, false}) {
          const int a = end_node(0, st.below, start), b = end_node(1, st.above, start);
          if (in_a.count(a) && in_b.count(b) && (a != ca[0] || !above_fans) && b != cb[0]) rungs.insert({a, b});
        }
      }
      // Per a, the B junctions it is already joined to (b0 by its apex fan); a fan stops where its path meets one.
      std::map<int, std::set<int>> joined;
      for (const auto& [a, b] : rungs) {
        auto& done = joined.try_emplace(a, std::set<int>{cb[0]}).first->second;
        const std::vector<int> path = tree_path(1, b, cb[0]);
        for (std::size_t k = 0; k + 1 < path.size() && !done.count(path[k]); ++k) {
          done.insert(path[k]);
          const auto [c, e] = edge_between(1, path[k], path[k + 1]);
          strips.push_back({Piece{refs_[0][a].comp, -1, refs_[0][a].node, 0, 0}, full(c, e, refs_[1][path[k]].node), true});
        }
      }
    }
  }

  // 3. Edges whose end nodes are matched pairwise. Loop edges first, the nearest pair first: two cycles at one node,
  // one a hole about to close, both reach the other side's one loop through their node, and the cycle that goes on is
  // the closer one (couplingdown 90->91: in edge order the closing one took it and the zipper pinched the annulus).
  void match_edges(std::vector<Strip>& strips) {
    std::vector<std::tuple<double, Piece, Piece>> loops;
    for (int a : A_) {
      if (!comps_[a].usable || comps_[a].single()) continue;
      for (std::size_t e = 0; e < comps_[a].edges.size(); ++e) {
        const Edge& E = comps_[a].edges[e];
        if (E.from != E.to || excluded_[0].count({a, static_cast<int>(e)})) continue;
        const Piece own = full(a, static_cast<int>(e), E.from);
        for (int b : related_[0][id_[0].at({a, E.from})])
          for (const Piece& other : continuations(own, b, b))
            if (comps_[other.comp].edges[other.edge].from == comps_[other.comp].edges[other.edge].to)
              loops.emplace_back(piece_distance(own, other), own, other);
      }
    }
    std::stable_sort(loops.begin(), loops.end(), [](const auto& x, const auto& y) { return std::get<0>(x) < std::get<0>(y); });
    for (const auto& [d, own, other] : loops) add_loop_strips(strips, own, other);
    for (int a : A_) {
      if (!comps_[a].usable || comps_[a].single()) continue;
      for (std::size_t e = 0; e < comps_[a].edges.size(); ++e) {
        if (excluded_[0].count({a, static_cast<int>(e)})) continue;
        const Edge& E = comps_[a].edges[e];
        const int x = id_[0].at({a, E.from}), y = id_[0].at({a, E.to});
        const Piece own = full(a, static_cast<int>(e), E.from);
        for (int bx : related_[0][x])
          for (int by : related_[0][y])
            for (const Piece& other : continuations(own, bx, by))
              if (E.from == E.to ? add_loop_strips(strips, own, other) : add_strip(strips, own, other)) break;
      }
    }
  }

  // B's edges between nodes bx and by, each as the piece run from bx, nearest first to A's piece `own` (run from the
  // node bx matched): in a tree there is at most one, but a cycle can join two nodes by two edges, and a cycle's
  // edge from a node back to itself runs either way.
  std::vector<Piece> continuations(const Piece& own, int bx, int by) const {
    const Ref rx = refs_[1][bx], ry = refs_[1][by];
    std::vector<Piece> out;
    if (rx.comp != ry.comp) return out;
    for (int e : comps_[rx.comp].nodes[rx.node].edges) {
      if (excluded_[1].count({rx.comp, e})) continue;
      const Edge& E = comps_[rx.comp].edges[e];
      const int last = static_cast<int>(E.polyline.size()) - 1;
      if (E.from == rx.node && E.to == ry.node) out.push_back({rx.comp, e, -1, 0, last});
      if (E.to == rx.node && E.from == ry.node) out.push_back({rx.comp, e, -1, last, 0});
    }
    std::sort(out.begin(), out.end(), [](const Piece& p, const Piece& q) { return std::tie(p.edge, p.i0) < std::tie(q.edge, q.i0); });
    out.erase(std::unique(out.begin(), out.end(), [](const Piece& p, const Piece& q) { return p.edge == q.edge && p.i0 == q.i0; }),
              out.end());
    if (out.size() < 2) return out;
    std::vector<std::pair<double, Piece>> scored;
    for (const Piece& p : out) scored.push_back({piece_distance(own, p), p});
    std::stable_sort(scored.begin(), scored.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
    out.clear();
    for (const auto& [d, p] : scored) out.push_back(p);
    return out;
  }
  // Mean 3D distance between two pieces of edges, walked in step (at 9 fractions of their sample runs).
  double piece_distance(const Piece& p, const Piece& q) const {
    auto at = [&](const Piece& r, double t) -> const Point3& {
      const Component& c = comps_[r.comp];
      const auto& poly = c.edges[r.edge].polyline;
      const int k = static_cast<int>(std::lround(r.i0 + t * (r.i1 - r.i0)));
      return c.vertices[poly[k]].point;
    };
    double sum = 0;
    for (int k = 0; k <= 8; ++k) sum += distance(at(p, k / 8.0), at(q, k / 8.0));
    return sum / 9;
  }

  // Path from node x to node y of one side (same component), or empty.
  std::vector<int> tree_path(int side, int x, int y) const {
    std::map<int, int> parent{{x, x}};
    std::vector<int> queue{x};
    for (std::size_t k = 0; k < queue.size() && !parent.count(y); ++k)
      for (int n : neighbours(side, queue[k]))
        if (parent.emplace(n, queue[k]).second) queue.push_back(n);
    if (!parent.count(y)) return {};
    std::vector<int> path{y};
    while (path.back() != x) path.push_back(parent[path.back()]);
    std::reverse(path.begin(), path.end());
    return path;
  }

  // Type 1 (Sec. 6.1), leaf creation and annihilation: an edge (x, y) left without a strip whose ends match x', y'
  // on the other side, where the path x' ... y' (shortest, round edges already matched) runs through unmatched
  // junctions only: each of those junctions is where a branch grew out of (or shrank into) the host edge, so the host
  // edge is split at the samples nearest the junctions, in order, and each part matched to one edge of the path; the
  // branches there, as far as matched nodes, grew (or shrank) with them. One junction is the paper's case; several on
  // one edge is the case it avoids by adding slices, handled here without new slices when the junctions project onto
  // the host edge in path order.
  void match_leaf_changes(std::vector<Strip>& strips, std::vector<Transition>& transitions, int slice) {
    for (int host = 0; host < 2; ++host)
      for (int c : host ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        for (std::size_t e = 0; e < comps_[c].edges.size(); ++e) {
          if (used_[host].count({c, static_cast<int>(e)}) || excluded_[host].count({c, static_cast<int>(e)})) continue;
          const Edge& E = comps_[c].edges[e];
          const int x = id_[host].at({c, E.from}), y = id_[host].at({c, E.to});
          if (related_[host][x].size() != 1 || related_[host][y].size() != 1) continue;
          const int other = 1 - host, xo = related_[host][x][0], yo = related_[host][y][0];
          // Round the edges already matched: on a cycle the path the other way round (in a tree the only one).
          const Walk walk = walk_between(other, xo, yo, -1, true);
          const std::vector<int>& path = walk.nodes;
          if (path.size() < 3 || !unmatched_junctions(other, path, 1, path.size() - 1)) continue;
          const Split split = split_along(full(c, static_cast<int>(e), E.from), walk, other, std::nullopt);
          if (split.parts.empty()) continue;
          add_split(strips, host, split);
          mark_branches_off_path(other, path);  // what grew (B) or shrank away (A)
          transitions.push_back({host == 0 ? "leaf_creation" : "leaf_annihilation", slice,
                                 {comps_[host == 0 ? c : refs_[other][xo].comp].id},
                                 {comps_[host == 0 ? refs_[other][xo].comp : c].id},
                                 std::to_string(path.size() - 2) + " junction(s) on one host edge"});
        }
      }
  }

  // At a merge (split), an edge of the side with one component between two nodes already in the matched structure,
  // left without a strip: the bridge the merge made between the branches' structures (at a split, the one it broke).
  // It is swept from (to) the saddle: a fan to the partner of its end nearer its middle, a sheet of its own, so the
  // slice's structure stays whole in the complex.
  void fan_bridges(std::vector<Strip>& strips) {
    for (int side = 0; side < 2; ++side) {
      if ((side ? A_ : B_).size() < 2) continue;
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        const Component& k = comps_[c];
        for (std::size_t e = 0; e < k.edges.size(); ++e) {
          const std::pair<int, int> key{c, static_cast<int>(e)};
          if (used_[side].count(key) || excluded_[side].count(key) || born_or_gone_[side].count(key)) continue;
          const Edge& E = k.edges[e];
          if (E.from == E.to) continue;
          const int ends[2] = {id_[side].at({c, E.from}), id_[side].at({c, E.to})};
          if (!in_structure(side, ends[0]) || !in_structure(side, ends[1])) continue;
          const Point3& middle = k.vertices[E.polyline[E.polyline.size() / 2]].point;
          int apex = -1;
          double best = INFINITY;
          for (int n : ends)
            for (int o : related_[side][n])
              if (distance(node_point(1 - side, o), middle) < best) best = distance(node_point(1 - side, o), middle), apex = o;
          if (apex < 0) continue;
          const Ref r = refs_[1 - side][apex];
          const Piece point{r.comp, -1, r.node, 0, 0}, bridge = full(c, static_cast<int>(e), E.from);
          side ? add_strip(strips, point, bridge, true) : add_strip(strips, bridge, point, true);
        }
      }
    }
  }
  // Whether node i of `side` is part of the matched structure: matched, or an end of an edge with a strip.
  bool in_structure(int side, int i) const {
    if (!related_[side][i].empty()) return true;
    const Ref r = refs_[side][i];
    for (int e : comps_[r.comp].nodes[r.node].edges)
      if (used_[side].count({r.comp, e})) return true;
    return false;
  }

  // Whether nodes[k], first <= k < last, are all junctions not yet matched (where branches can have grown or shrunk).
  bool unmatched_junctions(int side, const std::vector<int>& nodes, std::size_t first, std::size_t last) const {
    for (std::size_t k = first; k < last; ++k)
      if (is_leaf(refs_[side][nodes[k]]) || !related_[side][nodes[k]].empty()) return false;
    return true;
  }
  // The branches leaving a path at its inner nodes grew from (or shrank into) them.
  void mark_branches_off_path(int side, const std::vector<int>& path) {
    for (std::size_t k = 1; k + 1 < path.size(); ++k)
      for (int n : neighbours(side, path[k]))
        if (n != path[k - 1] && n != path[k + 1]) mark_branch(side, path[k], n);
  }

  // The branch leaving node p through its neighbour n grew from (or shrank into) p: its edges, as far as matched
  // nodes, have no counterpart. A branch to a matched node is not new (at a merge: the other branch's edge).
  void mark_branch(int side, int p, int n) {
    if (!related_[side][n].empty()) return;
    born_or_gone_[side].insert(edge_between(side, p, n));
    mark_beyond(side, n, p);
  }

  // At a split or merge, an edge of a component of the side with several, from a matched node x to an unmatched leaf
  // y (the end where its branch meets the other branch's), left without a strip: the walk from x's partner along
  // edges without a strip to the first junction (in the matched structure, or where two merging branches meet), split
  // as in Type 1, and y matched to that junction. The sheets of the branches join there.
  void match_merging_branches(std::vector<Strip>& strips) {
    for (int side = 0; side < 2; ++side) {
      if ((side ? B_ : A_).size() < 2) continue;
      const int other = 1 - side;
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        for (std::size_t h = 0; h < comps_[c].edges.size(); ++h) {
          const auto ends = matched_to_loose_leaf(side, c, static_cast<int>(h));
          if (!ends) continue;
          const auto [x, y] = *ends;
          const int xo = related_[side][x][0];
          Walk walk{{xo}, {}};
          // Along a chain of nodes with one edge without a strip to go on by, to the first junction: where the
          // branch meets the structure (matched, or with a strip), or where two merging branches meet.
          for (std::size_t guard = 0; guard <= comps_[refs_[other][xo].comp].edges.size(); ++guard) {
            const int n = walk.nodes.back();
            const Ref r = refs_[other][n];
            if (n != xo && (in_structure(other, n) || comps_[r.comp].nodes[r.node].edges.size() >= 3)) break;
            std::vector<int> free_edges;
            for (int e : comps_[r.comp].nodes[r.node].edges)
              if (!used_[other].count({r.comp, e}) && !excluded_[other].count({r.comp, e}) &&
                  (walk.steps.empty() || e != walk.steps.back().edge))
                free_edges.push_back(e);
            if (free_edges.size() != 1 || (n != xo && is_leaf(r))) {
              walk.steps.clear();
              break;
            }
            const Edge& E = comps_[r.comp].edges[free_edges[0]];
            walk.steps.push_back(full(r.comp, free_edges[0], r.node));
            walk.nodes.push_back(id_[other].at({r.comp, E.from == r.node ? E.to : E.from}));
          }
          const int end = walk.nodes.back();
          if (walk.steps.empty() || is_leaf(refs_[other][end])) continue;
          const Split split = split_along(full(c, static_cast<int>(h), refs_[side][x].node), walk, other, std::nullopt);
          if (split.parts.empty()) continue;
          add_split(strips, side, split);
          // The leaf end is where the branch joins: its partner is the walk's end (so a branch the merge grew there,
          // to an unmatched leaf, is born of a matched junction).
          side ? relate(end, y) : relate(y, end);
          mark_branches_off_path(other, walk.nodes);
        }
      }
    }
  }

  // A walk along component c's structure: the nodes met (ids of `side`) and the edge taken from each to the next,
  // as pieces run from the node it leaves.
  struct Walk {
    std::vector<int> nodes;
    std::vector<Piece> steps;
  };
  // The shortest walk (in edges) from node x to node y of one component, not using edge `avoid` (nor edges with a
  // strip, when `around_used`); empty when none.
  Walk walk_between(int side, int x, int y, int avoid, bool around_used = false) const {
    const Ref rx = refs_[side][x];
    const Component& c = comps_[rx.comp];
    std::map<int, std::pair<int, int>> came;  // node -> (previous node, edge)
    came[rx.node] = {-1, -1};
    std::vector<int> queue{rx.node};
    const int target = refs_[side][y].node;
    for (std::size_t k = 0; k < queue.size() && !came.count(target); ++k)
      for (int e : c.nodes[queue[k]].edges) {
        if (e == avoid || (around_used && used_[side].count({rx.comp, e}))) continue;
        const int m = c.edges[e].from == queue[k] ? c.edges[e].to : c.edges[e].from;
        if (came.emplace(m, std::pair<int, int>{queue[k], e}).second) queue.push_back(m);
      }
    Walk w;
    if (refs_[side][y].comp != rx.comp || !came.count(target)) return w;
    for (int n = target; n != -1; n = came[n].first) {
      w.nodes.push_back(id_[side].at({rx.comp, n}));
      if (came[n].first >= 0) w.steps.push_back(full(rx.comp, came[n].second, came[n].first));
    }
    std::reverse(w.nodes.begin(), w.nodes.end());
    std::reverse(w.steps.begin(), w.steps.end());
    return w;
  }
  // Both walks once round the single cycle of component c from node x on it back to x, or none when x is not on it.
  std::vector<Walk> walks_round(int side, int x) const {
    const Ref r = refs_[side][x];
    const Component& c = comps_[r.comp];
    std::vector<Walk> out;
    for (int first : c.nodes[r.node].edges) {
      if (!on_cycle(r.comp, first)) continue;
      Walk w{{x}, {}};
      int n = r.node, e = first;
      for (std::size_t guard = 0; guard <= c.edges.size(); ++guard) {
        w.steps.push_back(full(r.comp, e, n));
        n = c.edges[e].from == n ? c.edges[e].to : c.edges[e].from;
        w.nodes.push_back(id_[side].at({r.comp, n}));
        if (n == r.node) break;
        int next = -1;
        for (int f : c.nodes[n].edges)
          if (f != e && on_cycle(r.comp, f)) next = f;
        if (next < 0) break;
        e = next;
      }
      if (w.nodes.back() == x) out.push_back(std::move(w));
      // A loop edge runs round either way.
      if (c.edges[first].from == c.edges[first].to) {
        Walk back = out.back();
        std::swap(back.steps[0].i0, back.steps[0].i1);
        out.push_back(std::move(back));
      }
    }
    return out;
  }

  // Host piece `whole` split at the samples nearest to the walk's inner nodes, each part matched to one step of the
  // walk; with a `tail` (the walk continued past its last node) also at its last node, the host's last part meeting
  // the tail. The split's cost is the mean piece distance; no parts (cost infinite) when the cuts do not run in walk
  // order along the host.
  struct Split {
    std::vector<std::pair<Piece, Piece>> parts;  // (host part, other side's step)
    double cost = INFINITY;
  };
  Split split_along(const Piece& whole, const Walk& w, int other, const std::optional<Piece>& tail) const {
    Split out;
    const int step = whole.i1 > whole.i0 ? 1 : -1;
    std::vector<int> cuts{whole.i0};
    const std::size_t inner_end = tail ? w.nodes.size() : w.nodes.size() - 1;
    for (std::size_t k = 1; k < inner_end; ++k) {
      const int at = nearest_sample(whole.comp, whole.edge, node_point(other, w.nodes[k]));
      if ((at - cuts.back()) * step <= 0) return out;
      cuts.push_back(at);
    }
    if ((whole.i1 - cuts.back()) * step <= 0) return out;
    cuts.push_back(whole.i1);
    std::vector<Piece> along = w.steps;
    if (tail) along.push_back(*tail);
    double sum = 0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      Piece part = whole;
      part.i0 = cuts[k];
      part.i1 = cuts[k + 1];
      out.parts.push_back({part, along[k]});
      sum += piece_distance(part, along[k]);
    }
    out.cost = sum / static_cast<double>(out.parts.size());
    return out;
  }
  void add_split(std::vector<Strip>& strips, int host, const Split& split) {
    for (const auto& [part, along] : split.parts) host == 0 ? add_strip(strips, part, along) : add_strip(strips, along, part);
  }

  // Type 1 on a hole's cycle: a loop edge (a bare cycle's, from its node x back to x) left without a strip while x
  // matches x' on a cycle of the other side that runs through unmatched junctions only: the loop is split at the
  // samples nearest those junctions (the way round that lies nearer), and the branches leaving the cycle there (and
  // at x', which the loop's node does not have) grew out of it or shrank into it.
  void match_cycle_leaf_changes(std::vector<Strip>& strips, std::vector<Transition>& transitions, int slice) {
    for (int host = 0; host < 2; ++host)
      for (int c : host ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single() || cycles(c) != 1) continue;
        for (std::size_t e = 0; e < comps_[c].edges.size(); ++e) {
          const Edge& E = comps_[c].edges[e];
          if (E.from != E.to || used_[host].count({c, static_cast<int>(e)}) || excluded_[host].count({c, static_cast<int>(e)}))
            continue;
          const int x = id_[host].at({c, E.from});
          if (related_[host][x].size() != 1) continue;
          const int other = 1 - host, xo = related_[host][x][0];
          if (cycles(refs_[other][xo].comp) != 1) continue;
          Split best;
          Walk best_walk;
          for (const Walk& w : walks_round(other, xo)) {
            if (w.nodes.size() < 3 || !unmatched_junctions(other, w.nodes, 1, w.nodes.size() - 1)) continue;
            Split s = split_along(full(c, static_cast<int>(e), E.from), w, other, std::nullopt);
            if (s.cost < best.cost) best = std::move(s), best_walk = w;
          }
          if (best.parts.empty()) continue;
          add_split(strips, host, best);
          std::set<int> on_walk(best_walk.nodes.begin(), best_walk.nodes.end());
          for (int p : on_walk)
            for (int n : neighbours(other, p))
              if (!on_walk.count(n)) mark_branch(other, p, n);
          transitions.push_back({host == 0 ? "leaf_creation" : "leaf_annihilation", slice,
                                 {comps_[host == 0 ? c : refs_[other][xo].comp].id},
                                 {comps_[host == 0 ? refs_[other][xo].comp : c].id},
                                 std::to_string(best_walk.nodes.size() - 2) + " junction(s) on a hole's cycle"});
        }
      }
  }

  // Edge h of component c without a strip from a node matched to exactly one node to an unmatched leaf: its ends as
  // (matched, leaf) ids, or none.
  std::optional<std::pair<int, int>> matched_to_loose_leaf(int side, int c, int h) const {
    if (used_[side].count({c, h}) || excluded_[side].count({c, h})) return std::nullopt;
    const Edge& H = comps_[c].edges[h];
    const int from = id_[side].at({c, H.from}), to = id_[side].at({c, H.to});
    auto loose_leaf = [&](int i) { return related_[side][i].empty() && is_leaf(refs_[side][i]); };
    if (related_[side][from].size() == 1 && loose_leaf(to)) return std::pair{from, to};
    if (related_[side][to].size() == 1 && loose_leaf(from)) return std::pair{to, from};
    return std::nullopt;
  }

  // A hole closed (born) at a pinch opens the cycle of the side that has it at the cut nearest the pinch: its cycle
  // edge becomes two tails, from its ends to the cut. An edge of the other side from a matched node x to an unmatched
  // leaf y (an end of the C the ring became) is the walk from x's partner through unmatched junctions to one tail,
  // split at the junctions as in Type 1 (the tail and walk that lie nearer); the other tail shrank into (grew from)
  // its junction, and the segment at the cut stays open.
  void match_opened_cycles(std::vector<Strip>& strips, std::vector<Transition>& transitions, int slice) {
    if (pinches_.empty()) return;
    for (int ring = 0; ring < 2; ++ring)
      for (int c : ring ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single() || cycles(c) <= max_linked_cycles(ring, c)) continue;
        const auto cut = pinch_cut(c);
        if (!cut || used_[ring].count({c, cut->first})) continue;
        const Edge& E = comps_[c].edges[cut->first];
        const int last = static_cast<int>(E.polyline.size()) - 1;
        const std::array<std::pair<int, Piece>, 2> tails{{{E.from, {c, cut->first, -1, 0, cut->second}},
                                                         {E.to, {c, cut->first, -1, last, cut->second + 1}}}};
        const int other = 1 - ring;
        for (int o : ring ? A_ : B_) {
          if (!comps_[o].usable || comps_[o].single() || !(ring ? linked(o, c) : linked(c, o))) continue;
          for (std::size_t h = 0; h < comps_[o].edges.size(); ++h) {
            const auto ends = matched_to_loose_leaf(other, o, static_cast<int>(h));
            if (!ends) continue;
            const int x = ends->first, xo = related_[other][x][0];
            if (refs_[ring][xo].comp != c) continue;
            const Piece whole = full(o, static_cast<int>(h), refs_[other][x].node);
            Split best;
            int best_tail = -1;
            Walk best_walk;
            for (int t = 0; t < 2; ++t) {
              const Walk w = walk_between(ring, xo, id_[ring].at({c, tails[t].first}), cut->first);
              if (w.nodes.empty() || !unmatched_junctions(ring, w.nodes, 1, w.nodes.size())) continue;
              Split s = split_along(whole, w, ring, tails[t].second);
              if (s.cost < best.cost) best = std::move(s), best_tail = t, best_walk = w;
            }
            if (best_tail < 0) continue;
            add_split(strips, other, best);
            std::set<int> on_walk(best_walk.nodes.begin(), best_walk.nodes.end());
            for (std::size_t k = 1; k < best_walk.nodes.size(); ++k)
              for (int n : neighbours(ring, best_walk.nodes[k]))
                if (!on_walk.count(n) && edge_between(ring, best_walk.nodes[k], n).second != cut->first)
                  mark_branch(ring, best_walk.nodes[k], n);
            transitions.push_back({ring == 0 ? "leaf_annihilation" : "leaf_creation", slice, {comps_[ring == 0 ? c : o].id},
                                   {comps_[ring == 0 ? o : c].id},
                                   std::string("at the pinch that ") + (ring == 0 ? "closed" : "made") +
                                       " the hole: the cycle opened there, one tail continues the other side's edge, the other " +
                                       (ring == 0 ? "shrank into" : "grew from") + " its junction"});
            break;
          }
        }
      }
  }

  // Whether A's component a is linked by the manifest to B's component b.
  bool linked(int a, int b) const {
    return std::find(comps_[a].next.begin(), comps_[a].next.end(), comps_[b].id) != comps_[a].next.end();
  }

  // The most cycles a component of the other side linked to component c (of `side`) has.
  int max_linked_cycles(int side, int c) const {
    int most = 0;
    for (int o : side ? A_ : B_)
      if (comps_[o].usable && (side ? linked(o, c) : linked(c, o))) most = std::max(most, cycles(o));
    return most;
  }

  // At a bifurcation the other side's structure beyond the far node r (away from q, through which the partial strip
  // reached it, up to matched nodes) grew from (or shrank into) the split or merge: its edges have no counterpart and
  // are not unresolved.
  void mark_beyond(int side, int r, int q) {
    const Ref start = refs_[side][r];
    const Component& c = comps_[start.comp];
    std::set<int> seen{refs_[side][q].node, start.node};
    std::vector<int> stack{start.node};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      for (int e : c.nodes[n].edges) {
        const Edge& E = c.edges[e];
        const int m = E.from == n ? E.to : E.from;
        if (n == start.node && m == refs_[side][q].node) continue;
        if (!related_[side][id_[side].at({start.comp, m})].empty()) continue;  // the matched structure: not grown
        born_or_gone_[side].insert({start.comp, e});
        if (seen.insert(m).second) stack.push_back(m);
      }
    }
  }

  // Independent cycles of component c's structure (connected): one per hole of its region.
  int cycles(int c) const {
    return static_cast<int>(comps_[c].edges.size()) - static_cast<int>(comps_[c].nodes.size()) + 1;
  }
  // Whether edge e of component c lies on a cycle: its ends stay joined without it.
  bool on_cycle(int c, int e) const {
    const Component& k = comps_[c];
    std::vector<bool> seen(k.nodes.size());
    std::vector<int> stack{k.edges[e].from};
    seen[k.edges[e].from] = true;
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      for (int f : k.nodes[n].edges) {
        if (f == e) continue;
        const int m = k.edges[f].from == n ? k.edges[f].to : k.edges[f].from;
        if (!seen[m]) seen[m] = true, stack.push_back(m);
      }
    }
    return seen[k.edges[e].to];
  }

  // Bifurcations (Sec. 6.3): an edge whose ends went to different components of the other slice. From each matched
  // end p (matched to q), the edge of q whose other end r is unmatched and closest to the edge is matched partially:
  // p to r', the sample of the edge nearest r.
  void match_bifurcation_edges(std::vector<Strip>& strips) {
    for (int side = 0; side < 2; ++side)
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        for (std::size_t e = 0; e < comps_[c].edges.size(); ++e) {
          if (used_[side].count({c, static_cast<int>(e)})) continue;
          const Edge& E = comps_[c].edges[e];
          const int x = id_[side].at({c, E.from}), y = id_[side].at({c, E.to});
          auto component_of = [&](int i) {
            if (side == 0) return home_[i];
            return related_[1][i].empty() ? -1 : refs_[0][related_[1][i][0]].comp;
          };
          if (component_of(x) < 0 || component_of(y) < 0) continue;
          // A cycle that the other side's component does not have (a hole born or closed at a pinch of the
          // boundary): its edge through the pinch continues the two leaf edges that ended there, from each end.
          const bool new_cycle = component_of(x) == component_of(y) && cycles(c) > cycles(component_of(x)) &&
                                 on_cycle(c, static_cast<int>(e));
          if (component_of(x) == component_of(y) && !new_cycle) continue;
          std::vector<std::pair<int, int>> parts;  // (sample reached from the end, far node r on the other side)
          // The edge's two ends, each with the edge run from it (a cycle's edge from a node back to itself: both ways).
          const Piece forward = full(c, static_cast<int>(e), E.from);
          const std::array<std::pair<int, Piece>, 2> ends{{{x, forward}, {y, Piece{c, static_cast<int>(e), -1, forward.i1, forward.i0}}}};
          for (const auto& [p, run] : ends)
            for (int q : related_[side][p]) {
              // The far node r: at a bifurcation the one closest to the edge; through a pinch the first one met
              // walking the edge from this end whose edge from q is still free (the other end takes the other).
              int best_r = -1;
              double d = INFINITY;
              for (int r : neighbours(1 - side, q)) {
                if (!related_[1 - side][r].empty()) continue;
                const int k = nearest_sample(c, static_cast<int>(e), node_point(1 - side, r));
                double g = distance(comps_[c].vertices[E.polyline[k]].point, node_point(1 - side, r));
                if (new_cycle) {
                  const auto [oc, oe] = edge_between(1 - side, q, r);
                  if (used_[1 - side].count({oc, oe})) continue;
                  g = std::abs(k - run.i0);
                }
                if (g < d) d = g, best_r = r;
              }
              if (best_r < 0) continue;
              int k = nearest_sample(c, static_cast<int>(e), node_point(1 - side, best_r));
              // The two far nodes face each other across the cut (kitten-2500 9->10): their nearest samples may
              // cross, and the runs from the two ends then meet where the first one stopped.
              if (!parts.empty() && !new_cycle)
                k = std::clamp(k, std::min(parts[0].first, run.i0), std::max(parts[0].first, run.i0));
              Piece own = run;
              own.i1 = k;
              const auto [oc, oe] = edge_between(1 - side, q, best_r);
              const Piece other = full(oc, oe, refs_[1 - side][q].node);
              if (side == 0 ? add_strip(strips, own, other) : add_strip(strips, other, own)) {
                parts.push_back({k, best_r});
                if (!new_cycle) mark_beyond(1 - side, best_r, q);
              }
            }
          // Partial strips from both ends leave the middle of the edge uncovered; the next strip along the edge
          // would then be glued on two arcs (a spurious hole). The middle goes to the first far node by a fan. Not
          // through a pinch: there the middle is where the boundary pinched, the open side of the sheet the leaf
          // edges swept (closing it would cap the tube the cycle sweeps).
          if (!new_cycle && parts.size() == 2 && parts[0].first != parts[1].first) {
            const Ref r = refs_[1 - side][parts[0].second];
            const Piece middle{c, static_cast<int>(e), -1, parts[0].first, parts[1].first}, apex{r.comp, -1, r.node, 0, 0};
            if (side == 0) add_strip(strips, middle, apex, true);
            else add_strip(strips, apex, middle, true);
          }
        }
      }
  }

  // A bare cycle (one node, one loop edge) that a pinch of the boundary cuts into the single edge of the other side's
  // component (the structure of the C-shaped region): the loop, opened at the segment nearest the pinch, is matched
  // to that edge end to end, in two strips split at the loop's node.
  void open_bare_cycles(std::vector<Strip>& strips) {
    if (pinches_.empty()) return;
    for (int side = 0; side < 2; ++side)
      for (int c : side ? B_ : A_) {
        const Component& k = comps_[c];
        if (!k.usable || k.nodes.size() != 1 || k.edges.size() != 1 || used_[side].count({c, 0})) continue;
        for (int o : side ? A_ : B_) {
          const Component& l = comps_[o];
          if (!l.usable || l.nodes.size() != 2 || l.edges.size() != 1 || used_[1 - side].count({o, 0})) continue;
          if (!(side ? linked(o, c) : linked(c, o))) continue;
          const auto& P = k.edges[0].polyline;
          const auto& Q = l.edges[0].polyline;
          const int n = static_cast<int>(P.size()) - 1, m = static_cast<int>(Q.size()) - 1;
          const int cut = pinch_cut(c)->second;
          auto at = [&](const Component& x, const std::vector<int>& poly, int j) -> const Point3& { return x.vertices[poly[j]].point; };
          // The opened loop runs from P[cut + 1] round to P[cut]: its first end meets Q's nearer end.
          const bool same_way = distance(at(k, P, cut + 1), at(l, Q, 0)) + distance(at(k, P, cut), at(l, Q, m)) <=
                                distance(at(k, P, cut + 1), at(l, Q, m)) + distance(at(k, P, cut), at(l, Q, 0));
          int split = 1;
          double near = INFINITY;
          for (int j = 1; j < m; ++j)
            if (distance(at(l, Q, j), at(k, P, 0)) < near) near = distance(at(l, Q, j), at(k, P, 0)), split = j;
          const Piece first{c, 0, -1, cut + 1, n}, second{c, 0, -1, 0, cut};
          const Piece to_split{o, 0, -1, same_way ? 0 : m, split}, from_split{o, 0, -1, split, same_way ? m : 0};
          if (side == 0) add_strip(strips, first, to_split), add_strip(strips, second, from_split);
          else add_strip(strips, to_split, first), add_strip(strips, from_split, second);
          break;
        }
      }
  }

  // A hole born from a point (or closing to one): the cycle around it on one side has nothing to continue on the other
  // side, whose region has no hole there, and no pinch of the boundary (match_bifurcation_edges) joins it to leaves.
  // Its edges left without a strip are fanned to the other side's node nearest to them, a disk that closes the tube
  // the cycle sweeps (the medial sheet of the floor under a dent); that node then counts as matched to the cycle's.
  // An edge of the cycle parallel to one already matched (both join the same two nodes: Type 1 took one into a path of
  // the other side) collapses onto the same stretch there, a sheet of its own: the two close the tube over it.
  // Returns whether it capped any.
  bool cap_new_cycles(std::vector<Strip>& strips) {
    bool capped = false;
    if (!pinches_.empty()) return capped;
    for (int side = 0; side < 2; ++side)
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable || comps_[c].single()) continue;
        if (cycles(c) <= max_linked_cycles(side, c)) continue;
        collapse_parallel_edges(strips, side, c);
        std::vector<int> open;
        Point3 centre{0, 0, 0};
        std::size_t count = 0;
        for (std::size_t e = 0; e < comps_[c].edges.size(); ++e) {
          const std::pair<int, int> key{c, static_cast<int>(e)};
          if (used_[side].count(key) || excluded_[side].count(key) || !on_cycle(c, static_cast<int>(e))) continue;
          open.push_back(static_cast<int>(e));
          for (int v : comps_[c].edges[e].polyline) {
            for (int k = 0; k < 3; ++k) centre[k] += comps_[c].vertices[v].point[k];
            ++count;
          }
        }
        if (open.empty()) continue;
        for (double& x : centre) x /= static_cast<double>(count);
        int apex = -1;
        double best = INFINITY;
        for (std::size_t j = 0; j < refs_[1 - side].size(); ++j) {
          const int o = refs_[1 - side][j].comp;
          if (!(side ? linked(o, c) : linked(c, o))) continue;
          const double d = distance(node_point(1 - side, static_cast<int>(j)), centre);
          if (d < best) best = d, apex = static_cast<int>(j);
        }
        if (apex < 0) continue;
        const Ref r = refs_[1 - side][apex];
        const auto& apex_edges = comps_[r.comp].nodes[r.node].edges;
        if (std::any_of(apex_edges.begin(), apex_edges.end(), [&](int e) { return on_cycle(r.comp, e); })) {
          capped = cap_flat(strips, side, c, open) || capped;
          continue;
        }
        const Piece point{r.comp, -1, r.node, 0, 0};
        for (int e : open) {
          const Edge& E = comps_[c].edges[e];
          const Piece fan = full(c, e, E.from);
          if (!(side ? add_strip(strips, point, fan, true) : add_strip(strips, fan, point, true))) continue;
          capped = true;
          for (int n : {E.from, E.to}) {
            const int i = id_[side].at({c, n});
            side ? relate(apex, i) : relate(i, apex);
          }
        }
      }
    return capped;
  }

  // A cycle closing to (born from) a point whose nearest node on the other side lies on a cycle that one of this
  // side's other cycles continues: a fan to that node would join the cap to the other tube there and leave a loop.
  // The cap is a fan from the cycle's first node over its open edges instead, in its own slice (the hole closes just
  // beyond it), joined to the rest along the cycle only.
  bool cap_flat(std::vector<Strip>& strips, int side, int c, const std::vector<int>& open) {
    const int apex_node = comps_[c].edges[open[0]].from;
    const Piece point{c, -1, apex_node, 0, 0};
    bool capped = false;
    for (int e : open) {
      const Edge& E = comps_[c].edges[e];
      Piece fan = full(c, e, E.from);
      if (E.from == apex_node) ++fan.i0;  // no triangle with the apex twice
      if (E.to == apex_node) --fan.i1;
      if (fan.i1 - fan.i0 < 1) continue;
      strips.push_back(side ? Strip{point, fan, true} : Strip{fan, point, true});
      cover(side, fan);
      capped = true;
    }
    return capped;
  }

  void collapse_parallel_edges(std::vector<Strip>& strips, int side, int c) {
    const Component& k = comps_[c];
    const std::size_t existing = strips.size();
    for (std::size_t e = 0; e < k.edges.size(); ++e) {
      const Edge& E = k.edges[e];
      if (E.from == E.to || used_[side].count({c, static_cast<int>(e)}) || excluded_[side].count({c, static_cast<int>(e)}))
        continue;
      for (std::size_t s = 0; s < existing; ++s) {
        const Piece& own = side ? strips[s].above : strips[s].below;
        if (own.comp != c || own.edge < 0 || own.edge == static_cast<int>(e)) continue;
        const Edge& F = k.edges[own.edge];
        const int last = static_cast<int>(F.polyline.size()) - 1;
        if (std::min(own.i0, own.i1) != 0 || std::max(own.i0, own.i1) != last) continue;  // the whole edge
        const int start = own.i0 == 0 ? F.from : F.to, end = own.i0 == 0 ? F.to : F.from;
        if (!((E.from == start && E.to == end) || (E.from == end && E.to == start))) continue;
        const Piece parallel = full(c, static_cast<int>(e), start);
        const Piece& other = side ? strips[s].below : strips[s].above;
        strips.push_back(side ? Strip{other, parallel, true} : Strip{parallel, other, true});
        cover(side, parallel);
        break;
      }
    }
  }

  // Where a pinch of the boundary in this band cuts component c's cycles: the (edge, segment) of a cycle edge nearest
  // to a pinch point, or none (no pinch, no cycle).
  std::optional<std::pair<int, int>> pinch_cut(int c) const {
    std::optional<std::pair<int, int>> cut;
    double best = INFINITY;
    for (std::size_t f = 0; f < comps_[c].edges.size() && !pinches_.empty(); ++f) {
      if (!on_cycle(c, static_cast<int>(f))) continue;
      const auto& poly = comps_[c].edges[f].polyline;
      for (std::size_t k = 0; k + 1 < poly.size(); ++k)
        for (const Point3& p : pinches_) {
          const Point3 &a = comps_[c].vertices[poly[k]].point, &b = comps_[c].vertices[poly[k + 1]].point;
          const double d = distance(lerp(a, b, segment_parameter(a, b, p)), p);
          if (d < best) best = d, cut = {static_cast<int>(f), static_cast<int>(k)};
        }
    }
    return cut;
  }

  // The runs of edge e of component c a fan to a single node covers: the whole edge, except where the boundary
  // pinched in this band (a hole born or closed at a saddle): the cycle segment nearest the pinch stays open, the cut
  // the pinch makes in the tube the cycle sweeps (a fan over the whole cycle would cap it).
  // `cut`: pinch_cut(c).
  std::vector<Piece> fan_parts(int c, int e, const std::optional<std::pair<int, int>>& cut) const {
    const Piece whole = full(c, e, comps_[c].edges[e].from);
    if (!cut || cut->first != e) return {whole};
    std::vector<Piece> parts;
    if (cut->second > 0) parts.push_back({c, e, -1, 0, cut->second});
    if (cut->second + 2 < static_cast<int>(comps_[c].edges[e].polyline.size())) parts.push_back({c, e, -1, cut->second + 1, whole.i1});
    return parts;
  }

  // Single-node mid-structures (curve elements): a curve segment to a single node of the other slice, or a fan to
  // every edge of a linked sheet component that is left without a strip (curve <-> sheet transitions).
  void single_nodes(std::vector<Strip>& strips, std::vector<std::array<int, 2>>& segments,
                    std::vector<Transition>& transitions, int slice) {
    for (int a : A_)
      for (int b : B_) {
        Component &ca = comps_[a], &cb = comps_[b];
        if (!ca.usable || !cb.usable || !(ca.single() || cb.single())) continue;
        if (!linked(a, b)) continue;
        if (ca.single() && cb.single()) {
          segments.push_back({ca.vertex_offset + ca.nodes[0].vertex, cb.vertex_offset + cb.nodes[0].vertex});
          continue;
        }
        bool fanned = false;
        for (int side = 0; side < 2; ++side) {
          const int fan_comp = side ? b : a, apex_comp = side ? a : b;
          if (!(side ? ca.single() : cb.single())) continue;
          const auto cut = pinch_cut(fan_comp);
          for (std::size_t e = 0; e < comps_[fan_comp].edges.size(); ++e) {
            if (used_[side].count({fan_comp, static_cast<int>(e)})) continue;
            const Piece point{apex_comp, -1, 0, 0, 0};
            for (const Piece& part : fan_parts(fan_comp, static_cast<int>(e), cut))
              side ? add_strip(strips, point, part) : add_strip(strips, part, point);
            fanned = true;
          }
        }
        const char* kind = ca.single() ? "curve_to_sheet" : "sheet_to_curve";
        if (fanned) {
          transitions.push_back({kind, slice, {ca.id}, {cb.id}, ""});
          continue;
        }
        // Every edge of the sheet side is swept from the other branch of a split or merge: the curve joins the sheet
        // at the structure's point nearest to the curve's node (Sec. 6.3's partial matching for a single node).
        const Component &curve = ca.single() ? ca : cb, &sheet = ca.single() ? cb : ca;
        const Point3& from = curve.vertices[static_cast<std::size_t>(curve.nodes[0].vertex)].point;
        std::size_t nearest = 0;
        for (std::size_t v = 1; v < sheet.vertices.size(); ++v)
          if (distance(sheet.vertices[v].point, from) < distance(sheet.vertices[nearest].point, from)) nearest = v;
        segments.push_back({curve.vertex_offset + curve.nodes[0].vertex, sheet.vertex_offset + static_cast<int>(nearest)});
        transitions.push_back(
            {kind, slice, {ca.id}, {cb.id}, "at a split or merge: the curve joins the other branch's structure at its nearest point"});
      }
  }

  // At a split (merge), a component of the side with several whose structure nothing continues (no node matched, no
  // strip: the region of a bump whose branch the other side's ε simplified away) starts (ends) its sheets there.
  // A curve segment joins its node nearest to the other side's structure to that structure's nearest vertex, as for
  // a curve element at a split, so the complex is not left in pieces.
  void join_orphans(std::vector<std::array<int, 2>>& segments, std::vector<Transition>& transitions, int slice) {
    for (int side = 0; side < 2; ++side) {
      const auto& own = side ? B_ : A_;
      const auto& other = side ? A_ : B_;
      if (own.size() < 2) continue;
      for (int c : own) {
        const Component& k = comps_[c];
        if (!k.usable || k.single()) continue;
        bool touched = false;
        for (std::size_t e = 0; e < k.edges.size(); ++e) touched = touched || used_[side].count({c, static_cast<int>(e)});
        for (std::size_t n = 0; n < k.nodes.size(); ++n) touched = touched || !related_[side][id_[side].at({c, static_cast<int>(n)})].empty();
        if (touched) continue;
        int best_node = -1, best_vertex = -1;
        double best = INFINITY;
        for (std::size_t n = 0; n < k.nodes.size(); ++n)
          for (int o : other) {
            if (!comps_[o].usable) continue;
            const Component& l = comps_[o];
            for (std::size_t v = 0; v < l.vertices.size(); ++v) {
              const double d = distance(k.vertices[k.nodes[n].vertex].point, l.vertices[v].point);
              if (d < best) best = d, best_node = static_cast<int>(n), best_vertex = l.vertex_offset + static_cast<int>(v);
            }
          }
        if (best_node < 0) continue;
        segments.push_back(side ? std::array<int, 2>{best_vertex, k.vertex_offset + k.nodes[best_node].vertex}
                                : std::array<int, 2>{k.vertex_offset + k.nodes[best_node].vertex, best_vertex});
        for (std::size_t e = 0; e < k.edges.size(); ++e) born_or_gone_[side].insert({c, static_cast<int>(e)});
        transitions.push_back({side ? "branch_born" : "branch_ended", slice, side ? std::vector<int>{} : std::vector<int>{k.id},
                               side ? std::vector<int>{k.id} : std::vector<int>{},
                               std::string("a component of a ") + (side ? "split" : "merge") +
                                   " that nothing on the other side continues: its sheets " + (side ? "start" : "end") +
                                   " here, joined by a curve segment to the nearest vertex of the other side's structure"});
      }
    }
  }

  void report_unmatched(std::vector<Unresolved>& unresolved, int slice) {
    Unresolved u;
    u.slice = slice;
    for (int side = 0; side < 2; ++side)
      for (int c : side ? B_ : A_) {
        if (!comps_[c].usable) continue;
        (side ? u.above : u.below).push_back(comps_[c].id);
        // The cycle edge a pinch cuts (the hole closed or born there) ends or starts its sheet at the cut.
        const auto cut = pinch_cut(c);
        const int cut_edge = cut && cycles(c) > max_linked_cycles(side, c) ? cut->first : -1;
        for (std::size_t e = 0; e < comps_[c].edges.size(); ++e) {
          const std::pair<int, int> key{c, static_cast<int>(e)};
          if (used_[side].count(key) || excluded_[side].count(key) || born_or_gone_[side].count(key)) continue;
          if (static_cast<int>(e) == cut_edge) continue;
          // A leaf edge whose leaf has no partner grew from (or shrank into) a matched junction: nothing to match.
          const Edge& E = comps_[c].edges[e];
          const int x = id_[side].at({c, E.from}), y = id_[side].at({c, E.to});
          const bool leaf_born = (is_leaf(refs_[side][x]) && related_[side][x].empty() && !related_[side][y].empty()) ||
                                 (is_leaf(refs_[side][y]) && related_[side][y].empty() && !related_[side][x].empty());
          if (leaf_born) continue;
          ++(side ? u.edges_above : u.edges_below);
        }
      }
    if (u.edges_below + u.edges_above > 0) unresolved.push_back(u);
  }

  std::vector<Component>& comps_;
  std::vector<int> A_, B_;
  std::vector<Point3> pinches_;
  std::map<int, std::vector<std::vector<Position>>> carried_;  // A comp -> node -> where its feet arrived
  std::vector<Ref> refs_[2];
  std::map<std::pair<int, int>, int> id_[2];
  std::vector<std::vector<int>> related_[2];
  std::vector<int> home_;
  std::map<int, int> cut_faces_[2];  // per side: cut leaf -> the component it faces (find_cut_leaves)
  std::set<std::pair<int, int>> excluded_[2], used_[2], born_or_gone_[2];
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> covered_[2];
  struct ClusterPair {
    std::vector<int> below, above;
    bool above_fans;  // the first A cluster of this B cluster fans B's inner edges; later ones must not (manifold)
  };
  std::vector<ClusterPair> cluster_pairs_;  // sample ranges with a strip
};

// Triangles between two polylines (a strip, Sec. 6): advance on the side whose next diagonal is shorter.
void zipper(const std::vector<int>& P, const std::vector<int>& Q, const std::vector<GsmVertex>& V,
            std::vector<std::array<int, 3>>& out) {
  std::size_t i = 0, j = 0;
  auto d = [&](int a, int b) { return distance(V[a].point, V[b].point); };
  while (i + 1 < P.size() || j + 1 < Q.size()) {
    const bool advance_p = j + 1 >= Q.size() || (i + 1 < P.size() && d(P[i + 1], Q[j]) <= d(P[i], Q[j + 1]));
    const std::array<int, 3> t = advance_p ? std::array<int, 3>{P[i], P[i + 1], Q[j]} : std::array<int, 3>{P[i], Q[j + 1], Q[j]};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out.push_back(t);
    (advance_p ? i : j)++;
  }
}

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// A progress bar on stderr (when it is a terminal or asked for): one line rewritten in place.
class Progress {
 public:
  Progress(bool enabled, std::string stage, std::size_t total) : on_(enabled), stage_(std::move(stage)), total_(total) {}
  void step() {
    const std::size_t done = ++done_;
    if (!on_) return;
    std::lock_guard lock(mutex_);
    const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total_, 1));
    std::cerr << "\r" << stage_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
              << total_ << (done == total_ ? "\n" : "") << std::flush;
  }

 private:
  bool on_;
  std::string stage_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

}  // namespace

struct SolvesAhead::Impl {
  explicit Impl(int threads)
      : threads(threads), arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
  void solve(const std::string& path) {
    if (closing) return;
    SolvedPtr solved(new Solved);
    try {
      solved->text = read_text_file(path);
      solved->region = load_region_text(solved->text, path);
    } catch (const InputError&) {
      return;  // the sweep's own load reports it
    }
    try {
      solved->fast = solve_fast_candidate(solved->region);
    } catch (const InputError&) {
    }
    std::lock_guard lock(mutex);
    done[path] = std::move(solved);
  }
  const int threads;
  tbb::task_arena arena;
  tbb::task_group group;
  std::atomic<bool> closing{false};
  std::mutex mutex;
  std::map<std::string, SolvedPtr> done;  // by path
};

SolvesAhead::SolvesAhead(int threads) : impl_(std::make_unique<Impl>(threads)) {}

SolvesAhead::~SolvesAhead() {
  impl_->closing = true;
  impl_->arena.execute([&] {
    impl_->group.cancel();
    try {
      impl_->group.wait();
    } catch (...) {  // a solve's failure matters only to a sweep that takes it
    }
  });
}

void SolvesAhead::start(const std::string& path) {
  if (impl_->threads == 1) return;
  impl_->arena.execute([&] { impl_->group.run([impl = impl_.get(), path] { impl->solve(path); }); });
}

void SolvesAhead::finish() {
  impl_->arena.execute([&] { impl_->group.wait(); });
}

void SolvesAhead::SolvedDeleter::operator()(Solved* solved) const { delete solved; }

SolvesAhead::SolvedPtr SolvesAhead::take(const std::string& path) {
  SolvedPtr solved;
  {
    std::lock_guard lock(impl_->mutex);
    const auto it = impl_->done.find(path);
    if (it == impl_->done.end()) return nullptr;
    solved = std::move(it->second);
    impl_->done.erase(it);
  }
  return read_text_file(path) == solved->text ? std::move(solved) : nullptr;
}

GsmResult run_sweep(const std::string& dir, const SweepOptions& options) {
  Stopwatch clock;
  if (options.exact && !options.solve_exact)
    throw std::logic_error("run_sweep: exact mid-structures asked for, but no exact solver handed in");
  GsmResult out;
  out.exact = options.exact;
  out.leaf_measure = options.leaf_measure;
  out.slices_dir = dir;
  const Manifest manifest = read_manifest(dir);
  out.input = manifest.input;
  const TetMeshWithF tet = read_tet_mesh(manifest.tet_mesh);
  for (std::size_t k = 0; k < manifest.events.size(); ++k)
    for (int v : manifest.events[k].vertices)
      if (v < 0 || static_cast<std::size_t>(v) >= tet.mesh.points.size())
        throw InputError(manifest.directory + "/manifest.json: events[" + std::to_string(k) + "].vertices: vertex " +
                         std::to_string(v) + " is not in tet_mesh.ply (" + std::to_string(tet.mesh.points.size()) +
                         " vertices)");
  mesh::SurfaceMesh surface;
  {
    std::map<int, int> used;
    for (const auto& f : tet.mesh.boundary_faces) {
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const auto [it, fresh] = used.emplace(f[k], static_cast<int>(surface.points.size()));
        if (fresh) surface.points.push_back(tet.mesh.points[f[k]]);
        t[k] = it->second;
      }
      surface.triangles.push_back(t);
    }
  }
  // The sweep computes in the unit frame (as gsm slices does), so flow tolerances do not depend on size or position.
  const mesh::Similarity frame = mesh::unit_frame_of(tet.mesh.points);
  mesh::TetMesh unit = tet.mesh;
  for (auto& p : unit.points) p = frame.to_frame(p);
  const Stars stars(unit);
  // The flow tracer and the surface's distance tree are needed only once the mid-structures are built: they are made
  // beside them.
  const auto beside = options.threads == 1 ? std::launch::deferred : std::launch::async;
  std::future<mesh::FlowTracer> tracer_made = std::async(beside, [&] { return mesh::FlowTracer(unit, tet.f); });
  std::future<SurfaceDistance> distance_made = std::async(beside, [&] { return SurfaceDistance(surface); });
  out.timings.push_back({"read", clock.lap()});

  std::optional<tbb::global_control> limit;
  if (options.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
  const bool bar = options.progress || isatty(2);

  std::vector<Component> comps;
  std::vector<std::pair<int, int>> entry_of;  // (slice, component index) per Component
  for (const auto& s : manifest.slices)
    for (std::size_t k = 0; k < s.components.size(); ++k) {
      Component c;
      c.slice = s.index;
      c.id = s.components[k].id;
      c.prev = s.components[k].prev;
      c.next = s.components[k].next;
      comps.push_back(std::move(c));
      entry_of.push_back({s.index, static_cast<int>(k)});
    }
  if (options.solved_ahead && !options.exact) options.solved_ahead->finish();
  {
    Progress progress(bar, "mid-structures", comps.size());
    std::mutex error_mutex;
    std::string error;
    tbb::parallel_for(std::size_t(0), comps.size(), [&](std::size_t i) {
      const auto& slice = manifest.slices[entry_of[i].first];
      try {
        build_component(comps[i], slice.components[entry_of[i].second], slice, dir, unit, stars, frame, options);
      } catch (const InputError& e) {
        std::lock_guard lock(error_mutex);
        if (error.empty()) error = e.what();
      }
      progress.step();
    });
    if (!error.empty()) throw InputError(error);
  }
  const NearCircleCounts near_circles = smooth_near_circles(comps, manifest, unit, stars, frame);
  out.near_circle_axes = near_circles.axes;
  out.near_circle_points = near_circles.points;
  out.near_circle_runs = near_circles.runs;
  const mesh::FlowTracer tracer = tracer_made.get();
  out.timings.push_back({"midstructures", clock.lap()});

  int vertex_count = 0, edge_count = 0;
  for (auto& c : comps) {
    c.vertex_offset = vertex_count;
    c.edge_offset = edge_count;
    vertex_count += static_cast<int>(c.vertices.size());
    edge_count += static_cast<int>(c.edges.size());
  }
  std::vector<std::vector<int>> on_slice(manifest.slices.size());
  for (std::size_t i = 0; i < comps.size(); ++i) on_slice[comps[i].slice].push_back(static_cast<int>(i));

  // Consecutive slices are independent of each other once every mid-structure exists.
  struct PairResult {
    std::vector<Strip> strips;
    std::vector<std::array<int, 2>> segments;
    std::vector<Transition> transitions;
    std::vector<Unresolved> unresolved;
    std::size_t carried = 0, stalled = 0;
  };
  const std::size_t pairs = manifest.slices.size() - 1;
  std::vector<PairResult> per_pair(pairs);
  {
    Progress progress(bar, "matching", pairs);
    tbb::parallel_for(std::size_t(0), pairs, [&](std::size_t i) {
      PairResult& r = per_pair[i];
      const auto& A = on_slice[i];
      const auto& B = on_slice[i + 1];
      // Band components: A and B components joined by the manifest's links.
      std::map<int, int> slot;  // Component index -> local id
      for (int c : A) slot[c] = static_cast<int>(slot.size());
      for (int c : B) slot[c] = static_cast<int>(slot.size());
      UnionFind groups(slot.size());
      for (int a : A)
        for (int b : B)
          if (std::find(comps[a].next.begin(), comps[a].next.end(), comps[b].id) != comps[a].next.end())
            groups.join(slot[a], slot[b]);
      std::map<int, std::pair<std::vector<int>, std::vector<int>>> band;
      for (int a : A) band[groups.find(slot[a])].first.push_back(a);
      for (int b : B) band[groups.find(slot[b])].second.push_back(b);
      // Hole events of a band: a hole born from a point or closing to one is capped; one born or closed at a saddle,
      // a pinch of the boundary (gsm slices' critical kinds), leaves the tube its cycle sweeps open there.
      auto band_pinches = [&](const std::vector<int>& below, const std::vector<int>& above, int pair) {
        std::vector<Point3> pinches;
        auto ids_of = [&](const std::vector<int>& side) {
          std::set<int> ids;
          for (int c : side) ids.insert(comps[c].id);
          return ids;
        };
        const std::set<int> below_ids = ids_of(below), above_ids = ids_of(above);
        for (const auto& e : manifest.events) {
          if (e.below_slice != pair || (e.kind != "hole_born" && e.kind != "hole_closed")) continue;
          if (std::none_of(e.below.begin(), e.below.end(), [&](int id) { return below_ids.count(id); }) &&
              std::none_of(e.above.begin(), e.above.end(), [&](int id) { return above_ids.count(id); }))
            continue;
          std::vector<Point3> saddles;
          bool from_a_point = false;
          for (int v : e.vertices) {
            const auto kind = manifest.critical_kinds.find(v);
            if (kind == manifest.critical_kinds.end()) continue;
            if (kind->second == "hole_born" || kind->second == "hole_closed") from_a_point = true;
            else saddles.push_back(unit.points[v]);
          }
          if (!from_a_point) pinches.insert(pinches.end(), saddles.begin(), saddles.end());
        }
        return pinches;
      };
      const double target = manifest.slices[i + 1].value;
      const double budget = 50 * manifest.slices[i].epsilon / frame.scale;
      for (auto& [key, sides] : band) {
        if (sides.first.empty() || sides.second.empty()) continue;  // birth or death: sheets start or end
        BandMatcher matcher(comps, sides.first, sides.second, band_pinches(sides.first, sides.second, static_cast<int>(i)));
        matcher.carry(tracer, target, budget, r.carried, r.stalled);
        matcher.match(r.strips, r.segments, r.transitions, r.unresolved, static_cast<int>(i));
      }
      progress.step();
    });
  }
  std::vector<Strip> strips;
  std::vector<std::array<int, 2>> segments;
  for (auto& r : per_pair) {
    strips.insert(strips.end(), r.strips.begin(), r.strips.end());
    segments.insert(segments.end(), r.segments.begin(), r.segments.end());
    out.transitions.insert(out.transitions.end(), r.transitions.begin(), r.transitions.end());
    out.unresolved.insert(out.unresolved.end(), r.unresolved.begin(), r.unresolved.end());
    out.feet_carried += r.carried;
    out.feet_stalled += r.stalled;
  }
  for (const auto& e : manifest.events)
    out.transitions.push_back({e.kind, e.below_slice, e.below, e.above,
                               "component event recorded by gsm slices; matched per band component (Sec. 6.3)"});
  out.timings.push_back({"carry_and_match", clock.lap()});

  // Geometry: all vertices, strips triangulated, sheets as unions of strips that continue one edge one-to-one.
  std::vector<GsmVertex> vertices;
  vertices.reserve(vertex_count);
  for (const auto& c : comps) vertices.insert(vertices.end(), c.vertices.begin(), c.vertices.end());
  auto run = [&](const Piece& p) {
    const Component& c = comps[p.comp];
    if (p.edge < 0) return std::vector<int>{c.vertex_offset + c.nodes[p.node].vertex};
    std::vector<int> ids;
    const auto& poly = c.edges[p.edge].polyline;
    for (int k = p.i0;; k += p.i1 >= p.i0 ? 1 : -1) {
      ids.push_back(c.vertex_offset + poly[k]);
      if (k == p.i1) break;
    }
    return ids;
  };
  auto instance = [&](const Piece& p) { return comps[p.comp].edge_offset + p.edge; };
  auto is_full = [&](const Piece& p) {
    const int last = static_cast<int>(comps[p.comp].edges[p.edge].polyline.size()) - 1;
    return (p.i0 == 0 && p.i1 == last) || (p.i0 == last && p.i1 == 0);
  };
  // The two halves of a loop-to-loop match count as the one full strip they are.
  std::vector<int> forward(edge_count, 0), backward(edge_count, 0);
  for (const auto& s : strips) {
    if (s.loop_half == 2) continue;
    if (s.below.edge >= 0) ++forward[instance(s.below)];
    if (s.above.edge >= 0) ++backward[instance(s.above)];
  }
  // Each edge's only strip, full on one side at least: at a split an edge runs on as the full edge of one new
  // component, its far part left where the other component, a curve element, begins (kitten 25 -> 26); the same
  // event read the other way (kitten-2500's merge 28 -> 29) matches the two edges whole. Both are one sheet running
  // through.
  UnionFind sheet_of(edge_count);
  for (const auto& s : strips)
    if (s.below.edge >= 0 && s.above.edge >= 0 && (s.loop_half != 0 || is_full(s.below) || is_full(s.above)) &&
        forward[instance(s.below)] == 1 && backward[instance(s.above)] == 1)
      sheet_of.join(instance(s.below), instance(s.above));
  std::map<int, int> sheet_id;  // union-find root -> compact id, in order of first strip
  std::vector<std::array<int, 3>> triangles;
  // Two strips collapsing onto one stretch (a cycle closing over it) share the fans at its ends: one face each.
  std::set<std::array<int, 3>> made;
  int fills = 0;
  for (const auto& s : strips) {
    // Union-find roots are >= 0; each cell fill gets a key of its own below them.
    const int root = s.own_sheet ? -1 - fills++ : sheet_of.find(s.above.edge >= 0 ? instance(s.above) : instance(s.below));
    const auto [it, fresh] = sheet_id.emplace(root, static_cast<int>(sheet_id.size()));
    if (fresh) out.sheets.push_back({it->second, comps[s.below.comp].slice, comps[s.above.comp].slice, 0, 0, {}, {}});
    Sheet& sheet = out.sheets[it->second];
    sheet.first_slice = std::min(sheet.first_slice, comps[s.below.comp].slice);
    sheet.last_slice = std::max(sheet.last_slice, comps[s.above.comp].slice);
    triangles.clear();
    zipper(run(s.below), run(s.above), vertices, triangles);
    for (const auto& t : triangles) {
      std::array<int, 3> key = t;
      std::sort(key.begin(), key.end());
      if (made.insert(key).second) out.faces.push_back({t, it->second});
    }
  }
  // A sheet is connected through its edges: strips of one edge track that touch only at a vertex (partial matches
  // from both ends of an edge) are separate sheets.
  {
    UnionFind pieces(out.faces.size());
    std::map<std::array<int, 3>, int> first_with;  // (sheet, edge) -> a face
    for (std::size_t k = 0; k < out.faces.size(); ++k)
      for (int e = 0; e < 3; ++e) {
        const int a = out.faces[k].vertices[e], b = out.faces[k].vertices[(e + 1) % 3];
        const auto [it, fresh] = first_with.emplace(std::array<int, 3>{out.faces[k].sheet, std::min(a, b), std::max(a, b)},
                                                    static_cast<int>(k));
        if (!fresh) pieces.join(static_cast<int>(k), it->second);
      }
    std::map<int, int> renumber;
    out.sheets.clear();
    for (std::size_t k = 0; k < out.faces.size(); ++k) {
      const auto [it, fresh] = renumber.emplace(pieces.find(static_cast<int>(k)), static_cast<int>(renumber.size()));
      GsmFace& f = out.faces[k];
      f.sheet = it->second;
      if (fresh) out.sheets.push_back({f.sheet, vertices[f.vertices[0]].slice, vertices[f.vertices[0]].slice, 0, 0, {}, {}});
      for (int v : f.vertices) {
        out.sheets[f.sheet].first_slice = std::min(out.sheets[f.sheet].first_slice, vertices[v].slice);
        out.sheets[f.sheet].last_slice = std::max(out.sheets[f.sheet].last_slice, vertices[v].slice);
      }
    }
  }

  // Curve elements: chains of segments through vertices on exactly two segments.
  {
    std::map<int, int> degree;
    for (const auto& s : segments) ++degree[s[0]], ++degree[s[1]];
    UnionFind chain(segments.size());
    std::map<int, int> first_at;
    for (std::size_t k = 0; k < segments.size(); ++k)
      for (int v : segments[k]) {
        if (degree[v] != 2) continue;
        const auto [it, fresh] = first_at.emplace(v, static_cast<int>(k));
        if (!fresh) chain.join(static_cast<int>(k), it->second);
      }
    std::map<int, int> curve_id;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const auto [it, fresh] = curve_id.emplace(chain.find(static_cast<int>(k)), static_cast<int>(out.curves.size()));
      const int s0 = vertices[segments[k][0]].slice, s1 = vertices[segments[k][1]].slice;
      if (fresh) out.curves.push_back({it->second, {}, s0, s1, 0});
      CurveElement& c = out.curves[it->second];
      c.segments.push_back(segments[k]);
      c.first_slice = std::min(c.first_slice, s0);
      c.last_slice = std::max(c.last_slice, s1);
    }
  }

  // Keep only the vertices a face or a curve uses, in mesh space.
  std::vector<int> new_id(vertices.size(), -1);
  auto keep = [&](int& v) {
    if (new_id[v] < 0) {
      new_id[v] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(vertices[v]);
      out.vertices.back().point = frame.to_mesh(vertices[v].point);
    }
    v = new_id[v];
  };
  for (auto& f : out.faces)
    for (int& v : f.vertices) keep(v);
  for (auto& c : out.curves)
    for (auto& s : c.segments)
      for (int& v : s) keep(v);
  out.timings.push_back({"geometry", clock.lap()});

  std::vector<Point3> points;
  for (const auto& v : out.vertices) points.push_back(v.point);
  const std::vector<double> radii = distance_made.get().distances(points);
  for (std::size_t k = 0; k < radii.size(); ++k) out.vertices[k].radius = radii[k];
  out.timings.push_back({"radius", clock.lap()});
  for (auto& f : out.faces) {
    const auto& V = out.vertices;
    out.sheets[f.sheet].area += triangle_area(V[f.vertices[0]].point, V[f.vertices[1]].point, V[f.vertices[2]].point);
    ++out.sheets[f.sheet].faces;
  }
  for (auto& c : out.curves)
    for (const auto& s : c.segments) c.length += distance(out.vertices[s[0]].point, out.vertices[s[1]].point);
  {
    std::vector<std::set<int>> sheets_at(out.vertices.size()), curves_at(out.vertices.size());
    for (const auto& f : out.faces)
      for (int v : f.vertices) sheets_at[v].insert(f.sheet);
    for (const auto& c : out.curves)
      for (const auto& s : c.segments)
        for (int v : s) curves_at[v].insert(c.id);
    std::vector<std::set<int>> neighbours(out.sheets.size()), curves(out.sheets.size());
    for (std::size_t v = 0; v < out.vertices.size(); ++v)
      for (int a : sheets_at[v]) {
        for (int b : sheets_at[v])
          if (a != b) neighbours[a].insert(b);
        curves[a].insert(curves_at[v].begin(), curves_at[v].end());
      }
    for (std::size_t k = 0; k < out.sheets.size(); ++k) {
      out.sheets[k].neighbours.assign(neighbours[k].begin(), neighbours[k].end());
      out.sheets[k].curves.assign(curves[k].begin(), curves[k].end());
    }
  }
  {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const auto& p : surface.points)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    out.diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    // At most reconstruction_samples surface vertices, evenly strided: the exact union distance costs a scan of
    // every ball within the best distance plus the largest radius per sample.
    std::vector<Point3> samples;
    const std::size_t stride = (surface.points.size() + reconstruction_samples - 1) / reconstruction_samples;
    for (std::size_t k = 0; k < surface.points.size(); k += std::max<std::size_t>(stride, 1)) samples.push_back(surface.points[k]);
    out.reconstruction_samples = samples.size();
    out.reconstruction_error = distance_to_ball_union(samples, points, radii) / out.diagonal;
  }
  for (std::size_t s = 0; s < manifest.slices.size(); ++s) {
    SliceStatus status{static_cast<int>(s), manifest.slices[s].value, {}};
    for (int c : on_slice[s]) status.components.push_back(comps[c].status);
    out.slices.push_back(std::move(status));
  }
  out.timings.push_back({"reconstruction_error", clock.lap()});
  out.surface = std::move(surface);
  return out;
}

long euler_characteristic(const GsmResult& gsm) {
  std::set<std::pair<int, int>> edges;
  auto add = [&](int a, int b) { edges.insert({std::min(a, b), std::max(a, b)}); };
  for (const auto& f : gsm.faces)
    for (int k = 0; k < 3; ++k) add(f.vertices[k], f.vertices[(k + 1) % 3]);
  for (const auto& c : gsm.curves)
    for (const auto& s : c.segments) add(s[0], s[1]);
  return static_cast<long>(gsm.vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(gsm.faces.size());
}

}  // namespace gsm::sweep
