// The exact path on regions with holes (solve_exact(LoadedRegion)): every certified point is checked here
// independently of the solver (feet on their curves at their parameters, the disk touching them, no boundary point
// of any curve inside it, the centre inside the region), the medial graph's count #end - #junction = 2 - 2h, and
// metamorphic invariance: similarities (exact rational rotations, translations, scalings), reversed input
// orientation of any curve and permuted holes give the same points, mapped.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "oracle_tests/cli_run.hpp"
#include "oracle_tests/region_shape.hpp"
#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/topology/medial_topology.hpp"
#include "reference/topology/walk_edges.hpp"

using namespace gsm;
using gsm::testing::fixture;
using gsm::testing::Point;
using gsm::testing::Shape;
using gsm::testing::evaluators;
using gsm::testing::shape_size;
using gsm::testing::text;

namespace {

Shape read_shape(const std::string& name) { return gsm::testing::read_shape_file(fixture("regions/" + name + ".region.json")); }



MedialResult solve(const Shape& s) { return solve_exact(load_region(parse_json_text(text(s), "region"), "region")); }


// Winding number of a closed polyline around p (doubles; p well away from it).
int winding(const std::vector<Vec2>& poly, const Vec2& p) {
  int w = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const double cross = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
    if (a[1] <= p[1] && b[1] > p[1] && cross > 0) ++w;
    if (a[1] > p[1] && b[1] <= p[1] && cross < 0) --w;
  }
  return w;
}

// Every certified point, checked in doubles against the input curves and nothing the solver computed but the point.
void check_independently(const Shape& s, const MedialResult& r) {
  const auto eval = evaluators(s);
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  std::vector<std::vector<Vec2>> dense;
  for (const auto& e : eval) {
    std::vector<Vec2> poly;
    const int per = 400;
    for (std::size_t k = 0; k < e.span_count() * per; ++k) {
      poly.push_back(e.point(e.t0() + e.period() * static_cast<double>(k) / static_cast<double>(e.span_count() * per)));
      for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], poly.back()[a]), hi[a] = std::max(hi[a], poly.back()[a]);
    }
    dense.push_back(poly);
  }
  const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1]), tol = 1e-9 * size;
  for (const auto& p : r.points) {
    if (p.status != Status::certified) continue;
    INFO(p.id);
    const std::size_t expected_feet = p.type == PointType::end ? 1 : p.type == PointType::distance_critical ? 2 : 3;
    CHECK(p.feet.size() == expected_feet);
    for (const auto& f : p.feet) {
      REQUIRE(f.curve >= 0);
      REQUIRE(static_cast<std::size_t>(f.curve) < eval.size());
      const CurveJet j = eval[static_cast<std::size_t>(f.curve)].jet(f.u);
      CHECK(std::hypot(j.p[0] - f.point[0], j.p[1] - f.point[1]) < tol);
      CHECK(std::fabs(std::hypot(p.center[0] - j.p[0], p.center[1] - j.p[1]) - p.radius) < tol);
      // The centre lies towards the region: on the left of the solved direction, so on the right of an input
      // that was reversed.
      const double side = j.d1[0] * (p.center[1] - j.p[1]) - j.d1[1] * (p.center[0] - j.p[0]);
      const bool reversed = f.curve == 0 ? r.reversed : r.holes_reversed[static_cast<std::size_t>(f.curve - 1)];
      CHECK((reversed ? side < 0 : side > 0));
    }
    double nearest = INFINITY;
    for (const auto& poly : dense)
      for (const auto& q : poly) nearest = std::min(nearest, std::hypot(q[0] - p.center[0], q[1] - p.center[1]));
    CHECK(nearest > p.radius - tol);  // a maximal inscribed disk: no boundary point of any curve inside
    CHECK(winding(dense[0], p.center) != 0);
    for (std::size_t k = 1; k < dense.size(); ++k) CHECK(winding(dense[k], p.center) == 0);
  }
}

