// Mid-structure simplification on hand-made medial graphs: leaf deletion, internal contraction (degree > 3),
// degree-2 merging, contraction to the centroid (or to one edge, keep_one_edge), the cycles of regions with holes
// (kept unless shorter than ε, counted independently by union-find); an edge's erosion from both ends (eroded_length);
// and the region centroid of a symmetric curve.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "reference/core/input_error.hpp"
#include "robust/medial/midstructure.hpp"

using namespace gsm;

namespace {
TransitionPoint node(const std::string& id, PointType type, Vec2 at, int feet) {
  TransitionPoint p;
  p.id = id;
  p.type = type;
  p.center = at;
  p.radius = 1;
  for (int k = 0; k < feet; ++k) p.feet.push_back({double(k), {at[0], at[1] - 1}});
  return p;
}
MedialEdge straight(const std::string& a, Vec2 pa, const std::string& b, Vec2 pb) {
  MedialEdge e{a, b, {}};
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    e.samples.push_back({pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), 1, 0, 0});
  }
  return e;
}
// H shape: two junctions J0 (0,0) and J1 (d,0) joined, each with two leaves of length 3.
MedialResult h_shape(double d) {
  MedialResult r;
  r.mode = "fast";
  r.points = {node("E0", PointType::end, {-2, 2}, 1), node("E1", PointType::end, {-2, -2}, 1),
              node("E2", PointType::end, {d + 2, 2}, 1), node("E3", PointType::end, {d + 2, -2}, 1),
              node("J0", PointType::junction, {0, 0}, 3), node("J1", PointType::junction, {d, 0}, 3)};
  r.edges = {straight("J0", {0, 0}, "E0", {-2, 2}), straight("J0", {0, 0}, "E1", {-2, -2}),
             straight("J1", {d, 0}, "E2", {d + 2, 2}), straight("J1", {d, 0}, "E3", {d + 2, -2}),
             straight("J0", {0, 0}, "J1", {d, 0})};
  return r;
}
}  // namespace

TEST_CASE("a short internal edge contracts into one junction of degree 4 with the feet of both") {
  const MidStructure m = simplify_medial_graph(h_shape(0.1), 0.5, {0, 0}, 1);
  REQUIRE(m.nodes.size() == 5);
  REQUIRE(m.edges.size() == 4);
  const auto junction = std::find_if(m.nodes.begin(), m.nodes.end(), [](const MidNode& n) { return n.type == "junction"; });
  REQUIRE(junction != m.nodes.end());
  CHECK(junction->feet.size() == 6);
  CHECK(junction->merged.size() == 2);
  int degree = 0;
  for (const auto& e : m.edges) degree += (e.from == junction->id) + (e.to == junction->id);
  CHECK(degree == 4);
}

TEST_CASE("with long edges nothing changes") {
  const MidStructure m = simplify_medial_graph(h_shape(5), 0.5, {0, 0}, 1);
  CHECK(m.nodes.size() == 6);
  CHECK(m.edges.size() == 5);
}

TEST_CASE("a short leaf is deleted and the junction left with two edges is merged away") {
  MedialResult r = h_shape(5);
  // Shorten the leaf E0 to length 0.2.
  r.points[0].center = {-0.1, 0.1};
  r.edges[0] = straight("J0", {0, 0}, "E0", {-0.1, 0.1});
  const MidStructure m = simplify_medial_graph(r, 0.5, {0, 0}, 1);
  CHECK(m.nodes.size() == 4);  // E1, E2, E3 and J1; J0 merged into the edge E1 - J1
  CHECK(m.edges.size() == 3);
  for (const auto& e : m.edges) CHECK(e.length > 0.5);
}

TEST_CASE("a leaf whose disks grow as fast as they move is thin by erosion thickness however long") {
  // A blunt corner's branch: E0 at (-3, 0) with radius 1 to J0 at the origin with radius 3.9, so its erosion
  // thickness is 3 - 2.9 = 0.1 < ε = 0.5 though it is 3 long; the other leaves keep their radius (protrusions).
  MedialResult r = h_shape(5);
  r.points[0].center = {-3, 0};
  r.edges[0] = straight("J0", {0, 0}, "E0", {-3, 0});
  for (std::size_t k = 0; k < r.edges[0].samples.size(); ++k) r.edges[0].samples[k][2] = 3.9 - 0.29 * double(k);
  const MidStructure eroded = simplify_medial_graph(r, 0.5, {0, 0}, 1);
  CHECK(eroded.leaf_measure == LeafMeasure::erosion);
  CHECK(eroded.nodes.size() == 4);  // E0 deleted, J0 merged away
  CHECK(eroded.edges.size() == 3);
  CHECK(std::none_of(eroded.nodes.begin(), eroded.nodes.end(), [](const MidNode& n) { return n.merged == std::vector<std::string>{"E0"}; }));
  const MidStructure by_length = simplify_medial_graph(r, 0.5, {0, 0}, 1, LeafMeasure::length);
  CHECK(by_length.nodes.size() == 6);
  CHECK(by_length.edges.size() == 5);
  CHECK(leaf_measure_from_string("length") == LeafMeasure::length);
  CHECK_THROWS_AS(leaf_measure_from_string("depth"), InputError);
}

