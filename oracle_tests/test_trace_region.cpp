// Tracing across a region's curves (trace_medial_edges(FastRegion), add_medial_edges(LoadedRegion)) on the exact
// path's points: every edge of the boundary walk confirmed by a traced one; every traced sample checked here
// independently of the tracer (its centre at distance r from its two feet, evaluated on the input curves the test
// parses itself, and no point of a dense sampling of any curve closer than r); the graph connected with h
// independent cycles; a region's result JSON round-trips; the one-curve region is the single-curve tracer's result.
// Then the mid-structure of a region (cycles kept below ε, contracted above) and the 40 MPEG-7 shapes whose holes
// gsm fit keeps.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "oracle_tests/cli_run.hpp"
#include "reference/checker/checker.hpp"
#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/medial_result.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/topology/medial_topology.hpp"
#include "robust/cli/medial_edges.hpp"
#include "robust/fit/region_fit.hpp"
#include "robust/fit/shape_fit.hpp"
#include "robust/medial/midstructure.hpp"

using namespace gsm;
namespace fs = std::filesystem;

namespace {

// The region's curves as the input gives them (not reversed, not moved): parsed here, evaluated by the project's
// evaluator (itself tested against exact rationals in test_core_curve_eval).
std::vector<CurveEvaluator> input_curves(const JsonValue& document) {
  std::vector<const JsonValue*> curves{document.find("outer")};
  for (const auto& h : document.find("holes")->items) curves.push_back(&h);
  std::vector<CurveEvaluator> out;
  for (const JsonValue* c : curves) {
    const RationalCurve exact = parse_curve_fields(*c, "test");
    BSplineCurve<double> d;
    d.degree = exact.degree;
    for (const auto& p : exact.control_points) d.control_points.push_back({to_double(p[0]), to_double(p[1])});
    for (const auto& t : exact.knots) d.knots.push_back(to_double(t));
    out.emplace_back(d);
  }
  return out;
}

struct Traced {
  std::string name;
  LoadedRegion region;
  MedialResult result;  // exact points with the edges add_medial_edges gave them
  GraphReport graph;
  TourTopology walk;    // the boundary walk, computed here from the exact points alone
  std::vector<CurveEvaluator> curves;
};

Traced trace(const std::string& name, const JsonValue& document) {
  Traced t{name, load_region(document, name), {}, {}, {}, input_curves(document)};
  t.result = solve_exact(t.region);
  std::vector<Rational> periods;
  for (const auto& c : t.region.curves) periods.push_back(c.exact.period());
  t.walk = region_tour_topology(t.result, periods);
  t.graph = add_medial_edges(t.region, t.result);
  return t;
}

std::size_t index_of(const MedialResult& r, const std::string& id) {
  for (std::size_t i = 0; i < r.points.size(); ++i)
    if (r.points[i].id == id) return i;
  FAIL("no point " << id);
  return 0;
}

// Connected, with #edges - #points + 1 independent cycles (loops and parallel edges count).
std::size_t independent_cycles(const MedialResult& r, bool& connected) {
  std::vector<std::size_t> parent(r.points.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::size_t components = r.points.size();
  for (const auto& e : r.edges) {
    const std::size_t a = root(index_of(r, e.from)), b = root(index_of(r, e.to));
    if (a != b) parent[a] = b, --components;
  }
  connected = components == 1;
  return r.edges.size() + 1 - r.points.size();
}

// The walk's edges are exactly the result's, as pairs of points (a multiset).
bool edges_are_the_walks(const Traced& t) {
  std::multiset<std::pair<std::string, std::string>> walk, edges;
  auto pair = [](const std::string& a, const std::string& b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
  for (const auto& w : t.walk.edges) walk.insert(pair(t.result.points[w.from].id, t.result.points[w.to].id));
  for (const auto& e : t.result.edges) edges.insert(pair(e.from, e.to));
  return walk == edges;
}

struct SampleErrors {
  double foot = 0;    // worst | |centre - C(u)| - r | over both feet of every sample
  double inside = 0;  // worst r - (distance from the centre to the densely sampled boundary), when positive
  std::size_t samples = 0;
};

// Every sample of every edge on the medial axis of the region, measured on the input curves. The end samples are
// the transition points themselves (their centre and radius; u1, u2 those of the nearest traced disk; leaving an
// end point, the stepped-off disk's radius), so they are compared with the points, the samples between them with
// the curves.
SampleErrors sample_errors(const Traced& t, int per_span) {
  std::vector<Vec2> dense;
  for (const auto& c : t.curves) {
    const std::size_t n = c.span_count() * static_cast<std::size_t>(per_span);
    for (std::size_t k = 0; k < n; ++k)
      dense.push_back(c.point(c.t0() + c.period() * static_cast<double>(k) / static_cast<double>(n)));
  }
  SampleErrors e;
  for (const auto& edge : t.result.edges) {
    REQUIRE(edge.curves[0] >= 0);
    REQUIRE(edge.curves[1] >= 0);
    REQUIRE(static_cast<std::size_t>(std::max(edge.curves[0], edge.curves[1])) < t.curves.size());
    const auto& from = t.result.points[index_of(t.result, edge.from)];
    const auto& to = t.result.points[index_of(t.result, edge.to)];
    REQUIRE(edge.samples.size() >= 2);
    const double rounding = 1e-12 * t.result.diagonal;  // the unit frame's map and back
    CHECK(norm(Vec2{edge.samples.front()[0], edge.samples.front()[1]} - from.center) < rounding);
    CHECK(norm(Vec2{edge.samples.back()[0], edge.samples.back()[1]} - to.center) < rounding);
    // Leaving an end point, the first radius is the stepped-off bitangent disk's, a little larger.
    if (from.type != PointType::end) CHECK(std::abs(edge.samples.front()[2] - from.radius) < rounding);
    CHECK(std::abs(edge.samples.back()[2] - to.radius) < rounding);
    for (std::size_t i = 1; i + 1 < edge.samples.size(); ++i) {
      const auto& s = edge.samples[i];
      const Vec2 c{s[0], s[1]};
      for (int k = 0; k < 2; ++k) {
        const auto curve = static_cast<std::size_t>(edge.curves[static_cast<std::size_t>(k)]);
        const Vec2 foot = t.curves[curve].point(s[static_cast<std::size_t>(3 + k)]);
        e.foot = std::max(e.foot, std::abs(norm(foot - c) - s[2]));
      }
      double nearest = 1e300;
      for (const Vec2& q : dense) nearest = std::min(nearest, norm(q - c));
      e.inside = std::max(e.inside, s[2] - nearest);
      ++e.samples;
    }
  }
  return e;
}

// What every traced region must show; returns whether tracing confirmed the walk.
bool check_traced(const Traced& t) {
  INFO(t.name);
  for (const auto& n : t.graph.notes) INFO("note: " << n);
  const double diagonal = t.result.diagonal;
  const std::size_t holes = t.region.hole_count();
  REQUIRE(!t.result.edges.empty());
  // Tracing confirms the walk whenever the walk has a graph: the same edges, each with its traced samples.
  if (t.walk.valid) {
    CHECK(t.graph.complete);
    CHECK(t.graph.topology_source == "boundary walk");
    CHECK(edges_are_the_walks(t));
    for (const auto& e : t.result.edges) CHECK(e.samples.size() >= 3);
  }
  bool connected = false;
  if (t.graph.complete) {
    CHECK(independent_cycles(t.result, connected) == holes);
    CHECK(connected);
  }
  const SampleErrors e = sample_errors(t, 50);
  MESSAGE(t.name << ": " << t.result.points.size() << " points, " << t.result.edges.size() << " edges, " << holes
                 << " holes, walk " << std::string(t.walk.valid ? "valid" : "invalid (" + t.walk.reason + ")") << ", "
                 << std::string(t.graph.complete ? "confirmed" : "not confirmed") << "; " << e.samples
                 << " samples: worst foot distance error " << e.foot / diagonal << " x diagonal, worst boundary point inside "
                 << std::max(0.0, e.inside) / diagonal << " x diagonal");
  CHECK(e.foot < 1e-7 * diagonal);
  CHECK(e.inside < 1e-7 * diagonal);
  return t.walk.valid && t.graph.complete;
}

std::vector<fs::path> region_fixtures() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(fs::path(GSM_FIXTURES) / "regions"))
    if (entry.path().string().ends_with(".region.json")) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

Traced trace_fixture(const std::string& stem) {
  const fs::path path = fs::path(GSM_FIXTURES) / "regions" / (stem + ".region.json");
  return trace(stem, parse_json_file(path.string()));
}

}  // namespace

TEST_CASE("region tracing: every fixture's walk edges confirmed where the walk has a graph, every sample on the medial axis") {
  const auto files = region_fixtures();
  REQUIRE(files.size() >= 9);
  int valid = 0, confirmed = 0;
  for (const auto& f : files) {
    const std::string stem = f.filename().string().substr(0, f.filename().string().size() - std::string(".region.json").size());
    const Traced t = trace(stem, parse_json_file(f.string()));
    valid += t.walk.valid;
    confirmed += check_traced(t);
    // The walk fails only where the exact path left points degenerate (so no walk is claimed there).
    if (!t.walk.valid)
      CHECK(std::any_of(t.result.points.begin(), t.result.points.end(),
                        [](const TransitionPoint& p) { return p.status == Status::degenerate; }));
  }
  MESSAGE(confirmed << " of " << files.size() << " fixtures confirmed by tracing; " << valid << " have a walk");
  CHECK(confirmed == valid);
  CHECK(valid >= 7);
}

TEST_CASE("region tracing: a region's result JSON round-trips, edges naming their curves, single-curve JSON without them") {
  const Traced t = trace_fixture("ellipse-three-holes");
  REQUIRE(t.graph.complete);
  const std::string text = to_json_text(t.result);
  const MedialResult back = medial_result_from_json_text(text, "round trip");
  CHECK(to_json_text(back) == text);
  REQUIRE(back.edges.size() == t.result.edges.size());
  std::set<int> curves;
  for (std::size_t k = 0; k < back.edges.size(); ++k) {
    CHECK(back.edges[k].curves == t.result.edges[k].curves);
    curves.insert(back.edges[k].curves[0]);
    curves.insert(back.edges[k].curves[1]);
  }
  CHECK(curves.size() == 4);  // every curve is swept by some edge
  // A curve index outside the region is refused, naming the field.
  nlohmann::json bad = nlohmann::json::parse(text);
  REQUIRE(bad["edges"][0]["curves"].size() == 2);
  bad["edges"][0]["curves"][1] = 4;
  CHECK_THROWS_WITH_AS(medial_result_from_json_text(bad.dump(), "bad"),
                       doctest::Contains("edges[0].curves: expected [c1, c2]"), InputError);
  // Without them a region's samples could lie on any curve: refused too.
  bad["edges"][0].erase("curves");
  CHECK_THROWS_WITH_AS(medial_result_from_json_text(bad.dump(), "bad"), doctest::Contains("edges[0].curves: missing"),
                       InputError);

  const LoadedCurve curve = load_curve_file(std::string(GSM_FIXTURES) + "/curves/dumbbell-neck-source.curve.json");
  MedialResult single = solve_exact(curve);
  REQUIRE(add_medial_edges(curve, single).complete);
  CHECK(to_json_text(single).find("\"curves\"") == std::string::npos);
}

TEST_CASE("region tracing: a region of one curve traces exactly as the single-curve tracer") {
  for (const char* name : {"dumbbell-neck-source", "clockwise-ellipse-reversed"}) {
    const std::string path = std::string(GSM_FIXTURES) + "/curves/" + name + ".curve.json";
    const LoadedRegion region = load_region_file(path);
    REQUIRE(region.hole_count() == 0);
    const MedialResult exact = solve_exact(region.outer());
    MedialResult by_curve = exact, by_region = exact;
    add_medial_edges(region.outer().fast_view(), by_curve);
    trace_medial_edges(region.fast_view(), by_region);
    INFO(name);
    CHECK(!by_curve.edges.empty());
    CHECK(to_json_text(by_region) == to_json_text(by_curve));
  }
}

TEST_CASE("region tracing: the ring traced alone: one cycle of 16 points, each joined to its two neighbours") {
  // The ring: 16 distance-critical points on one cycle, each edge sweeping an arc of the outer curve and one of the
  // hole, as a fast result's edges would come (no walk).
  Traced t = trace_fixture("ring-concentric");
  MedialResult traced = t.result;
  const GraphReport alone = add_medial_edges(t.region.fast_view(), traced);
  CHECK(alone.topology_source == "tracing");
  CHECK(alone.complete);
  bool connected = false;
  CHECK(independent_cycles(traced, connected) == 1);
  CHECK(connected);
  // Every point has degree 2, on two different edges sweeping the outer curve and the hole.
  std::map<std::string, int> degree;
  for (const auto& e : traced.edges) {
    ++degree[e.from], ++degree[e.to];
    CHECK(std::min(e.curves[0], e.curves[1]) == 0);
    CHECK(std::max(e.curves[0], e.curves[1]) == 1);
  }
  for (const auto& p : traced.points) CHECK(degree[p.id] == 2);
}

TEST_CASE("region tracing: an eccentric annulus: two points joined by two edges, each its own, also to the checker") {
  // O(4, 0, 0) with the hole O(1.5, 1, 0.5) (circle-offset-hole): the narrowest and the widest gap, a source
  // and a sink, joined by a medial curve on either side of the hole.
  const std::string text =
      R"({"schema": "gsm.region/1", "outer": {"degree": 3, "control_points": [[4, 0], [2.8, 2.8], [0, 4], [-2.8, 2.8],)"
      R"( [-4, 0], [-2.8, -2.8], [0, -4], [2.8, -2.8]]}, "holes": [{"degree": 3, "control_points": [[2.05, -0.55],)"
      R"( [1, -1], [-0.05, -0.55], [-0.5, 0.5], [-0.05, 1.55], [1, 2], [2.05, 1.55], [2.5, 0.5]]}]})";
  const JsonValue document = parse_json_text(text, "eccentric annulus");
  Traced t{"eccentric annulus", load_region(document, "eccentric annulus"), {}, {}, {}, input_curves(document)};
  t.result = solve_exact(t.region);
  REQUIRE(t.result.points.size() == 2);
  t.graph = add_medial_edges(t.region.fast_view(), t.result);  // tracing alone, as for a fast result
  t.walk.reason = "not used: the edges are traced alone";
  CHECK(t.graph.complete);
  REQUIRE(t.result.edges.size() == 2);
  for (const auto& e : t.result.edges) CHECK(std::set<std::string>{e.from, e.to} == std::set<std::string>{"D0", "D1"});
  check_traced(t);
  // The two medial curves run on opposite sides of the hole: their middle samples lie on either side of the line
  // through the two points.
  const Vec2 a = t.result.points[0].center, b = t.result.points[1].center;
  auto side = [&](const MedialEdge& e) {
    const auto& m = e.samples[e.samples.size() / 2];
    return cross(b - a, Vec2{m[0], m[1]} - a);
  };
  CHECK(side(t.result.edges[0]) * side(t.result.edges[1]) < 0);

  // The checker on a topology of two edges between the same points: each exact edge compared with its own samples.
  TourTopology two;
  two.valid = true;
  for (const auto& e : t.result.edges) {
    TourEdge w;
    w.from = index_of(t.result, e.from);
    w.to = index_of(t.result, e.to);
    two.edges.push_back(w);
  }
  CheckOptions options;
  options.period = to_double(t.region.outer().exact.period());
  options.hole_periods = {to_double(t.region.curves[1].exact.period())};
  const CheckReport same = check_candidate(t.result, two, t.result, options);
  CHECK(same.agree);
  REQUIRE(same.edges.size() == 2);
  for (const auto& v : same.edges) CHECK(v.kind == EdgeVerdict::Kind::matched);
  MedialResult swapped = t.result;
  std::swap(swapped.edges[0], swapped.edges[1]);
  CHECK(check_candidate(t.result, two, swapped, options).agree);
  MedialResult doubled = t.result;
  doubled.edges[1] = doubled.edges[0];  // one side of the hole twice, the other not at all
  const CheckReport wrong = check_candidate(t.result, two, doubled, options);
  CHECK_FALSE(wrong.agree);
  CHECK(std::count_if(wrong.edges.begin(), wrong.edges.end(),
                      [](const EdgeVerdict& v) { return v.kind == EdgeVerdict::Kind::geometry_error; }) == 1);
}

long cycles(const MidStructure& m) { return static_cast<long>(m.edges.size()) - static_cast<long>(m.nodes.size()) + 1; }

TEST_CASE("region mid-structure: a hole's cycle kept below its length, contracted above it") {
  // One hole: its cycle a loop at the junction once the distance-critical points are merged away, beside the end
  // point's leaf edge.
  const Traced t = trace_fixture("ellipse-one-hole");
  REQUIRE(t.graph.complete);
  const Vec2 centroid = region_centroid(t.region.fast_view());
  const MidStructure fine = simplify_medial_graph(t.result, 1e-3, centroid, 1.0);
  REQUIRE(cycles(fine) == 1);
  double loop = 0, leaf = 0;
  for (const auto& e : fine.edges) (e.from == e.to ? loop : leaf) = e.length;
  REQUIRE(loop > leaf);
  REQUIRE(leaf > 0);
  const MidStructure kept = simplify_medial_graph(t.result, 0.99 * loop, centroid, 1.0);
  CHECK(cycles(kept) == 1);
  CHECK(kept.nodes.size() == 1);  // the leaf edge is shorter than epsilon: gone, its end point with it
  const MidStructure gone = simplify_medial_graph(t.result, 1.01 * loop, centroid, 1.0);
  REQUIRE(gone.nodes.size() == 1);
  CHECK(gone.edges.empty());
  CHECK(gone.nodes[0].type == "centroid");
  // keep_holes (the sweep's): the cycle shorter than epsilon stays a loop at one node.
  const MidStructure held = simplify_medial_graph(t.result, 1.01 * loop, centroid, 1.0, LeafMeasure::erosion, true);
  REQUIRE(held.nodes.size() == 1);
  CHECK(cycles(held) == 1);
  CHECK(held.edges.size() == 1);
}

TEST_CASE("region mid-structure: two holes' cycles kept at small epsilon, one at the other's length, then the centroid") {
  const Traced t = trace_fixture("ellipse-two-holes");
  REQUIRE(t.graph.complete);
  const Vec2 centroid = region_centroid(t.region.fast_view());
  const MidStructure fine = simplify_medial_graph(t.result, 1e-3, centroid, 1.0);
  CHECK(cycles(fine) == 2);
  double total = 0;
  for (const auto& e : fine.edges) total += e.length;
  // Two junctions joined by three edges: each hole's cycle two of them, the two cycles sharing the shortest. Between
  // the two cycles' lengths only the shorter goes; the longer stays, a loop, with the shared edge contracted.
  REQUIRE(fine.edges.size() == 3);
  std::vector<double> lengths;
  for (const auto& e : fine.edges) lengths.push_back(e.length);
  std::sort(lengths.begin(), lengths.end());
  const double shorter = lengths[0] + lengths[1], longer = lengths[0] + lengths[2];
  REQUIRE(shorter < longer);
  const MidStructure one = simplify_medial_graph(t.result, 0.5 * (shorter + longer), centroid, 1.0);
  CHECK(cycles(one) == 1);
  REQUIRE(one.edges.size() == 1);
  CHECK(one.edges[0].from == one.edges[0].to);
  CHECK(one.edges[0].length == doctest::Approx(lengths[2]));
  const MidStructure past = simplify_medial_graph(t.result, 1.01 * longer, centroid, 1.0);
  CHECK(past.nodes.size() == 1);
  CHECK(past.edges.empty());
  const MidStructure none = simplify_medial_graph(t.result, 2 * total, centroid, 1.0);
  REQUIRE(none.nodes.size() == 1);
  CHECK(none.nodes[0].type == "centroid");
  CHECK(none.edges.empty());

  // The centroid of the outer region less the holes, by the shoelace formula on dense polygons of the input curves
  // (holes subtracted whatever their input orientation).
  double area = 0, mx = 0, my = 0;
  for (std::size_t k = 0; k < t.curves.size(); ++k) {
    const auto& c = t.curves[k];
    const std::size_t n = c.span_count() * 400;
    double a = 0, x = 0, y = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = c.point(c.t0() + c.period() * static_cast<double>(i) / static_cast<double>(n));
      const Vec2 q = c.point(c.t0() + c.period() * static_cast<double>(i + 1) / static_cast<double>(n));
      const double w = cross(p, q);
      a += w, x += (p[0] + q[0]) * w, y += (p[1] + q[1]) * w;
    }
    const double sign = (a > 0) == (k == 0) ? 1 : -1;
    area += sign * a / 2, mx += sign * x / 6, my += sign * y / 6;
  }
  CHECK(none.nodes[0].center[0] == doctest::Approx(mx / area).epsilon(1e-6));
  CHECK(none.nodes[0].center[1] == doctest::Approx(my / area).epsilon(1e-6));
  const Vec2 outer_only = region_centroid(t.region.outer().fast);
  CHECK(norm(outer_only - centroid) > 1e-3);  // the holes move it

