// Mid-structure simplification on hand-made medial graphs: leaf deletion, internal contraction (degree > 3),
// degree-2 merging, contraction to the centroid; and the region centroid of a symmetric curve.
#include <doctest/doctest.h>

#include <algorithm>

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
