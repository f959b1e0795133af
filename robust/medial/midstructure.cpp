#include "robust/medial/midstructure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"

namespace gsm {

namespace {

using Samples = std::vector<std::array<double, 5>>;
using SampleCurves = std::vector<std::array<int, 2>>;

double polyline_length(const Samples& s) {
  double l = 0;
  for (std::size_t i = 1; i < s.size(); ++i) l += std::hypot(s[i][0] - s[i - 1][0], s[i][1] - s[i - 1][1]);
  return l;
}

// At a sample: the radius in ε's units.
double scaled_radius(const std::array<double, 5>& s, const LengthScale& scale) {
  return scale ? s[2] * scale({s[0], s[1]}) : s[2];
}
// An edge's length in ε's units: its samples in 32 runs of about equal length, each scaled at its middle sample
// (the scale varies over the slice, not from sample to sample; a traced edge has a thousand samples).
double measured_length(const Samples& s, const LengthScale& scale) {
  if (!scale || s.size() < 2) return polyline_length(s);
  std::vector<double> segment(s.size());
  double total = 0;  // as polyline_length sums it
  for (std::size_t i = 1; i < s.size(); ++i) total += segment[i] = std::hypot(s[i][0] - s[i - 1][0], s[i][1] - s[i - 1][1]);
  double l = 0, run = 0;
  std::size_t start = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    run += segment[i];
    if (run < total / 32 && i + 1 < s.size()) continue;
    const auto& middle = s[(start + i) / 2];
    l += run * scale({middle[0], middle[1]});
    run = 0;
    start = i;
  }
  return l;
}

struct Graph {
  LengthScale length_scale;
  std::vector<MidNode> nodes;
  std::vector<bool> alive_node;
  std::vector<MidEdge> edges;
  std::vector<std::pair<std::size_t, std::size_t>> ends;  // node indices of each edge
  std::vector<bool> alive_edge;
  // Cycles are measured on the graph before contraction: each edge's ends at the nodes it was first attached to
  // (a node contracted into another keeps its place), and the contracted edges between theirs. So one hole's short
  // cycle contracted leaves a neighbouring hole's long cycle, which shared an edge with it, its full length.
  std::vector<std::pair<std::size_t, std::size_t>> attached;
  std::vector<double> detour;  // per edge: the contracted edges it runs through where a node was merged away on it
  struct Contracted {
    std::size_t a, b;
    double length;
  };
  std::vector<Contracted> contracted;

  std::vector<std::size_t> incident(std::size_t node) const {
    std::vector<std::size_t> out;
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (alive_edge[e] && (ends[e].first == node || ends[e].second == node)) out.push_back(e);
    return out;
  }
  // Samples of edge e (and their feet's curves) oriented to start at `node`.
  std::pair<Samples, SampleCurves> oriented(std::size_t e, std::size_t node) const {
    Samples s = edges[e].samples;
    SampleCurves c = edges[e].curves;
    if (ends[e].first != node) std::reverse(s.begin(), s.end()), std::reverse(c.begin(), c.end());
    return {s, c};
  }
  std::size_t other(std::size_t e, std::size_t node) const { return ends[e].first == node ? ends[e].second : ends[e].first; }
  // Edge ends at the node: a loop (an edge from the node to itself, a cycle of one edge) counts twice.
  std::size_t degree(std::size_t node) const {
    std::size_t d = 0;
    for (std::size_t e : incident(node)) d += ends[e].first == ends[e].second ? 2 : 1;
    return d;
  }
  // Whether the alive edges close a cycle (union-find over the nodes).
  bool has_cycle() const {
    std::vector<std::size_t> parent(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) parent[n] = n;
    auto root = [&](std::size_t n) {
      while (parent[n] != n) n = parent[n] = parent[parent[n]];
      return n;
    };
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (!alive_edge[e]) continue;
      const std::size_t a = root(ends[e].first), b = root(ends[e].second);
      if (a == b) return true;
      parent[a] = b;
    }
    return false;
  }
  // Shortest path between two nodes (as attached) over the contracted edges and, when `alive_too`, the alive ones
  // but `skip`; infinite when there is none.
  double distance(std::size_t from, std::size_t to, bool alive_too, std::size_t skip) const {
    std::vector<double> dist(nodes.size(), INFINITY);
    std::vector<bool> done(nodes.size(), false);
    dist[from] = 0;
    auto relax = [&](std::size_t u, std::size_t a, std::size_t b, double length) {
      if (a == u || b == u) dist[a == u ? b : a] = std::min(dist[a == u ? b : a], dist[u] + length);
    };
    for (;;) {
      std::size_t u = nodes.size();
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (!done[n] && std::isfinite(dist[n]) && (u == nodes.size() || dist[n] < dist[u])) u = n;
      if (u == nodes.size() || u == to) return u == to ? dist[to] : INFINITY;
      done[u] = true;
      for (std::size_t f = 0; alive_too && f < edges.size(); ++f)
        if (alive_edge[f] && f != skip) relax(u, attached[f].first, attached[f].second, edges[f].length + detour[f]);
      for (const Contracted& c : contracted) relax(u, c.a, c.b, c.length);
    }
  }
  // Length of the shortest cycle through edge e (its length plus the shortest path between its ends without it),
  // infinite when e is a bridge: in a tree every edge is one.
  double shortest_cycle_through(std::size_t e) const {
    const auto [from, to] = attached[e];
    return edges[e].length + detour[e] + (from == to ? 0 : distance(from, to, true, e));
  }
  // Where edge e is attached at its end on `node`.
  std::size_t attached_at(std::size_t e, std::size_t node) const {
    return ends[e].first == node ? attached[e].first : attached[e].second;
  }
  // Edge lengths are kept in ε's units while simplifying; `length` when already known (two edges joined).
  void add_edge(std::size_t a, std::size_t b, Samples s, SampleCurves c, std::pair<std::size_t, std::size_t> at,
                double length = -1) {
    MidEdge e;
    e.length = length >= 0 ? length : measured_length(s, length_scale);
    e.samples = std::move(s);
    e.curves = std::move(c);
    edges.push_back(std::move(e));
    ends.push_back({a, b});
    alive_edge.push_back(true);
    attached.push_back(at);
    detour.push_back(0);
  }