struct Counts {
  int end = 0, junction = 0, degenerate = 0;
};
Counts counts(const MedialResult& r) {
  Counts c;
  for (const auto& p : r.points) {
    c.end += p.type == PointType::end;
    c.junction += p.type == PointType::junction;
    c.degenerate += p.status == Status::degenerate;
  }
  return c;
}

// p -> scale R p + (dx, dy), R the rotation by (c, s).
struct Similarity {
  Rational c = 1, s = 0, scale = 1, dx = 0, dy = 0;
  Point operator()(const Point& p) const {
    return {scale * (c * p[0] - s * p[1]) + dx, scale * (s * p[0] + c * p[1]) + dy};
  }
  Vec2 operator()(const Vec2& p) const {
    const double cc = to_double(c), ss = to_double(s), k = to_double(scale);
    return {k * (cc * p[0] - ss * p[1]) + to_double(dx), k * (ss * p[0] + cc * p[1]) + to_double(dy)};
  }
};
Shape mapped(Shape s, const Similarity& t) {
  for (auto& c : s.curves)
    for (auto& p : c) p = t(p);
  return s;
}

// b is a's result after the similarity t, with curve k of a being curve `curve_map[k]` of b: the same points (type,
// kind, role, status), centres and radii mapped, feet on the mapped curves.
void check_same_points(const MedialResult& a, const MedialResult& b, const Similarity& t,
                       const std::vector<int>& curve_map, double size) {
  REQUIRE(a.points.size() == b.points.size());
  const double k = to_double(t.scale), tol = 1e-9 * size * std::max(1.0, k);
  std::vector<bool> used(b.points.size(), false);
  for (const auto& p : a.points) {
    INFO(p.id);
    const Vec2 c = t(p.center);
    std::size_t best = b.points.size();
    double best_d = INFINITY;
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      if (used[i] || b.points[i].type != p.type) continue;
      const double d = std::hypot(b.points[i].center[0] - c[0], b.points[i].center[1] - c[1]);
      if (d < best_d) best_d = d, best = i;
    }
    REQUIRE(best < b.points.size());
    used[best] = true;
    const TransitionPoint& q = b.points[best];
    if (p.status == Status::certified) {
      CHECK(best_d < tol);
      CHECK(std::fabs(q.radius - k * p.radius) < tol);
    }
    CHECK(q.status == p.status);
    CHECK(q.kind == p.kind);
    CHECK(q.role == p.role);
    std::vector<int> pc, qc;
    for (const auto& f : p.feet) pc.push_back(curve_map[static_cast<std::size_t>(f.curve)]);
    for (const auto& f : q.feet) qc.push_back(f.curve);
    std::sort(pc.begin(), pc.end());
    std::sort(qc.begin(), qc.end());
    CHECK(pc == qc);
  }
}


// `ends_on`: the curves that carry end points (a convex hole has none: its curvature towards the region is < 0).
void check_region(const std::string& name, int holes, const std::vector<int>& ends_on = {0}) {
  const Shape s = read_shape(name);
  REQUIRE(static_cast<int>(s.curves.size()) == holes + 1);
  const MedialResult r = solve(s);
  std::vector<int> with_ends;
  for (const auto& p : r.points)
    if (p.type == PointType::end) with_ends.push_back(p.feet.front().curve);
  std::sort(with_ends.begin(), with_ends.end());
  with_ends.erase(std::unique(with_ends.begin(), with_ends.end()), with_ends.end());
  CHECK(with_ends == ends_on);
  REQUIRE(r.holes_reversed.size() == static_cast<std::size_t>(holes));
  check_independently(s, r);
  const Counts c = counts(r);
  CHECK(c.degenerate == 0);
  CHECK(c.end - c.junction == 2 - 2 * holes);  // h independent cycles
  // Feet on every curve: each hole is touched by some maximal disk.
  std::vector<bool> touched(s.curves.size(), false);
  for (const auto& p : r.points)
    for (const auto& f : p.feet) touched[static_cast<std::size_t>(f.curve)] = true;
  for (std::size_t k = 0; k < touched.size(); ++k) CHECK(touched[k]);
}