TEST_CASE("edges are measured against epsilon through the length scale, point by point, lengths staying in curve units") {
  // The H of 2.83-long leaves and a 5-long bridge, with ε = 4: in the curve's units every leaf is short. A scale of
  // 2 on the half x < 2.5 makes J0's leaves 5.66 long and leaves J1's at 2.83.
  const MedialResult r = h_shape(5);
  const LengthScale left_doubled = [](const Vec2& q) { return q[0] < 2.5 ? 2.0 : 1.0; };
  const MidStructure plain = simplify_medial_graph(r, 4, {0, 0}, 1, LeafMeasure::length);
  CHECK(plain.edges.size() == 1);  // one leaf of each junction goes; both junctions are merged away
  const MidStructure scaled = simplify_medial_graph(r, 4, {0, 0}, 1, LeafMeasure::length, false, false, left_doubled);
  // One of J1's leaves goes and J1 is merged away; J0 keeps its two leaves and the bridge, now running on to E3.
  REQUIRE(scaled.nodes.size() == 4);
  REQUIRE(scaled.edges.size() == 3);
  for (const auto& e : scaled.edges) {
    double length = 0;
    for (std::size_t k = 1; k < e.samples.size(); ++k)
      length += std::hypot(e.samples[k][0] - e.samples[k - 1][0], e.samples[k][1] - e.samples[k - 1][1]);
    CHECK(e.length == doctest::Approx(length));  // written in the curve's units, not scaled
  }
  // Radii are scaled too: a leaf whose radius grows as fast as it moves stays thin at any scale.
  MedialResult blunt = h_shape(5);
  blunt.points[0].center = {-3, 0};
  blunt.edges[0] = straight("J0", {0, 0}, "E0", {-3, 0});
  for (std::size_t k = 0; k < blunt.edges[0].samples.size(); ++k) blunt.edges[0].samples[k][2] = 3.9 - 0.29 * double(k);
  const LengthScale doubled = [](const Vec2&) { return 2.0; };
  const MidStructure eroded = simplify_medial_graph(blunt, 0.5, {0, 0}, 1, LeafMeasure::erosion, false, false, doubled);
  CHECK(std::none_of(eroded.nodes.begin(), eroded.nodes.end(), [](const MidNode& n) { return n.merged == std::vector<std::string>{"E0"}; }));
  CHECK(eroded.edges.size() == 3);
}

TEST_CASE("a distance-critical point between two edges is merged into one edge") {
  MedialResult r;
  r.mode = "exact";
  r.points = {node("E0", PointType::end, {-3, 0}, 1), node("E1", PointType::end, {3, 0}, 1),
              node("D0", PointType::distance_critical, {0, 0}, 2)};
  r.edges = {straight("D0", {0, 0}, "E0", {-3, 0}), straight("D0", {0, 0}, "E1", {3, 0})};
  const MidStructure m = simplify_medial_graph(r, 0.5, {0, 0}, 1);
  REQUIRE(m.edges.size() == 1);
  CHECK(m.edges[0].length == doctest::Approx(6));
  CHECK(m.edges[0].samples.size() == 21);
}

TEST_CASE("when every edge is shorter than epsilon the structure contracts to the centroid") {
  const MidStructure m = simplify_medial_graph(h_shape(1), 10, {0.5, 0}, 2.5);
  REQUIRE(m.nodes.size() == 1);
  CHECK(m.nodes[0].type == "centroid");
  CHECK(m.nodes[0].center[0] == 0.5);
  CHECK(m.nodes[0].feet.size() == 10);
  CHECK(m.edges.empty());
}