  // What is compared with ε: a leaf edge's erosion thickness (or length), any other edge's length.
  double size(std::size_t e, LeafMeasure measure) const {
    const MidEdge& edge = edges[e];
    const bool first_leaf = degree(ends[e].first) == 1, second_leaf = degree(ends[e].second) == 1;
    if (measure == LeafMeasure::length || first_leaf == second_leaf || edge.samples.empty()) return edge.length;
    const double r_leaf = scaled_radius(first_leaf ? edge.samples.front() : edge.samples.back(), length_scale);
    const double r_inner = scaled_radius(first_leaf ? edge.samples.back() : edge.samples.front(), length_scale);
    return std::max(0.0, edge.length - (r_inner - r_leaf));
  }

  // Replaces every node of degree 2 by the concatenation of its two edges.
  void merge_degree_two() {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t n = 0; n < nodes.size(); ++n) {
        if (!alive_node[n]) continue;
        const auto inc = incident(n);
        if (inc.size() != 2 || other(inc[0], n) == n || other(inc[1], n) == n) continue;
        const std::size_t a = other(inc[0], n), b = other(inc[1], n);
        auto [s, c] = oriented(inc[0], a);
        const auto [tail, tail_curves] = oriented(inc[1], n);
        s.insert(s.end(), tail.begin() + (tail.empty() ? 0 : 1), tail.end());
        c.insert(c.end(), tail_curves.begin() + (tail_curves.empty() ? 0 : 1), tail_curves.end());
        alive_edge[inc[0]] = alive_edge[inc[1]] = false;
        alive_node[n] = false;
        // Through n, from where the one edge is attached to where the other is (n contracted from several nodes).
        const std::size_t in = attached_at(inc[0], n), out = attached_at(inc[1], n);
        const double through = in == out ? 0 : distance(in, out, false, edges.size());
        const double carried = detour[inc[0]] + detour[inc[1]] + (std::isfinite(through) ? through : 0);
        add_edge(a, b, std::move(s), std::move(c), {attached_at(inc[0], a), attached_at(inc[1], b)},
                 edges[inc[0]].length + edges[inc[1]].length);
        detour.back() = carried;
        changed = true;
      }
    }
  }
};

}  // namespace

const char* to_string(LeafMeasure m) { return m == LeafMeasure::erosion ? "erosion" : "length"; }

LeafMeasure leaf_measure_from_string(const std::string& text) {
  if (text == "erosion") return LeafMeasure::erosion;
  if (text == "length") return LeafMeasure::length;
  throw InputError("leaf measure \"" + text + "\": expected erosion or length");
}

double eroded_length(const MidEdge& edge, const LengthScale& length_scale) {
  if (edge.samples.empty()) return edge.length;
  double widest = 0;
  for (const auto& s : edge.samples) widest = std::max(widest, scaled_radius(s, length_scale));
  const double growth =
      2 * widest - scaled_radius(edge.samples.front(), length_scale) - scaled_radius(edge.samples.back(), length_scale);
  return std::max(0.0, measured_length(edge.samples, length_scale) - growth);
}