  // The JSON names each foot's curve: the foot's point is that curve's point at its parameter.
  const nlohmann::json j = nlohmann::json::parse(to_json_text(fine));
  std::size_t feet = 0;
  for (const auto& node : j["nodes"])
    for (const auto& f : node["feet"]) {
      REQUIRE(f.contains("curve"));
      const Vec2 p = t.curves.at(f["curve"].get<std::size_t>()).point(f["u"].get<double>());
      CHECK(std::hypot(p[0] - f["point"][0].get<double>(), p[1] - f["point"][1].get<double>()) < 1e-9 * t.result.diagonal);
      ++feet;
    }
  CHECK(feet == 6);  // two junctions of three feet
  // Each edge names its samples' curves (three medial edges joined at merged distance-critical points): every
  // sample's feet at distance r from its centre on the curves named. The joins and ends are transition points whose
  // u1, u2 are the nearest traced disk's, hence the looser bound there.
  double worst = 0, worst_inner = 0;
  for (const auto& e : j["edges"]) {
    REQUIRE(e["curves"].size() == e["samples"].size());
    for (std::size_t i = 0; i < e["samples"].size(); ++i) {
      const auto& s = e["samples"][i];
      const Vec2 c{s[0].get<double>(), s[1].get<double>()};
      bool at_point = false;
      for (const auto& p : t.result.points) at_point = at_point || norm(p.center - c) < 1e-12 * t.result.diagonal;
      for (int k = 0; k < 2; ++k) {
        const Vec2 foot = t.curves.at(e["curves"][i][k].get<std::size_t>()).point(s[3 + k].get<double>());
        const double error = std::abs(norm(foot - c) - s[2].get<double>());
        (at_point ? worst : worst_inner) = std::max(at_point ? worst : worst_inner, error);
      }
    }
  }
  MESSAGE("mid-structure samples: worst foot distance error " << worst_inner / t.result.diagonal << " x diagonal, "
                                                              << worst / t.result.diagonal << " at transition points");
  CHECK(worst_inner < 1e-9 * t.result.diagonal);
  CHECK(worst < 1e-6 * t.result.diagonal);
}

