// Medial topology two ways: the exact boundary walk and the fast tracing must agree on every non-degenerate
// fixture; the checker accepts the exact result itself and catches planted errors.
#include <doctest/doctest.h>

#include <set>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/checker/checker.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/topology/medial_topology.hpp"
#include "reference/core/curve_eval.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/cli/medial_edges.hpp"

using namespace gsm;

namespace {

using Pairs = std::set<std::pair<std::string, std::string>>;

Pairs pairs_of(const std::vector<MedialEdge>& edges) {
  Pairs p;
  for (const auto& e : edges) p.insert(e.from < e.to ? std::make_pair(e.from, e.to) : std::make_pair(e.to, e.from));
  return p;
}

LoadedCurve fixture_curve(const std::string& name) {
  return load_curve_file(std::string(GSM_FIXTURES) + "/curves/" + name + ".curve.json");
}

// Fixtures whose exact results have no degenerate point.
const char* const clean_fixtures[] = {"ellipse-two-ends-one-sink", "dumbbell-neck-source", "star-five-arms-junctions",
                                      "near-degenerate-square-split-center", "nonuniform-knots-ellipse-smooth-ends",
                                      "clockwise-ellipse-reversed", "rational-string-coordinates"};

}  // namespace

TEST_CASE("the boundary walk's topology equals the traced one") {
  for (const char* name : clean_fixtures) {
    INFO(name);
    const LoadedCurve curve = fixture_curve(name);
    MedialResult exact = solve_exact(curve);
    for (const auto& p : exact.points) REQUIRE_MESSAGE(p.status == Status::certified, gsm::oracle::describe(p));
    const TourTopology walk = tour_topology(exact, curve.exact.period());
    REQUIRE_MESSAGE(walk.valid, walk.reason);
    std::vector<MedialEdge> walk_edges;
    for (const auto& e : walk.edges) walk_edges.push_back({exact.points[e.from].id, exact.points[e.to].id, {}});
    const TraceReport traced = trace_medial_edges(curve.fast_view(), exact);
    CHECK_MESSAGE(traced.complete(), traced.lost.size() << " branches lost");
    CHECK(pairs_of(exact.edges) == pairs_of(walk_edges));
    CHECK(exact.edges.size() + 1 == exact.points.size());
  }
}

TEST_CASE("fast results get a complete tree by tracing, with dense samples ending on the points") {
  for (const char* name : clean_fixtures) {
    INFO(name);
    const LoadedCurve curve = fixture_curve(name);
    MedialResult fast = solve_fast(curve.fast_view());
    const GraphReport graph = add_medial_edges(curve, fast);
    CHECK(graph.topology_source == "tracing");
    CHECK_MESSAGE(graph.complete, (graph.notes.empty() ? "" : graph.notes.front()));
    for (const auto& e : fast.edges) {
      REQUIRE(e.samples.size() >= 3);
      const auto from = std::find_if(fast.points.begin(), fast.points.end(), [&](const auto& p) { return p.id == e.from; });
      const auto to = std::find_if(fast.points.begin(), fast.points.end(), [&](const auto& p) { return p.id == e.to; });
      CHECK(gsm::oracle::distance({e.samples.front()[0], e.samples.front()[1]}, from->center) < 1e-9 * fast.diagonal);
      CHECK(gsm::oracle::distance({e.samples.back()[0], e.samples.back()[1]}, to->center) < 1e-9 * fast.diagonal);
      for (const auto& s : e.samples) CHECK(s[2] > 0);
    }
  }
}