MidStructure simplify_medial_graph(const MedialResult& result, double epsilon, const Vec2& centroid,
                                   double centroid_radius, LeafMeasure leaf_measure, bool keep_holes,
                                   bool keep_one_edge, const LengthScale& length_scale) {
  if (result.points.size() > 1 && result.edges.empty())
    throw InputError("medial result has no edges: the mid-structure needs traced medial curves");
  Graph g;
  g.length_scale = length_scale;
  std::map<std::string, std::size_t> index;
  for (const auto& p : result.points) {
    index[p.id] = g.nodes.size();
    g.nodes.push_back({p.id, p.type == PointType::end ? "end" : "junction", p.center, p.radius, p.feet, {p.id}});
    g.alive_node.push_back(true);
  }
  for (const auto& e : result.edges) {
    const auto a = index.find(e.from), b = index.find(e.to);
    if (a == index.end() || b == index.end()) throw InputError("medial edge " + e.from + "-" + e.to + " names an unknown point");
    g.add_edge(a->second, b->second, e.samples, SampleCurves(e.samples.size(), e.curves), {a->second, b->second});
  }
  g.merge_degree_two();

  // A region with holes has a medial graph with cycles (one per hole). A cycle is what a hole is, so its edges
  // are contracted only when the whole cycle is shorter than ε; a tree has none and every edge is a bridge.
  auto all_short = [&] {
    for (std::size_t e = 0; e < g.edges.size(); ++e)
      if (g.alive_edge[e] && g.edges[e].length >= epsilon) return false;
    return !g.has_cycle();
  };
  bool to_centroid = !keep_one_edge && all_short();
  while (!to_centroid) {
    // The smallest edge below ε that may go: a bridge, or an edge whose shortest cycle is shorter than ε.
    std::vector<std::pair<double, std::size_t>> small;
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      if (!g.alive_edge[e]) continue;
      const double size = g.size(e, leaf_measure);
      if (size < epsilon) small.push_back({size, e});
    }
    std::stable_sort(small.begin(), small.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::size_t shortest = g.edges.size();
    const bool cycles = g.has_cycle();
    for (const auto& [size, e] : small) {
      if (keep_holes && g.ends[e].first == g.ends[e].second) continue;  // a hole's last edge stays
      const double cycle = cycles ? g.shortest_cycle_through(e) : INFINITY;  // a bridge's is infinite
      if (std::isinf(cycle) || cycle < epsilon) {
        shortest = e;
        break;
      }
    }
    if (shortest == g.edges.size()) break;
    const auto [a, b] = g.ends[shortest];
    if (a == b) {
      g.alive_edge[shortest] = false;  // a whole cycle shorter than ε: the node stays, the hole is gone
      g.merge_degree_two();
      continue;
    }
    const bool a_leaf = g.degree(a) == 1, b_leaf = g.degree(b) == 1;
    if (a_leaf && b_leaf) {
      to_centroid = !keep_one_edge;  // one short edge is all that is left
      break;
    }
    g.alive_edge[shortest] = false;
    if (a_leaf || b_leaf) {
      g.alive_node[a_leaf ? a : b] = false;
    } else {
      g.contracted.push_back({g.attached[shortest].first, g.attached[shortest].second, g.edges[shortest].length});
      // Contract: the merged node sits at the middle sample and keeps the feet of both.
      const Samples& s = g.edges[shortest].samples;
      MidNode& keep = g.nodes[a];
      const MidNode& gone = g.nodes[b];
      if (!s.empty()) {
        const auto& mid = s[s.size() / 2];
        keep.center = {mid[0], mid[1]};
        keep.radius = mid[2];
      }
      keep.feet.insert(keep.feet.end(), gone.feet.begin(), gone.feet.end());
      keep.merged.insert(keep.merged.end(), gone.merged.begin(), gone.merged.end());
      for (std::size_t e = 0; e < g.edges.size(); ++e)
        if (g.alive_edge[e]) {
          if (g.ends[e].first == b) g.ends[e].first = a;
          if (g.ends[e].second == b) g.ends[e].second = a;
        }
      g.alive_node[b] = false;
    }
    g.merge_degree_two();
  }
  // Every cycle was shorter than ε and contracted with the rest: one node and no edge left.
  if (std::none_of(g.alive_edge.begin(), g.alive_edge.end(), [](bool alive) { return alive; })) to_centroid = true;

  MidStructure m;
  m.epsilon = epsilon;
  m.leaf_measure = leaf_measure;
  m.mode = result.mode;
  m.region = !result.holes_reversed.empty();
  if (to_centroid || result.points.size() <= 1) {
    MidNode c{"N0", "centroid", centroid, centroid_radius, {}, {}};
    for (const auto& p : result.points) {
      c.feet.insert(c.feet.end(), p.feet.begin(), p.feet.end());
      c.merged.push_back(p.id);
    }
    m.nodes.push_back(std::move(c));
    return m;
  }
  std::map<std::size_t, std::string> names;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    if (!g.alive_node[n]) continue;
    MidNode node = g.nodes[n];
    node.type = g.degree(n) == 1 ? "end" : "junction";
    node.id = "N" + std::to_string(m.nodes.size());
    std::sort(node.feet.begin(), node.feet.end(),
              [](const Foot& x, const Foot& y) { return std::make_pair(x.curve, x.u) < std::make_pair(y.curve, y.u); });
    names[n] = node.id;
    m.nodes.push_back(std::move(node));
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (!g.alive_edge[e]) continue;
    MidEdge edge = g.edges[e];
    edge.length = polyline_length(edge.samples);
    edge.from = names.at(g.ends[e].first);
    edge.to = names.at(g.ends[e].second);
    m.edges.push_back(std::move(edge));
  }
  return m;
}