// The 40 MPEG-7 shapes whose holes gsm fit keeps (../shared/shapes/mpeg7, listed by fitting all 400), as regions.
namespace {
const fs::path shared_shapes = fs::path(GSM_SHARED) / "shapes" / "mpeg7";

void mpeg7_regions(const std::vector<std::string>& names) {
  if (!fs::is_directory(shared_shapes)) {
    MESSAGE("../shared/shapes/mpeg7 is not present: the MPEG-7 regions were not traced");
    return;
  }
  int confirmed = 0;
  for (const auto& name : names) {
    const fs::path file = shared_shapes / (name + ".ctx");
    const ShapeFit shape = fit_shape(file.string());
    INFO(name);
    REQUIRE_MESSAGE(!shape.fit.holes.empty(), name << " lost its holes in the fit");
    const std::string origin = file.string() + " (region)";
    const Traced t = trace(name, parse_json_text(fit::region_json_text(shape.fit), origin));
    confirmed += check_traced(t);
  }
  MESSAGE(confirmed << " of " << names.size() << " regions fully confirmed by tracing");
}
}  // namespace

TEST_CASE("region tracing: MPEG-7 birds, cups and horseshoes with holes") {
  mpeg7_regions({"bird-9", "bird-10", "bird-11", "bird-12", "bird-14", "cup-7", "cup-8", "horseshoe-5", "horseshoe-11",
                 "horseshoe-12", "horseshoe-18", "horseshoe-19"});
}
TEST_CASE("region tracing: MPEG-7 butterflies with holes") {
  mpeg7_regions({"butterfly-1", "butterfly-2", "butterfly-3", "butterfly-4", "butterfly-7", "butterfly-8", "butterfly-9",
                 "butterfly-10", "butterfly-11", "butterfly-16", "butterfly-17", "butterfly-20"});
}
TEST_CASE("region tracing: MPEG-7 deer with holes") {
  mpeg7_regions({"deer-1", "deer-2", "deer-3", "deer-4", "deer-5", "deer-6", "deer-7", "deer-8", "deer-9", "deer-10",
                 "deer-11", "deer-12", "deer-13", "deer-16", "deer-17", "deer-20"});
}