void check_metamorphic(const std::string& name) {
  const Shape s = read_shape(name);
  const MedialResult r = solve(s);
  const double size = shape_size(s);
  std::vector<int> identity;
  for (std::size_t k = 0; k < s.curves.size(); ++k) identity.push_back(static_cast<int>(k));
  const Similarity moves[] = {
      {1, 0, 1, Rational(1000001, 3), Rational(-7, 2)},                // translation
      {Rational(3, 5), Rational(4, 5), 1, 0, 0},                       // exact rotation (3-4-5)
      {1, 0, Rational(1, 100000), 0, 0},                               // scaling
      {Rational(-5, 13), Rational(12, 13), Rational(7, 2), 100, -50},  // all three
  };
  for (const auto& t : moves) {
    INFO("similarity c " << t.c.get_str() << " s " << t.s.get_str() << " scale " << t.scale.get_str());
    check_same_points(r, solve(mapped(s, t)), t, identity, size);
  }
  // Any curve given the other way round: the same region.
  for (std::size_t k = 0; k < s.curves.size(); ++k) {
    INFO("reversed input of curve " << k);
    Shape flipped = s;
    std::reverse(flipped.curves[k].begin(), flipped.curves[k].end());
    const MedialResult f = solve(flipped);
    check_same_points(r, f, {}, identity, size);
    if (k > 0) CHECK(f.holes_reversed[k - 1] != r.holes_reversed[k - 1]);
    else CHECK(f.reversed != r.reversed);
  }
  // Knots of the last hole mapped by u -> 100 + u / 3: the same points, its feet at the mapped parameters.
  {
    Shape reknotted = s;
    const std::size_t k = s.curves.size() - 1;
    for (std::size_t i = 0; i <= s.curves[k].size(); ++i) reknotted.knots[k].push_back(100 + Rational(static_cast<long>(i), 3));
    const MedialResult f = solve(reknotted);
    check_same_points(r, f, {}, identity, size);
    for (std::size_t i = 0; i < r.points.size() && i < f.points.size(); ++i) {
      if (r.points[i].status != Status::certified || r.points[i].feet.size() != f.points[i].feet.size()) continue;
      for (std::size_t j = 0; j < r.points[i].feet.size(); ++j) {
        const Foot &a = r.points[i].feet[j], &b = f.points[i].feet[j];
        INFO(r.points[i].id << " foot " << j);
        CHECK(b.curve == a.curve);
        const double expected = a.curve == static_cast<int>(k) ? 100 + a.u / 3 : a.u;
        CHECK(std::fabs(b.u - expected) < 1e-9 * (1 + std::fabs(expected)));
      }
    }
  }
  // Holes in the opposite order: curve k becomes curve 1 + (h - k).
  Shape permuted = s;
  std::reverse(permuted.curves.begin() + 1, permuted.curves.end());
  std::vector<int> curve_map{0};
  for (std::size_t k = 1; k < s.curves.size(); ++k) curve_map.push_back(static_cast<int>(s.curves.size() - k));
  check_same_points(r, solve(permuted), {}, curve_map, size);
}


// The radius of the largest disk inside the region tangent to curve c at u (towards the region), by bisection
// against dense samples of every curve: independent of the solver.
double maximal_radius(const std::vector<CurveEvaluator>& eval, const std::vector<std::vector<Vec2>>& dense, int c,
                      double u, bool reversed, double size) {
  const CurveJet j = eval[static_cast<std::size_t>(c)].jet(u);
  const double len = std::hypot(j.d1[0], j.d1[1]), sign = reversed ? -1 : 1;
  const Vec2 n{-sign * j.d1[1] / len, sign * j.d1[0] / len};
  double lo = 0, hi = size;
  for (int it = 0; it < 60; ++it) {
    const double r = 0.5 * (lo + hi);
    const Vec2 centre{j.p[0] + r * n[0], j.p[1] + r * n[1]};
    bool empty = true;
    for (const auto& poly : dense)
      for (const auto& q : poly) empty = empty && std::hypot(q[0] - centre[0], q[1] - centre[1]) >= r * (1 - 1e-12);
    (empty ? lo : hi) = r;
  }
  return lo;
}