// Nearly circular slice curves of the bundled torus and sphere (fixtures/slice-curves/SOURCES.md), each of which
// once left the fast tree incomplete; the checker compares against the exact points and the boundary walk. Every
// branch leaves its own point: near their end points the step off the osculating disk used to be lost when F did not
// round to exactly 0 (accepted now at F's own rounding), and was then only accounted for from the other end.
TEST_CASE("nearly circular slice curves: the fast path's traced tree is complete and the checker accepts it") {
  for (const char* name : {"torus-slice0-c0", "torus-slice1-c0", "torus-slice22-c1", "sphere-slice0-c0"}) {
    INFO(name);
    const LoadedCurve curve = load_curve_file(std::string(GSM_FIXTURES) + "/slice-curves/" + name + ".curve.json");
    MedialResult exact = solve_exact(curve);
    add_medial_edges(curve, exact);
    const TourTopology walk = tour_topology(exact, curve.exact.period());
    REQUIRE_MESSAGE(walk.valid, walk.reason);
    MedialResult fast = solve_fast(curve.fast_view());
    CHECK(fast.notes.empty());
    const GraphReport graph = add_medial_edges(curve, fast);
    CHECK_MESSAGE(graph.complete, (graph.notes.empty() ? "" : graph.notes.front()));
    CHECK_MESSAGE(graph.notes.empty(), (graph.notes.empty() ? "" : graph.notes.front()));
    CheckOptions options;
    options.period = to_double(curve.exact.period());
    const CheckReport report = check_candidate(exact, walk, fast, options);
    CHECK_MESSAGE(report.agree, report_summary(report));
  }
}

TEST_CASE("a branch lost from its own point is accounted for by the medial curve traced into it from the other end") {
  // On this degree-2 curve with curvature jumps the corrector fails on the first step from two end points; the
  // junctions' branches reach them, so the tree is complete and the notes say from where.
  const LoadedCurve curve = fixture_curve("degree2-nonuniform-curvature-jumps");
  MedialResult fast = solve_fast(curve.fast_view());
  const GraphReport graph = add_medial_edges(curve, fast);
  CHECK(graph.complete);
  REQUIRE_FALSE(graph.notes.empty());
  for (const auto& note : graph.notes) {
    INFO(note);
    CHECK(note.find("accounted for by the curve traced from") != std::string::npos);
  }
}

TEST_CASE("a lost branch that no curve from its other end accounts for leaves the traced graph incomplete") {
  // Without one of its end points, the branch of a junction towards it arrives nowhere.
  const LoadedCurve curve = load_curve_file(std::string(GSM_FIXTURES) + "/slice-curves/torus-slice0-c0.curve.json");
  MedialResult fast = solve_fast(curve.fast_view());
  REQUIRE(add_medial_edges(curve, fast).complete);
  const auto end = std::find_if(fast.points.begin(), fast.points.end(), [](const auto& p) { return p.type == PointType::end; });
  fast.points.erase(end);
  const GraphReport graph = add_medial_edges(curve, fast);
  CHECK_FALSE(graph.complete);
  CHECK(fast.edges.size() + 1 == fast.points.size());  // edges alone would not tell
  REQUIRE_FALSE(graph.notes.empty());
  CHECK(graph.notes.front().find("accounted for") == std::string::npos);
}

TEST_CASE("exact results: every boundary-walk edge is confirmed by tracing") {
  const LoadedCurve curve = fixture_curve("dumbbell-neck-source");
  MedialResult exact = solve_exact(curve);
  const GraphReport graph = add_medial_edges(curve, exact);
  CHECK(graph.topology_source == "boundary walk");
  CHECK(graph.complete);
  CHECK(graph.notes.empty());
  CHECK(exact.edges.size() == 6);
  // Refined samples lie on the bitangent locus to double precision: |C(u1) + r N1 - C(u2) - r N2| ~ 1e-16.
  const CurveEvaluator eval(curve.fast);
  double worst = 0;
  for (const auto& e : exact.edges) {
    CHECK(e.samples.size() > 3);
    for (std::size_t k = 1; k + 1 < e.samples.size(); ++k) {
      const auto& s = e.samples[k];
      const CurveJet a = eval.jet(s[3]), b = eval.jet(s[4]);
      const double la = std::hypot(a.d1[0], a.d1[1]), lb = std::hypot(b.d1[0], b.d1[1]);
      const double fx = a.p[0] - s[2] * a.d1[1] / la - b.p[0] + s[2] * b.d1[1] / lb;
      const double fy = a.p[1] + s[2] * a.d1[0] / la - b.p[1] - s[2] * b.d1[0] / lb;
      worst = std::max(worst, std::hypot(fx, fy));
      CHECK(std::hypot(s[0] - (a.p[0] - s[2] * a.d1[1] / la), s[1] - (a.p[1] + s[2] * a.d1[0] / la)) < 1e-13 * exact.diagonal);
    }
  }
  CHECK(worst < 1e-13 * exact.diagonal);
}