TEST_CASE("region CLI: gsm medial --edges and gsm midstructure on a region, exact and fast") {
  const std::string region = std::string(GSM_FIXTURES) + "/regions/ellipse-two-holes.region.json";
  const fs::path dir = gsm::testing::fresh_scratch("trace-region", "cli");
  const auto medial = gsm::testing::run_cli("medial --edges " + region + " -o " + (dir / "medial.json").string());
  REQUIRE(medial.exit_code == 0);
  const nlohmann::json m = nlohmann::json::parse(gsm::testing::slurp(dir / "medial.json"));
  CHECK_FALSE(m.contains("notes"));  // every walk edge confirmed: nothing to report
  REQUIRE(m["edges"].size() == m["points"].size() + 1);  // 7 points, 2 holes
  for (const auto& e : m["edges"]) {
    CHECK(e["curves"].size() == 2);
    CHECK(e["samples"].size() >= 3);
  }
  const auto mid = gsm::testing::run_cli("midstructure " + region + " --epsilon 0.001 --mode exact -o " +
                                         (dir / "mid.json").string());
  INFO(mid.err);
  REQUIRE(mid.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(gsm::testing::slurp(dir / "mid.json"));
  CHECK(s["edges"].size() + 1 == s["nodes"].size() + 2);
  for (const auto& n : s["nodes"])
    for (const auto& f : n["feet"]) CHECK(f.contains("curve"));
  // gsm medial --mode fast --edges: the traced graph of the fast points, h = 2 cycles, every edge on named curves.
  const auto fast_medial = gsm::testing::run_cli("medial --mode fast --edges " + region + " -o " + (dir / "fast.json").string());
  INFO(fast_medial.err);
  REQUIRE(fast_medial.exit_code == 0);
  const nlohmann::json fm = nlohmann::json::parse(gsm::testing::slurp(dir / "fast.json"));
  CHECK_FALSE(fm.contains("notes"));
  CHECK(fm["points"].size() == m["points"].size());
  CHECK(fm["edges"].size() == fm["points"].size() + 1);
  for (const auto& e : fm["edges"]) CHECK(e["curves"].size() == 2);
  // gsm check holds that fast result, points, topology and edge geometry, to the exact path: it agrees.
  const auto checked = gsm::testing::run_cli("check --curve " + region + " " + (dir / "fast.json").string());
  INFO(checked.err);
  CHECK(checked.exit_code == 0);
  // The fast path gives the same structure: as many nodes and edges, every node within 1e-6 of the diagonal of the
  // exact one nearest it, and the region's cycle.
  const auto fast = gsm::testing::run_cli("midstructure " + region + " --epsilon 0.001 --mode fast -o " +
                                          (dir / "mid-fast.json").string());
  INFO(fast.err);
  REQUIRE(fast.exit_code == 0);
  const nlohmann::json f = nlohmann::json::parse(gsm::testing::slurp(dir / "mid-fast.json"));
  CHECK(f["nodes"].size() == s["nodes"].size());
  CHECK(f["edges"].size() == s["edges"].size());
  double size = 0;
  for (const auto& n : s["nodes"]) size = std::max({size, std::fabs(n["center"][0].get<double>()), std::fabs(n["center"][1].get<double>())});
  for (const auto& n : f["nodes"]) {
    double nearest = INFINITY;
    for (const auto& m : s["nodes"])
      nearest = std::min(nearest, std::hypot(n["center"][0].get<double>() - m["center"][0].get<double>(),
                                             n["center"][1].get<double>() - m["center"][1].get<double>()));
    CHECK(nearest <= 1e-6 * (1 + size));
  }
}