TEST_CASE("keep_one_edge: a structure with every edge shorter than epsilon stops at one edge between two end points") {
  // H of d = 1: the bar contracts first (1 < 2.83), then two of the four leaves go; the junction left with two edges
  // is merged away, so the edge runs leaf to leaf over two leaves of the H: 2 sqrt(8).
  const MidStructure m = simplify_medial_graph(h_shape(1), 10, {0.5, 0}, 2.5, LeafMeasure::erosion, false, true);
  REQUIRE(m.edges.size() == 1);
  REQUIRE(m.nodes.size() == 2);
  for (const auto& n : m.nodes) CHECK(n.type == "end");
  CHECK(m.edges[0].from != m.edges[0].to);
  CHECK(m.edges[0].length == doctest::Approx(2 * std::sqrt(8.0)));
  // A structure that is one short edge already keeps it.
  MedialResult bar;
  bar.mode = "fast";
  bar.points = {node("E0", PointType::end, {0, 0}, 1), node("E1", PointType::end, {0.3, 0}, 1)};
  bar.edges = {straight("E0", {0, 0}, "E1", {0.3, 0})};
  const MidStructure kept = simplify_medial_graph(bar, 10, {0.15, 0}, 1, LeafMeasure::erosion, false, true);
  REQUIRE(kept.edges.size() == 1);
  CHECK(kept.edges[0].length == doctest::Approx(0.3));
  CHECK(simplify_medial_graph(bar, 10, {0.15, 0}, 1).edges.empty());
}

TEST_CASE("a result without edges is refused") {
  MedialResult r = h_shape(1);
  r.edges.clear();
  CHECK_THROWS_AS(simplify_medial_graph(r, 1, {0, 0}, 1), InputError);
}

TEST_CASE("the centroid of a symmetric ellipse-like curve is its center") {
  BSplineCurve<double> c;
  c.degree = 3;
  c.control_points = {{5, 1}, {3.8, 2.6}, {1, 3}, {-1.8, 2.6}, {-3, 1}, {-1.8, -0.6}, {1, -1}, {3.8, -0.6}};
  for (int i = 0; i <= 8; ++i) c.knots.push_back(i);
  const Vec2 g = region_centroid(c);
  CHECK(g[0] == doctest::Approx(1).epsilon(1e-12));
  CHECK(g[1] == doctest::Approx(1).epsilon(1e-12));
}