// The boundary walk's graph: valid, h independent cycles, and each edge honest: between two transition points the
// radius is monotone along the edge (a radius extremum would be a distance-critical point), so the maximal disk at
// the middle of either arc the edge sweeps has a radius between the two points' radii.
void check_walk(const std::string& name, int holes) {
  const Shape s = read_shape(name);
  const LoadedRegion region = load_region(parse_json_text(text(s), "region"), "region");
  MedialResult r = solve_exact(region);
  std::vector<Rational> periods;
  for (const auto& c : region.curves) periods.push_back(c.exact.period());
  const TourTopology walk = region_tour_topology(r, periods);
  INFO(walk.reason);
  REQUIRE(walk.valid);
  CHECK(walk.edges.size() == r.points.size() - 1 + static_cast<std::size_t>(holes));
  const auto eval = evaluators(s);
  std::vector<std::vector<Vec2>> dense;
  for (const auto& e : eval) {
    std::vector<Vec2> poly;
    for (std::size_t k = 0; k < e.span_count() * 200; ++k) poly.push_back(e.point(static_cast<double>(k) / 200));
    dense.push_back(poly);
  }
  const double size = shape_size(s);
  int arcs = 0;
  for (const auto& e : walk.edges) {
    if (e.from == e.to) continue;
    const double ra = r.points[e.from].radius, rb = r.points[e.to].radius;
    for (int side = 0; side < 2; ++side) {
      const Foot& a = r.points[e.start[side].point].feet[e.start[side].foot];
      const Foot& b = r.points[e.end[side].point].feet[e.end[side].foot];
      REQUIRE(a.curve == b.curve);
      const double period = to_double(periods[static_cast<std::size_t>(a.curve)]);
      // The arc from a to b or from b to a: the one holding no other foot on the curve.
      auto holds_a_foot = [&](double lo, double hi) {
        for (const auto& p : r.points)
          for (const auto& f : p.feet) {
            if (f.curve != a.curve || &f == &a || &f == &b) continue;
            double x = f.u;
            while (x <= lo) x += period;
            if (x < hi) return true;
          }
        return false;
      };
      double from = a.u, to = b.u <= a.u ? b.u + period : b.u;
      if (holds_a_foot(from, to)) from = b.u, to = a.u <= b.u ? a.u + period : a.u;
      CHECK_FALSE(holds_a_foot(from, to));
      const double mid = std::fmod(0.5 * (from + to), period);
      const bool reversed = a.curve == 0 ? r.reversed : r.holes_reversed[static_cast<std::size_t>(a.curve - 1)];
      const double radius = maximal_radius(eval, dense, a.curve, mid, reversed, size);
      INFO(r.points[e.from].id << " - " << r.points[e.to].id << " side " << side << " at u = " << mid);
      CHECK(radius > std::min(ra, rb) - 1e-6 * size);
      CHECK(radius < std::max(ra, rb) + 1e-6 * size);
      ++arcs;
    }
  }
  CHECK(arcs > 0);
  // The CLI's edges are the walk's.
  const WalkedEdges edges = walk_region_edges(region, r);
  CHECK(r.edges.size() == walk.edges.size());
  CHECK_FALSE(edges.confirmed);
  REQUIRE_FALSE(edges.notes.empty());
  CHECK(edges.notes.front().find("not confirmed by tracing") != std::string::npos);
}
}  // namespace

