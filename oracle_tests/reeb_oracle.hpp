#pragma once
// Test-side oracle, independent of robust/mesh: the Reeb graph of f on the tet mesh a `gsm slices` run wrote
// (tet_mesh.ply), restricted to the range of its first and last slice, and the graph of its slice components and
// links (manifest prev/next), both with degree-2 nodes contracted, as labelled edge multisets for comparison.
//
// Reeb graph from all vertices: vertices ordered by (f, id) (ranks). A vertex can only be a Reeb node when the
// neighbours below it or above it fall into other than one group, grouped by the edges among its neighbours (its
// link graph). Between two consecutive such candidates the level's components are constant: they are the
// components of the tets whose rank range meets that open interval, joined across faces whose range meets it (all
// exact integer comparisons). At a candidate v, the arcs just below and just above that lie in v's component of
// the interval from the previous to the next candidate end at v; every other component there holds one arc below
// and one above, the same arc passing by.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace gsm::testing {

struct TetMeshFile {
  std::vector<std::array<double, 3>> points;
  std::vector<double> f;
  std::vector<std::array<int, 4>> tets;
};

// "v<index>", appended rather than concatenated: GCC 12 warns falsely (-Wrestrict, GCC bug 105329) on
// "literal" + std::string&& here.
inline std::string vertex_label(int v) {
  std::string label = "v";
  label += std::to_string(v);
  return label;
}

inline TetMeshFile read_tet_mesh_ply(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot open " << path.string());
  std::string line;
  std::size_t nv = 0, nt = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string a, b;
    std::size_t n = 0;
    if (s >> a >> b >> n && a == "element") (b == "vertex" ? nv : nt) = n;
  }
  TetMeshFile m;
  m.points.resize(nv);
  m.f.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) in >> m.points[i][0] >> m.points[i][1] >> m.points[i][2] >> m.f[i];
  m.tets.resize(nt);
  for (auto& t : m.tets) {
    int four = 0;
    in >> four >> t[0] >> t[1] >> t[2] >> t[3];
    REQUIRE(four == 4);
  }
  REQUIRE_MESSAGE(in, "truncated " << path.string());
  return m;
}

// A graph as a multiset of edges between labels ("v123" for a critical vertex, "bottom"/"top" for the components
// of the first and last slice), after contracting every node of degree 2.
struct LabelledGraph {
  std::multiset<std::pair<std::string, std::string>> edges;
  int nodes = 0, components = 0;
  int cycles() const { return static_cast<int>(edges.size()) - nodes + components; }
};

class GraphBuilder {
 public:
  int add_node(std::string label) {
    labels_.push_back(std::move(label));
    return static_cast<int>(labels_.size()) - 1;
  }
  void add_edge(int a, int b) { edges_.push_back({a, b}); }
  LabelledGraph contracted() const {
    std::vector<std::pair<int, int>> edges = edges_;
    std::vector<char> alive(edges.size(), 1), gone(labels_.size(), 0);
    std::vector<std::vector<int>> incident(labels_.size());
    for (std::size_t e = 0; e < edges.size(); ++e) incident[edges[e].first].push_back(e), incident[edges[e].second].push_back(e);
    for (std::size_t x = 0; x < labels_.size(); ++x) {
      std::vector<int> live;
      for (int e : incident[x])
        if (alive[e]) live.push_back(e);
      if (live.size() != 2 || live[0] == live[1]) continue;
      const int a = edges[live[0]].first == static_cast<int>(x) ? edges[live[0]].second : edges[live[0]].first;
      const int b = edges[live[1]].first == static_cast<int>(x) ? edges[live[1]].second : edges[live[1]].first;
      alive[live[0]] = alive[live[1]] = 0;
      gone[x] = 1;
      edges.push_back({a, b});
      alive.push_back(1);
      incident[a].push_back(static_cast<int>(edges.size()) - 1);
      incident[b].push_back(static_cast<int>(edges.size()) - 1);
    }
    LabelledGraph g;
    std::vector<int> parent(labels_.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (!alive[e]) continue;
      auto [a, b] = edges[e];
      parent[find(a)] = find(b);
      g.edges.insert(std::minmax(labels_[a], labels_[b]));
    }
    for (std::size_t x = 0; x < labels_.size(); ++x)
      if (!gone[x]) ++g.nodes, g.components += find(static_cast<int>(x)) == static_cast<int>(x);
    return g;
  }