namespace {
// Independent cycle rank of a mid-structure: edges - nodes + connected components (union-find on the ids).
int cycle_rank(const MidStructure& m) {
  std::map<std::string, std::string> parent;
  for (const auto& n : m.nodes) parent[n.id] = n.id;
  std::function<std::string(const std::string&)> root = [&](const std::string& id) {
    return parent.at(id) == id ? id : parent[id] = root(parent.at(id));
  };
  int components = static_cast<int>(m.nodes.size());
  for (const auto& e : m.edges)
    if (root(e.from) != root(e.to)) parent[root(e.from)] = root(e.to), --components;
  return static_cast<int>(m.edges.size()) - static_cast<int>(m.nodes.size()) + components;
}

// The medial graph of an annulus-like region with `holes` holes: a ring of junctions J0..J(k-1) around each hole
// (square of side `side` per hole, rings side by side joined by a bridge of length `bridge`), every junction with
// a leaf of length `leaf` pointing outwards.
MedialResult rings(int holes, double side, double leaf, double bridge) {
  MedialResult r;
  r.mode = "fast";
  int next = 0;
  std::vector<std::string> first_of_ring;
  for (int h = 0; h < holes; ++h) {
    const double x0 = h * (side + bridge);
    const Vec2 corners[4] = {{x0, 0}, {x0 + side, 0}, {x0 + side, side}, {x0, side}};
    const Vec2 out[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    std::vector<std::string> ids;
    for (int k = 0; k < 4; ++k) {
      const std::string j = "J" + std::to_string(next), e = "E" + std::to_string(next);
      ++next;
      r.points.push_back(node(j, PointType::junction, corners[k], 3));
      const Vec2 tip{corners[k][0] + leaf * out[k][0] / std::sqrt(2.0), corners[k][1] + leaf * out[k][1] / std::sqrt(2.0)};
      r.points.push_back(node(e, PointType::end, tip, 1));
      r.edges.push_back(straight(j, corners[k], e, tip));
      ids.push_back(j);
    }
    for (int k = 0; k < 4; ++k) r.edges.push_back(straight(ids[k], corners[k], ids[(k + 1) % 4], corners[(k + 1) % 4]));
    first_of_ring.push_back(ids[1]);  // the ring's lower right corner
    if (h > 0) {
      const std::string left = "J" + std::to_string(4 * (h - 1) + 1), right = "J" + std::to_string(4 * h);
      r.edges.push_back(straight(left, {x0 - bridge, 0}, right, {x0, 0}));
    }
  }
  return r;
}
}  // namespace

TEST_CASE("a region's cycles stay when their edges are short but the cycle is not, and its leaves go") {
  for (int holes : {1, 2, 3}) {
    CAPTURE(holes);
    // Ring edges of 0.4 below epsilon 0.5, each ring 1.6 long; leaves 0.3 go.
    const MidStructure m = simplify_medial_graph(rings(holes, 0.4, 0.3, 2), 0.5, {0, 0}, 1);
    CHECK(cycle_rank(m) == holes);
    for (const auto& n : m.nodes) CHECK(n.type != "centroid");
    int ends = 0;
    for (const auto& n : m.nodes) ends += n.type == "end";
    CHECK(ends == 0);
    // The rings and the long bridges are all that is left, at their full length.
    double length = 0;
    for (const auto& e : m.edges) length += e.length;
    CHECK(length == doctest::Approx(holes * 1.6 + (holes - 1) * 2.0));
  }
}

TEST_CASE("a cycle shorter than epsilon is contracted as a whole, and then a short bridge too") {
  // One ring of total length 0.4 (edges 0.1) below epsilon 0.5 with long leaves: the ring becomes one junction of
  // degree 4 holding the feet of all four ring junctions.
  const MidStructure one = simplify_medial_graph(rings(1, 0.1, 3, 2), 0.5, {0, 0}, 1);
  CHECK(cycle_rank(one) == 0);
  REQUIRE(one.nodes.size() == 5);
  CHECK(one.edges.size() == 4);
  const auto junction = std::find_if(one.nodes.begin(), one.nodes.end(), [](const MidNode& n) { return n.type == "junction"; });
  REQUIRE(junction != one.nodes.end());
  CHECK(junction->merged.size() == 4);
  CHECK(junction->feet.size() == 12);
  // Two short rings and a short bridge, everything short: the centroid.
  const MidStructure all = simplify_medial_graph(rings(2, 0.1, 0.1, 0.1), 0.5, {3, 4}, 2);
  REQUIRE(all.nodes.size() == 1);
  CHECK(all.nodes[0].type == "centroid");
  CHECK(all.nodes[0].merged.size() == 16);
  // The same with rings of 1.6: both cycles are kept, so no centroid.
  const MidStructure kept = simplify_medial_graph(rings(2, 0.4, 0.1, 0.1), 0.5, {3, 4}, 2);
  CHECK(cycle_rank(kept) == 2);
  for (const auto& n : kept.nodes) CHECK(n.type != "centroid");
}

TEST_CASE("a short cycle edge is not contracted while an equally short bridge is") {
  // Two rings of edges 0.4 (cycles 1.6 > epsilon 0.5) with long leaves, joined by a bridge of 0.4: the bridge is
  // contracted into one junction of degree 6 (two ring edges and a leaf from each side), the ring edges stay.
  const MidStructure m = simplify_medial_graph(rings(2, 0.4, 3, 0.4), 0.5, {0, 0}, 1);
  CHECK(cycle_rank(m) == 2);
  std::map<int, int> degrees;
  for (const auto& n : m.nodes) {
    int degree = 0;
    for (const auto& e : m.edges) degree += (e.from == n.id) + (e.to == n.id);
    ++degrees[degree];
  }
  CHECK(degrees == std::map<int, int>{{1, 8}, {3, 6}, {6, 1}});
  CHECK(m.edges.size() == 16);
}

TEST_CASE("eroded_length takes from an edge's length the growth of its radius from both ends to its widest disk") {
  // 10 long, radius 1 at one end, 4 at x = 6, 2 at the other end: 10 - 3 - 2. Through a length scale of 2: 20 - 6 - 4.
  MidEdge e;
  for (int k = 0; k <= 10; ++k)
    e.samples.push_back({double(k), 0, k <= 6 ? 1 + 0.5 * k : 4 - 0.5 * (k - 6), 0, 0});
  e.length = 10;
  CHECK(eroded_length(e) == doctest::Approx(5));
  CHECK(eroded_length(e, [](const Vec2&) { return 2.0; }) == doctest::Approx(10));
  // An edge whose disks grow faster than they move erodes away entirely.
  for (auto& s : e.samples) s[2] *= 4;
  CHECK(eroded_length(e) == 0);
}
