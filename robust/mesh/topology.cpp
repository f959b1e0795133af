#include "robust/mesh/topology.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

#include "robust/mesh/union_find.hpp"

namespace gsm::mesh {
namespace {

// Components of the link vertices in `chosen`, through the given link edges.
int count_components(const std::vector<int>& link_vertices, const std::vector<char>& chosen,
                     const std::vector<std::pair<int, int>>& edges) {
  std::vector<int> parent(link_vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(link_vertices.begin(), link_vertices.end(), v) - link_vertices.begin());
  };
  int count = 0;
  for (std::size_t i = 0; i < link_vertices.size(); ++i) count += chosen[i];
  for (const auto& [a, b] : edges) {
    const int i = local(a), j = local(b);
    if (!chosen[i] || !chosen[j]) continue;
    const int ri = find(i), rj = find(j);
    if (ri != rj) parent[ri] = rj, --count;
  }
  return count;
}

}  // namespace

bool changes_components_or_holes(const std::string& kind) { return kind != "genus" && kind != "regular"; }

std::vector<CriticalVertex> critical_vertices(const TetMesh& mesh, const std::vector<double>& f) {
  const int n = static_cast<int>(mesh.points.size());
  auto below = [&](int w, int v) { return f[w] < f[v] || (f[w] == f[v] && w < v); };
  // Link triangles of every vertex: the face of each of its tets opposite it.
  std::vector<int> offset(n + 1, 0);
  for (const auto& t : mesh.tets)
    for (int v : t) ++offset[v + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  std::vector<std::array<int, 3>> link(offset[n]);
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (const auto& t : mesh.tets)
      for (int k = 0; k < 4; ++k) {
        std::array<int, 3> tri;
        for (int j = 0, m = 0; j < 4; ++j)
          if (j != k) tri[m++] = t[j];
        link[fill[t[k]]++] = tri;
      }
  }
  // Each vertex by its own link: chunks of vertices in parallel, each with its own scratch, joined in order.
  constexpr int chunk = 1024;
  std::vector<std::vector<CriticalVertex>> found((n + chunk - 1) / chunk);
  tbb::parallel_for(std::size_t(0), found.size(), [&](std::size_t part) {
    std::vector<int> vertices;
    std::vector<std::pair<int, int>> edges, circle;
    std::vector<char> lower, upper;
    for (int v = static_cast<int>(part) * chunk; v < std::min(n, static_cast<int>(part + 1) * chunk); ++v) {
      vertices.clear();
      edges.clear();
      for (int i = offset[v]; i < offset[v + 1]; ++i)
        for (int k = 0; k < 3; ++k) {
          const int a = link[i][k], b = link[i][(k + 1) % 3];
          vertices.push_back(a);
          edges.push_back({std::min(a, b), std::max(a, b)});
        }
      std::sort(vertices.begin(), vertices.end());
      vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
      std::sort(edges.begin(), edges.end());
      // A link edge in one link triangle only lies on the link's boundary: the surface's circle around a boundary v.
      circle.clear();
      for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        if (j - i == 1) circle.push_back(edges[i]);
        i = j;
      }
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      lower.assign(vertices.size(), 0);
      upper.assign(vertices.size(), 0);
      for (std::size_t i = 0; i < vertices.size(); ++i) (below(vertices[i], v) ? lower : upper)[i] = 1;
      CriticalVertex c;
      c.vertex = v;
      c.value = f[v];
      c.boundary = !circle.empty();
      c.lower_components = count_components(vertices, lower, edges);
      c.upper_components = count_components(vertices, upper, edges);
      if (c.lower_components == 0) c.kind = "minimum";
      else if (c.upper_components == 0) c.kind = "maximum";
      else if (c.lower_components >= 2 && c.upper_components >= 2) c.kind = "merge_split";
      else if (c.lower_components >= 2) c.kind = "merge";
      else if (c.upper_components >= 2) c.kind = "split";
      else if (c.boundary) {
        std::vector<char> on_circle(vertices.size(), 0);
        for (const auto& [a, b] : circle)
          for (int w : {a, b}) on_circle[std::lower_bound(vertices.begin(), vertices.end(), w) - vertices.begin()] = 1;
        std::vector<char> lower_on_circle(vertices.size()), upper_on_circle(vertices.size());
        for (std::size_t i = 0; i < vertices.size(); ++i)
          lower_on_circle[i] = lower[i] && on_circle[i], upper_on_circle[i] = upper[i] && on_circle[i];
        const int lower_arcs = count_components(vertices, lower_on_circle, circle);
        const int upper_arcs = count_components(vertices, upper_on_circle, circle);
        if (lower_arcs == 0) c.kind = "hole_born";
        else if (upper_arcs == 0) c.kind = "hole_closed";
        else if (lower_arcs >= 2) c.kind = "boundary_saddle";
      } else {
        // Connected lower link on the link sphere: regular exactly when it is a disk (Euler characteristic 1).
        long chi = 0;
        for (std::size_t i = 0; i < vertices.size(); ++i) chi += lower[i];
        auto is_lower = [&](int w) { return below(w, v); };
        for (const auto& [a, b] : edges) chi -= is_lower(a) && is_lower(b);
        for (int i = offset[v]; i < offset[v + 1]; ++i)
          chi += is_lower(link[i][0]) && is_lower(link[i][1]) && is_lower(link[i][2]);
        if (chi != 1) c.kind = "genus";
      }
      if (!c.kind.empty()) found[part].push_back(c);
    }
  });
  std::vector<CriticalVertex> out;
  for (const auto& part : found) out.insert(out.end(), part.begin(), part.end());
  std::sort(out.begin(), out.end(), [&](const CriticalVertex& a, const CriticalVertex& b) { return below(a.vertex, b.vertex); });
  return out;
}

std::vector<int> band_components(const TetMesh& mesh, const std::vector<double>& f,
                                 const std::vector<std::array<int, 4>>& neighbours, double lo, double hi) {
  const int count = static_cast<int>(mesh.tets.size());
  auto meets = [&](double a, double b) { return b >= lo && a <= hi; };  // [a, b] meets [lo, hi]
  std::vector<char> inside(count, 0);
  for (int t = 0; t < count; ++t) {
    const auto& v = mesh.tets[t];
    inside[t] = meets(std::min({f[v[0]], f[v[1]], f[v[2]], f[v[3]]}), std::max({f[v[0]], f[v[1]], f[v[2]], f[v[3]]}));
  }
  UnionFind sets(count);
  for (int t = 0; t < count; ++t) {
    if (!inside[t]) continue;
    const auto& v = mesh.tets[t];
    for (int k = 0; k < 4; ++k) {
      const int u = neighbours[t][k];
      if (u < t || !inside[u]) continue;
      double a = INFINITY, b = -INFINITY;
      for (int j = 0; j < 4; ++j)
        if (j != k) a = std::min(a, f[v[j]]), b = std::max(b, f[v[j]]);
      if (meets(a, b)) sets.join(t, u);
    }
  }
  std::vector<int> id(count, -1), id_of_root(count, -1);
  int next = 0;
  for (int t = 0; t < count; ++t) {
    if (!inside[t]) continue;
    int& r = id_of_root[sets.find(t)];
    if (r < 0) r = next++;
    id[t] = r;
  }
  return id;
}

}  // namespace gsm::mesh