 private:
  std::vector<std::string> labels_;
  std::vector<std::pair<int, int>> edges_;
};

// The Reeb graph of f restricted to [lo, hi] (the first and last slice levels).
inline LabelledGraph reeb_graph(const TetMeshFile& m, double lo, double hi) {
  const int n = static_cast<int>(m.f.size()), nt = static_cast<int>(m.tets.size());
  std::vector<int> order(n), rank(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return m.f[a] < m.f[b] || (m.f[a] == m.f[b] && a < b); });
  for (int i = 0; i < n; ++i) rank[order[i]] = i;
  // Rank positions of the two levels: vertices with f >= level count as above it (as the slicer does).
  const double bottom = (std::lower_bound(order.begin(), order.end(), lo, [&](int v, double x) { return m.f[v] < x; }) - order.begin()) - 0.5;
  const double top = (std::lower_bound(order.begin(), order.end(), hi, [&](int v, double x) { return m.f[v] < x; }) - order.begin()) - 0.5;

  // Link graphs: every tet gives each of its corners the three edges of the opposite triangle.
  std::vector<std::vector<std::pair<int, int>>> link_edges(n);
  for (const auto& t : m.tets)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          if (i != k && j != k) link_edges[t[k]].push_back({t[i], t[j]});
  std::vector<int> candidates;
  for (int v = 0; v < n; ++v) {
    if (!(rank[v] > bottom && rank[v] < top)) continue;
    std::map<int, int> group;
    for (const auto& [a, b] : link_edges[v]) group[a] = a, group[b] = b;
    auto find = [&](int x) {
      while (group[x] != x) x = group[x] = group[group[x]];
      return x;
    };
    for (const auto& [a, b] : link_edges[v])
      if ((rank[a] < rank[v]) == (rank[b] < rank[v])) group[find(a)] = find(b);
    int below = 0, above = 0;
    for (const auto& [w, g] : group)
      if (find(w) == w) (rank[w] < rank[v] ? below : above)++;
    if (below != 1 || above != 1) candidates.push_back(v);
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return rank[a] < rank[b]; });

  std::vector<std::array<int, 4>> tet_ranks(nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) tet_ranks[t][k] = rank[m.tets[t][k]];
  // Face neighbours through sorted vertex triples.
  std::map<std::array<int, 3>, std::vector<int>> faces;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> key;
      for (int j = 0, q = 0; j < 4; ++j)
        if (j != k) key[q++] = m.tets[t][j];
      std::sort(key.begin(), key.end());
      faces[key].push_back(t);
    }
  std::vector<std::array<int, 2>> face_pairs;  // the two tets of an interior face
  std::vector<std::pair<int, int>> face_range;  // the face's smallest and largest rank
  for (const auto& [key, ts] : faces)
    if (ts.size() == 2) {
      face_pairs.push_back({ts[0], ts[1]});
      face_range.push_back({std::min({rank[key[0]], rank[key[1]], rank[key[2]]}), std::max({rank[key[0]], rank[key[1]], rank[key[2]]})});
    }
  // Components of the open rank interval (a, b): per tet, its component or -1.
  auto interval_components = [&](double a, double b) {
    std::vector<int> parent(nt, -1);
    for (int t = 0; t < nt; ++t) {
      const auto& r = tet_ranks[t];
      if (*std::min_element(r.begin(), r.end()) < b && *std::max_element(r.begin(), r.end()) > a) parent[t] = t;
    }
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    for (std::size_t i = 0; i < face_pairs.size(); ++i) {
      const int s = face_pairs[i][0], t = face_pairs[i][1];
      if (parent[s] < 0 || parent[t] < 0) continue;
      if (face_range[i].first < b && face_range[i].second > a) parent[find(s)] = find(t);
    }
    for (int t = 0; t < nt; ++t)
      if (parent[t] >= 0) parent[t] = find(t);
    return parent;
  };
  std::vector<double> cuts{bottom};
  for (int v : candidates) cuts.push_back(rank[v]);
  cuts.push_back(top);
  // Slab s lies between cuts[s] and cuts[s + 1]; its arcs are its components (named by their root tet).
  std::vector<std::vector<int>> slab(cuts.size() - 1);
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) slab[s] = interval_components(cuts[s], cuts[s + 1]);
  auto arcs_of = [&](std::size_t s) {
    std::set<int> roots;
    for (int r : slab[s])
      if (r >= 0) roots.insert(r);
    return roots;
  };
  GraphBuilder graph;
  // The node an arc currently hangs from, per root of the slab below the next cut.
  std::map<int, int> lower_end;
  for (int r : arcs_of(0)) lower_end[r] = graph.add_node("bottom");
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const int v = candidates[c];
    const std::vector<int> around = interval_components(cuts[c], cuts[c + 2]);
    int v_component = -1;
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
        if (m.tets[t][k] == v) v_component = around[t];
    const int node = graph.add_node(vertex_label(v));
    std::map<int, int> next_lower_end;
    std::map<int, std::vector<int>> below_in, above_in;  // component of `around` -> arcs below / above
    for (const auto& [r, end] : lower_end) below_in[around[r]].push_back(r);
    for (int r : arcs_of(c + 1)) above_in[around[r]].push_back(r);
    for (const auto& [comp, rs] : below_in)
      if (comp == v_component)
        for (int r : rs) graph.add_edge(lower_end.at(r), node);
    for (const auto& [comp, rs] : above_in) {
      if (comp == v_component) {
        for (int r : rs) next_lower_end[r] = node;
      } else {
        REQUIRE_MESSAGE(rs.size() == 1, "an arc passing vertex " << v << " is not one arc above");
        REQUIRE_MESSAGE(below_in[comp].size() == 1, "an arc passing vertex " << v << " is not one arc below");
        next_lower_end[rs[0]] = lower_end.at(below_in[comp][0]);
      }
    }
    lower_end = std::move(next_lower_end);
  }
  for (const auto& [r, end] : lower_end) graph.add_edge(end, graph.add_node("top"));
  return graph.contracted();
}