TEST_CASE("the checker agrees with the exact result itself and catches planted errors") {
  const LoadedCurve curve = fixture_curve("dumbbell-neck-source");
  MedialResult exact = solve_exact(curve);
  add_medial_edges(curve, exact);
  const TourTopology walk = tour_topology(exact, curve.exact.period());
  REQUIRE(walk.valid);
  CheckOptions options;
  options.period = to_double(curve.exact.period());
  auto verdicts = [&](const MedialResult& candidate) { return check_candidate(exact, walk, candidate, options); };
  auto has = [](const CheckReport& r, PointVerdict::Kind kind) {
    return std::any_of(r.points.begin(), r.points.end(), [&](const auto& v) { return v.kind == kind; });
  };
  CHECK(verdicts(exact).agree);

  MedialResult fast = solve_fast(curve.fast_view());
  add_medial_edges(curve, fast);
  const CheckReport fast_report = verdicts(fast);
  CHECK_MESSAGE(fast_report.agree, report_summary(fast_report));

  MedialResult dropped = exact;
  dropped.points.erase(dropped.points.begin() + 2);
  CHECK_FALSE(verdicts(dropped).agree);
  CHECK(has(verdicts(dropped), PointVerdict::Kind::missing));

  MedialResult moved = exact;
  moved.points[4].center[0] += 1e-6 * exact.diagonal;
  CHECK_FALSE(verdicts(moved).agree);

  MedialResult flipped = exact;
  for (auto& p : flipped.points)
    if (p.role) p.role = *p.role == Role::source ? Role::sink : Role::source;
  CHECK_FALSE(verdicts(flipped).agree);
  CHECK(has(verdicts(flipped), PointVerdict::Kind::wrong_role));

  MedialResult without_edge = exact;
  without_edge.edges.pop_back();
  const CheckReport edge_report = verdicts(without_edge);
  CHECK_FALSE(edge_report.agree);
  CHECK(std::count_if(edge_report.edges.begin(), edge_report.edges.end(),
                      [](const auto& e) { return e.kind == EdgeVerdict::Kind::missing; }) == 1);
  CHECK_FALSE(edge_report.degree_differences.empty());

  MedialResult extra = exact;
  TransitionPoint bogus = extra.points.front();
  bogus.id = "E9";
  bogus.center = {0.1, 0.2};
  extra.points.push_back(bogus);
  const CheckReport extra_report = verdicts(extra);
  CHECK_FALSE(extra_report.agree);
  CHECK(std::any_of(extra_report.points.begin(), extra_report.points.end(),
                    [](const auto& v) { return v.kind == PointVerdict::Kind::extra && v.candidate->id == "E9"; }));

  MedialResult retyped = exact;
  for (auto& p : retyped.points)
    if (p.type == PointType::distance_critical) {
      p.type = PointType::junction;
      p.role.reset();
    }
  CHECK(has(verdicts(retyped), PointVerdict::Kind::wrong_type));

  MedialResult no_edges = exact;
  no_edges.edges.clear();
  const CheckReport skipped = verdicts(no_edges);
  CHECK(skipped.agree);
  CHECK_FALSE(skipped.skipped.empty());
}