TEST_CASE("region medial: ellipse-one-hole: certified, checked independently, one cycle") { check_region("ellipse-one-hole", 1); }
TEST_CASE("region medial: ellipse-two-holes: certified, checked independently, two cycles") { check_region("ellipse-two-holes", 2, {}); }
TEST_CASE("region medial: ellipse-three-holes: certified, checked independently, three cycles") { check_region("ellipse-three-holes", 3, {}); }
TEST_CASE("region medial: plate-two-holes: certified, checked independently, two cycles") { check_region("plate-two-holes", 2); }
TEST_CASE("region medial: ellipse-dumbbell-hole: end points on the hole's neck, checked independently, one cycle") {
  check_region("ellipse-dumbbell-hole", 1, {0, 1});
}
TEST_CASE("region medial: ellipse-dumbbell-hole-symmetric: a junction foot on a hole's knot is never a wrong certified point") {
  // The subdivision proves these junctions twice from tiny boxes on both sides of the knot: a degenerate duplicate
  // beside the certified one (see fixtures/regions/README.md); every certified point is still right.
  const Shape s = read_shape("ellipse-dumbbell-hole-symmetric");
  const MedialResult r = solve(s);
  check_independently(s, r);
  for (const auto& p : r.points)
    if (p.status == Status::degenerate) {
      INFO(p.id);
      CHECK_FALSE(p.reason.empty());
      bool beside_certified = false;
      for (const auto& q : r.points)
        beside_certified = beside_certified || (q.status == Status::certified && q.type == p.type &&
                                                std::hypot(q.center[0] - p.center[0], q.center[1] - p.center[1]) < 1e-6);
      CHECK(beside_certified);
    }
}
TEST_CASE("region medial: ellipse-dumbbell-hole: similarities, reversed curves, knots and hole order change nothing") {
  check_metamorphic("ellipse-dumbbell-hole");
}

TEST_CASE("region medial: ring-concentric: every certified point checked independently, one cycle") {
  // Nearly constant width (two scaled copies of one near-circle): many close sinks and sources along the cycle.
  const Shape s = read_shape("ring-concentric");
  const MedialResult r = solve(s);
  check_independently(s, r);
  const Counts c = counts(r);
  if (c.degenerate == 0) CHECK(c.end - c.junction == 0);
  for (const auto& p : r.points)
    if (p.status == Status::degenerate) CHECK_FALSE(p.reason.empty());
}

TEST_CASE("region medial: ring-near-circles-32: a nearly circular ring is decided, every point checked independently") {
  const Shape s = read_shape("ring-near-circles-32");
  const MedialResult r = solve(s);
  check_independently(s, r);
  const Counts c = counts(r);
  CHECK(c.degenerate == 0);
  CHECK(c.end == 0);
  CHECK(c.junction == 0);
  // One foot on each circle per point, sinks and sources alternating around the cycle.
  std::vector<std::pair<double, Role>> around;
  for (const auto& p : r.points) {
    REQUIRE(p.type == PointType::distance_critical);
    REQUIRE(p.feet.size() == 2);
    CHECK(p.feet[0].curve != p.feet[1].curve);
    around.push_back({std::atan2(p.center[1], p.center[0]), *p.role});
  }
  CHECK(around.size() == 64);
  std::sort(around.begin(), around.end());
  for (std::size_t i = 0; i < around.size(); ++i) CHECK(around[i].second != around[(i + 1) % around.size()].second);
}

TEST_CASE("region medial: frame-parallel-edges: constant width between parallel straight pieces is degenerate, not certified") {
  const Shape s = read_shape("frame-parallel-edges");
  const MedialResult r = solve(s);
  check_independently(s, r);
  int degenerate_dc = 0;
  for (const auto& p : r.points) {
    if (p.type != PointType::distance_critical) continue;
    INFO(p.id);
    // Every distance-critical disk here has one foot on each curve, on a pair of parallel straight sides.
    CHECK(p.status == Status::degenerate);
    CHECK(p.reason.find("not isolated") != std::string::npos);
    std::vector<int> curves;
    for (const auto& f : p.feet) curves.push_back(f.curve);
    CHECK(std::count(curves.begin(), curves.end(), 0) >= 1);
    CHECK(std::count(curves.begin(), curves.end(), 1) >= 1);
    degenerate_dc += p.status == Status::degenerate;
  }
  CHECK(degenerate_dc == 4);  // one per side
}