// The graph of the manifest's slice components and their prev/next links, nodes labelled by the critical vertex of
// the event they take part in (the component before a split or death, after a merge or birth), with a "bottom" /
// "top" leaf hung below each first-slice and above each last-slice component, and contracted like the Reeb graph.
inline LabelledGraph slice_graph(const nlohmann::json& manifest) {
  const auto& slices = manifest["slices"];
  std::map<std::pair<int, int>, std::string> label;  // (slice, id) -> label
  for (const auto& e : manifest["events"]) {
    const std::string kind = e["kind"];
    if (kind != "split" && kind != "merge" && kind != "birth" && kind != "death") continue;
    REQUIRE_MESSAGE(e["vertices"].size() == 1, "event without exactly one critical vertex: " << e.dump());
    const int i = e["between"][0];
    const std::string v = vertex_label(e["vertices"][0].get<int>());
    if (kind == "split" || kind == "death") label[{i, e["below"][0].get<int>()}] = v;
    else label[{i + 1, e["above"][0].get<int>()}] = v;
  }
  GraphBuilder graph;
  std::map<std::pair<int, int>, int> node;
  const int last = static_cast<int>(slices.size()) - 1;
  for (int i = 0; i <= last; ++i)
    for (const auto& c : slices[i]["components"]) {
      const int id = c["id"];
      const int x = node[{i, id}] = graph.add_node(label.count({i, id}) ? label.at({i, id}) : "chain");
      // The first and last slices end the range as leaves of their own, as in reeb_graph.
      if (i == 0) graph.add_edge(graph.add_node("bottom"), x);
      if (i == last) graph.add_edge(x, graph.add_node("top"));
    }
  for (int i = 0; i < last; ++i)
    for (const auto& c : slices[i]["components"])
      for (const auto& next : c["next"]) graph.add_edge(node.at({i, c["id"].get<int>()}), node.at({i + 1, next.get<int>()}));
  return graph.contracted();
}

}  // namespace gsm::testing