namespace {
// Twice the area and the first moments (Green) of the region on the left of an oriented closed spline.
struct Moments {
  double area2 = 0, mx = 0, my = 0;
};

Moments moments(const BSplineCurve<double>& curve) {
  // Green: A = 1/2 ∮ x dy - y dx, Cx = 1/(2A) ∮ x^2 dy, Cy = -1/(2A) ∮ y^2 dx; Gauss-Legendre (5 points) is exact
  // for these polynomial integrands up to degree 9, i.e. p <= 3, and accurate beyond.
  static const double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};
  const CurveEvaluator eval(curve);
  Moments m;
  for (std::size_t j = 0; j < eval.span_count(); ++j) {
    const double h = eval.span(j).t1 - eval.span(j).t0;
    for (int q = 0; q < 5; ++q) {
      const double s = 0.5 * (nodes[q] + 1), w = 0.5 * weights[q] * h;
      const CurveJet c = eval.span_jet(j, s);
      m.area2 += w * cross(c.p, c.d1);
      m.mx += w * c.p[0] * c.p[0] * c.d1[1];
      m.my -= w * c.p[1] * c.p[1] * c.d1[0];
    }
  }
  return m;
}
}  // namespace

Vec2 region_centroid(const BSplineCurve<double>& curve) {
  const Moments m = moments(curve);
  return {m.mx / m.area2, m.my / m.area2};
}

Vec2 region_centroid(const FastRegion& region) {
  Moments sum;
  for (const FastCurve& c : region.curves) {
    const Moments m = moments(c.oriented);
    sum.area2 += m.area2;
    sum.mx += m.mx;
    sum.my += m.my;
  }
  return {sum.mx / sum.area2, sum.my / sum.area2};
}

std::string to_json_text(const MidStructure& m) {
  nlohmann::ordered_json j;
  j["schema"] = "gsm.midstructure/1";
  j["mode"] = m.mode;
  j["epsilon"] = m.epsilon;
  j["leaf_measure"] = to_string(m.leaf_measure);
  j["nodes"] = nlohmann::ordered_json::array();
  for (const auto& n : m.nodes) {
    nlohmann::ordered_json feet = nlohmann::ordered_json::array();
    for (const auto& f : n.feet) {
      nlohmann::ordered_json foot;
      if (m.region) foot["curve"] = f.curve;
      foot["u"] = f.u;
      foot["point"] = {f.point[0], f.point[1]};
      feet.push_back(foot);
    }
    j["nodes"].push_back({{"id", n.id}, {"type", n.type}, {"center", {n.center[0], n.center[1]}}, {"radius", n.radius},
                          {"feet", feet}, {"merged", n.merged}});
  }
  j["edges"] = nlohmann::ordered_json::array();
  for (const auto& e : m.edges) {
    nlohmann::ordered_json samples = nlohmann::ordered_json::array();
    for (const auto& s : e.samples) samples.push_back(s);
    nlohmann::ordered_json edge = {{"from", e.from}, {"to", e.to}, {"length", e.length}};
    if (m.region) edge["curves"] = e.curves;
    edge["samples"] = samples;
    j["edges"].push_back(edge);
  }
  return j.dump(1) + "\n";
}

}  // namespace gsm