TEST_CASE("region medial: ellipse-two-holes: similarities, reversed curves and hole order change nothing") {
  check_metamorphic("ellipse-two-holes");
}
TEST_CASE("region medial: ellipse-three-holes: similarities, reversed curves and hole order change nothing") {
  check_metamorphic("ellipse-three-holes");
}
TEST_CASE("region medial: plate-two-holes: similarities, reversed curves and hole order change nothing") {
  check_metamorphic("plate-two-holes");
}

TEST_CASE("region medial: a region without holes is its outer curve, byte for byte") {
  const std::string curve = fixture("curves/dumbbell-neck-source.curve.json");
  const LoadedRegion as_curve = load_region_file(curve);
  CHECK(to_json_text(solve_exact(as_curve)) == to_json_text(solve_exact(load_curve_file(curve))));
  const std::string text = gsm::testing::slurp(curve);
  const std::string region = R"({"schema": "gsm.region/1", "holes": [], "outer": )" + text + "}";
  CHECK(to_json_text(solve_exact(load_region(parse_json_text(region, "r"), "r"))) ==
        to_json_text(solve_exact(load_curve_file(curve))));
}

TEST_CASE("region medial: feet name their curve in the JSON, which reads back") {
  const MedialResult r = solve(read_shape("ellipse-two-holes"));
  const std::string json = to_json_text(r);
  CHECK(json.find("\"holes_reversed\": [\n  true,\n  false\n ]") != std::string::npos);
  CHECK(json.find("\"curve\": 2") != std::string::npos);
  const MedialResult back = medial_result_from_json_text(json, "r");
  REQUIRE(back.points.size() == r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i)
    for (std::size_t k = 0; k < r.points[i].feet.size(); ++k) CHECK(back.points[i].feet[k].curve == r.points[i].feet[k].curve);
  CHECK(back.holes_reversed == r.holes_reversed);
  // A plain curve's result has neither.
  const std::string plain = to_json_text(solve_exact(load_curve_file(fixture("curves/dumbbell-neck-source.curve.json"))));
  CHECK(plain.find("\"curve\"") == std::string::npos);
  CHECK(plain.find("holes_reversed") == std::string::npos);
}

TEST_CASE("region walk: ellipse-one-hole: one cycle, every edge between its points' radii") { check_walk("ellipse-one-hole", 1); }
TEST_CASE("region walk: ellipse-two-holes: two cycles, every edge between its points' radii") { check_walk("ellipse-two-holes", 2); }
TEST_CASE("region walk: ellipse-three-holes: three cycles, every edge between its points' radii") { check_walk("ellipse-three-holes", 3); }
TEST_CASE("region walk: plate-two-holes: two cycles, every edge between its points' radii") { check_walk("plate-two-holes", 2); }
TEST_CASE("region walk: ring-concentric: one cycle, every edge between its points' radii") { check_walk("ring-concentric", 1); }
TEST_CASE("region medial: circle-offset-hole: a source and a sink, certified, checked independently, one cycle") {
  check_region("circle-offset-hole", 1, {});
}
TEST_CASE("region walk: circle-offset-hole: two points joined by two edges, each with one side on each curve") {
  check_walk("circle-offset-hole", 1);
  const Shape s = read_shape("circle-offset-hole");
  const LoadedRegion region = load_region(parse_json_text(text(s), "region"), "region");
  const MedialResult r = solve_exact(region);
  REQUIRE(r.points.size() == 2);
  for (const auto& p : r.points) CHECK(p.type == PointType::distance_critical);
  const TourTopology walk = region_tour_topology(r, {region.curves[0].exact.period(), region.curves[1].exact.period()});
  REQUIRE(walk.valid);
  REQUIRE(walk.edges.size() == 2);
  for (const auto& e : walk.edges) {
    CHECK(e.from != e.to);
    const int first = r.points[e.start[0].point].feet[e.start[0].foot].curve;
    const int second = r.points[e.start[1].point].feet[e.start[1].foot].curve;
    CHECK(first != second);  // one edge sweeps an arc of the outer curve and one of the hole, not two of one curve
  }
  // The two edges leave each point by its two feet, one each.
  CHECK(walk.edges[0].start[0].foot != walk.edges[1].start[0].foot);
}
