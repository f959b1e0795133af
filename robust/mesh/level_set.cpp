#include "robust/mesh/level_set.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace gsm::mesh {

SliceMesh level_set(const TetMesh& mesh, const std::vector<double>& f, double c) {
  SliceMesh out;
  const std::uint64_t n = mesh.points.size();
  std::unordered_map<std::uint64_t, int> vertex_of_edge;
  // Crossing point on edge (lo, hi) with f[lo] < c <= f[hi], computed from the lower end so it is the same
  // from every tet sharing the edge.
  auto vertex = [&](int a, int b) {
    const int lo = f[a] < c ? a : b, hi = lo == a ? b : a;
    const std::uint64_t key = std::uint64_t(std::min(a, b)) * n + std::uint64_t(std::max(a, b));
    auto [it, inserted] = vertex_of_edge.try_emplace(key, static_cast<int>(out.points.size()));
    if (inserted) {
      const double t = (c - f[lo]) / (f[hi] - f[lo]);
      const auto &p = mesh.points[lo], &q = mesh.points[hi];
      out.points.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
      out.edges.push_back({lo, hi});
    }
    return it->second;
  };
  for (std::size_t tet_id = 0; tet_id < mesh.tets.size(); ++tet_id) {
    const auto& tet = mesh.tets[tet_id];
    // Order the corners as (above..., below...) by an even permutation of the positive tet, so the output
    // orientation follows from the tet's (see docs/slices.md: the normal points towards increasing f).
    std::array<int, 4> order;
    int above = 0;
    for (int k = 0; k < 4; ++k)
      if (f[tet[k]] >= c) order[above++] = k;
    if (above == 0 || above == 4) continue;
    for (int k = 0, j = above; k < 4; ++k)
      if (f[tet[k]] < c) order[j++] = k;
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inversions += order[i] > order[j];
    // Restore even parity by swapping two corners on the same side.
    if (inversions % 2) {
      if (above == 3) std::swap(order[0], order[1]);
      else std::swap(order[2], order[3]);
    }
    const int a = tet[order[0]], b = tet[order[1]], cc = tet[order[2]], d = tet[order[3]];
    if (above == 1) {
      out.triangles.push_back({vertex(a, b), vertex(a, d), vertex(a, cc)});
    } else if (above == 3) {
      // d is the only corner below; (d, a, cc, b) is an even ordering starting at it, so as in the case above
      // (with the roles of the sides exchanged) the triangle faces away from d.
      out.triangles.push_back({vertex(d, a), vertex(d, cc), vertex(d, b)});
    } else {
      // a, b above; cc, d below. Quad (ac, bc, bd, ad) faces towards increasing f; split on the shorter diagonal.
      const int q0 = vertex(a, cc), q1 = vertex(b, cc), q2 = vertex(b, d), q3 = vertex(a, d);
      auto dist2 = [&](int i, int j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += (out.points[i][k] - out.points[j][k]) * (out.points[i][k] - out.points[j][k]);
        return s;
      };
      if (dist2(q0, q2) <= dist2(q1, q3)) {
        out.triangles.push_back({q0, q1, q2});
        out.triangles.push_back({q0, q2, q3});
      } else {
        out.triangles.push_back({q0, q1, q3});
        out.triangles.push_back({q1, q2, q3});
      }
    }
    out.tets.resize(out.triangles.size(), static_cast<int>(tet_id));
  }
  return out;
}

std::vector<SliceComponent> split_components(const SliceMesh& slice) {
  const int nv = static_cast<int>(slice.points.size());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : slice.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::map<int, int> component_of_root;  // ordered: components come out in a deterministic order
  std::vector<int> local(nv, -1);
  std::vector<SliceComponent> comps;
  for (int v = 0; v < nv; ++v) {
    const int r = root(v);
    auto [it, inserted] = component_of_root.try_emplace(r, static_cast<int>(comps.size()));
    if (inserted) comps.emplace_back();
    auto& m = comps[it->second].mesh;
    local[v] = static_cast<int>(m.points.size());
    m.points.push_back(slice.points[v]);
    if (!slice.edges.empty()) m.edges.push_back(slice.edges[v]);
  }
  for (std::size_t i = 0; i < slice.triangles.size(); ++i) {
    const auto& t = slice.triangles[i];
    auto& m = comps[component_of_root[root(t[0])]].mesh;
    m.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
    if (!slice.tets.empty()) m.tets.push_back(slice.tets[i]);
  }

  for (auto& comp : comps) {
    const auto& m = comp.mesh;
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        if (++directed[{t[k], t[(k + 1) % 3]}] > 1) throw std::logic_error("slice component is not consistently oriented");
    std::size_t undirected = 0;
    std::unordered_map<int, int> boundary_next;
    for (const auto& [e, count] : directed) {
      const bool has_twin = directed.count({e.second, e.first}) > 0;
      undirected += has_twin ? (e.first < e.second) : 1;
      if (!has_twin && !boundary_next.emplace(e.first, e.second).second)
        throw std::logic_error("slice component has a boundary vertex with two boundary edges");
    }
    std::unordered_map<int, char> visited;
    for (const auto& [start, next] : boundary_next) {
      if (visited[start]) continue;
      std::vector<int> loop;
      int v = start;
      do {
        visited[v] = 1;
        loop.push_back(v);
        const auto it = boundary_next.find(v);
        if (it == boundary_next.end()) throw std::logic_error("slice boundary is not closed");
        v = it->second;
      } while (v != start);
      comp.boundary_loops.push_back(std::move(loop));
    }
    const long chi = long(m.points.size()) - long(undirected) + long(m.triangles.size());
    comp.genus = static_cast<int>((2 - long(comp.boundary_loops.size()) - chi) / 2);
  }
  return comps;
}

}  // namespace gsm::mesh
