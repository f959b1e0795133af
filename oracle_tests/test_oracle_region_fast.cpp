// The fast path on regions with holes (solve_fast(FastRegion), gsm medial --mode fast): against the exact path on
// every fixture of fixtures/regions (region_compare.hpp), end points on the curves where the region's boundary curves
// towards it, feet at their curves' input parameters (checked by evaluating the input curves here), metamorphic
// invariance (translation, scaling, any curve reversed, re-knotted, holes permuted), and a region without holes
// giving its outer curve's result byte for byte.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "oracle_tests/cli_run.hpp"
#include "oracle_tests/region_shape.hpp"
#include "oracle_tests/region_compare.hpp"
#include "reference/core/curve_eval.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/input/region_input.hpp"
#include "reference/numbers/rational.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/medial/fast_medial.hpp"

using namespace gsm;
using gsm::testing::fixture;
using gsm::testing::Point;
using gsm::testing::Shape;
using gsm::testing::evaluators;
using gsm::testing::shape_size;
using gsm::testing::text;
namespace fs = std::filesystem;

namespace {

LoadedRegion load(const Shape& s) { return load_region(parse_json_text(text(s), "region"), "region"); }
MedialResult fast(const Shape& s) { return solve_fast(load(s).fast_view()); }



// Every foot lies on its curve of the input at its parameter, at the disk's radius from the centre, with the centre
// on the region's side (left of the curve as solved: right of an input that was reversed). An end point's disk is the
// osculating disk there: curvature towards the region 1 / radius.
void check_feet_on_input(const Shape& s, const MedialResult& r) {
  const auto eval = evaluators(s);
  const double tol = 1e-9 * shape_size(s);
  REQUIRE(r.holes_reversed.size() + 1 == s.curves.size());
  for (const auto& p : r.points) {
    INFO(oracle::describe(p));
    for (const auto& f : p.feet) {
      REQUIRE(f.curve >= 0);
      REQUIRE(static_cast<std::size_t>(f.curve) < eval.size());
      const CurveJet j = eval[static_cast<std::size_t>(f.curve)].jet(f.u);
      CHECK(std::hypot(j.p[0] - f.point[0], j.p[1] - f.point[1]) < tol);
      CHECK(std::fabs(std::hypot(p.center[0] - j.p[0], p.center[1] - j.p[1]) - p.radius) < tol);
      const bool reversed = f.curve == 0 ? r.reversed : r.holes_reversed[static_cast<std::size_t>(f.curve - 1)];
      const double sign = reversed ? -1 : 1;
      const double side = j.d1[0] * (p.center[1] - j.p[1]) - j.d1[1] * (p.center[0] - j.p[0]);
      CHECK(sign * side > 0);
      if (p.type == PointType::end) {
        const double speed = std::hypot(j.d1[0], j.d1[1]);
        const double kappa = sign * (j.d1[0] * j.d2[1] - j.d1[1] * j.d2[0]) / (speed * speed * speed);
        CHECK(kappa > 0);
        CHECK(std::fabs(kappa * p.radius - 1) < 1e-7);
      }
    }
  }
}

std::vector<int> curves_with_ends(const MedialResult& r) {
  std::vector<int> out;
  for (const auto& p : r.points)
    if (p.type == PointType::end) out.push_back(p.feet.front().curve);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// p -> scale p + (dx, dy).
struct Move {
  Rational scale = 1, dx = 0, dy = 0;
  Point operator()(const Point& p) const { return {scale * p[0] + dx, scale * p[1] + dy}; }
  Vec2 operator()(const Vec2& p) const {
    return {to_double(scale) * p[0] + to_double(dx), to_double(scale) * p[1] + to_double(dy)};
  }
};

// b is a's result after the move, curve k of a being curve curve_map[k] of b: the same points one to one (type,
// kind, role, status), centres and radii mapped, feet on the mapped curves at the mapped points.
void check_same_points(const MedialResult& a, const MedialResult& b, const Move& t, const std::vector<int>& curve_map,
                       double size) {
  REQUIRE(a.points.size() == b.points.size());
  const double k = to_double(t.scale), tol = 1e-8 * size * k;
  std::vector<bool> used(b.points.size(), false);
  for (const auto& p : a.points) {
    INFO(oracle::describe(p));
    const Vec2 c = t(p.center);
    std::size_t best = b.points.size();
    double best_d = INFINITY;
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      if (used[i] || b.points[i].type != p.type) continue;
      const double d = oracle::distance(b.points[i].center, c);
      if (d < best_d) best_d = d, best = i;
    }
    REQUIRE(best < b.points.size());
    used[best] = true;
    const TransitionPoint& q = b.points[best];
    CHECK(best_d < tol);
    CHECK(std::fabs(q.radius - k * p.radius) < tol);
    CHECK(q.status == p.status);
    CHECK(q.kind == p.kind);
    CHECK(q.role == p.role);
    REQUIRE(q.feet.size() == p.feet.size());
    for (const auto& f : p.feet) {
      double nearest = INFINITY;
      for (const auto& g : q.feet)
        if (g.curve == curve_map[static_cast<std::size_t>(f.curve)])
          nearest = std::min(nearest, oracle::distance(g.point, t(f.point)));
      CHECK(nearest < tol);
    }
  }
}

std::vector<std::string> region_fixtures() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fixture("regions")))
    if (e.is_regular_file() && e.path().string().ends_with(".region.json")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("region fast: every fixture of fixtures/regions agrees with the exact path, feet matched by curve") {
  const auto files = region_fixtures();
  CHECK(files.size() >= 9);
  // How many distinct curves the feet of the fast junctions and distance-critical points lie on: both kinds of
  // partner jump between curves occur, and each was matched against the exact point above.
  std::vector<int> junction_spread(4, 0), critical_spread(3, 0);
  for (const auto& file : files) {
    INFO(file);
    const LoadedRegion region = load_region_file(file);
    const MedialResult exact = solve_exact(region);
    const MedialResult f = solve_fast(region.fast_view());
    const oracle::RegionAgreement a = oracle::check_region_fast_against_exact(f, exact);
    MESSAGE(fs::path(file).filename().string() << ": " << f.points.size() << " fast points, " << exact.points.size()
                                               << " exact; worst centre " << a.center << ", radius " << a.radius
                                               << ", foot " << a.foot << " x diagonal");
    check_feet_on_input(gsm::testing::read_shape_file(file), f);
    for (const auto& p : f.points) {
      std::vector<int> curves = oracle::foot_curves(p);
      const auto distinct = static_cast<std::size_t>(std::unique(curves.begin(), curves.end()) - curves.begin());
      if (p.type == PointType::junction) ++junction_spread.at(distinct);
      if (p.type == PointType::distance_critical) ++critical_spread.at(distinct);
    }
  }
  MESSAGE("fast junctions with feet on 1, 2, 3 curves: " << junction_spread[1] << ", " << junction_spread[2] << ", "
                                                         << junction_spread[3] << "; distance-critical points on 1, 2: "
                                                         << critical_spread[1] << ", " << critical_spread[2]);
  CHECK(junction_spread[2] > 0);
  CHECK(junction_spread[3] > 0);
  CHECK(critical_spread[2] > 0);
}

TEST_CASE("region fast: end points where a curve bends towards the region, on a dented hole too, none on convex holes") {
  // κ towards the region is > 0 on the outer ellipse's tips and on the dumbbell hole's neck (the region reaches into
  // the hole there); a convex (elliptical) hole curves away from the region everywhere.
  const std::pair<const char*, std::vector<int>> cases[] = {
      {"ellipse-one-hole", {0}},
      {"ellipse-two-holes", {}},
      {"ellipse-three-holes", {}},
      {"ellipse-dumbbell-hole", {0, 1}},
      {"plate-two-holes", {0}},
  };
  for (const auto& [name, ends_on] : cases) {
    INFO(name);
    const Shape s = gsm::testing::read_shape_file(fixture(std::string("regions/") + name + ".region.json"));
    const MedialResult r = fast(s);
    CHECK(curves_with_ends(r) == ends_on);
    check_feet_on_input(s, r);
  }
}

TEST_CASE("region fast: translation, scaling, reversed curves, a re-knotted hole and permuted holes change nothing") {
  for (const char* name : {"ellipse-dumbbell-hole", "ellipse-three-holes", "plate-two-holes"}) {
    INFO(name);
    const Shape s = gsm::testing::read_shape_file(fixture(std::string("regions/") + name + ".region.json"));
    const MedialResult r = fast(s);
    const double size = shape_size(s);
    std::vector<int> identity;
    for (std::size_t k = 0; k < s.curves.size(); ++k) identity.push_back(static_cast<int>(k));
    const Move moves[] = {
        {1, Rational(1000001, 3), Rational(-7, 2)},  // translation
        {Rational(1, 100000), 0, 0},                 // scaling
        {Rational(7, 2), 100, -50},                  // both
    };
    for (const auto& t : moves) {
      INFO("scale " << t.scale.get_str() << " by (" << t.dx.get_str() << ", " << t.dy.get_str() << ")");
      Shape moved = s;
      for (auto& c : moved.curves)
        for (auto& p : c) p = t(p);
      const MedialResult m = fast(moved);
      check_same_points(r, m, t, identity, size);
      check_feet_on_input(moved, m);
    }
    for (std::size_t k = 0; k < s.curves.size(); ++k) {
      INFO("curve " << k << " given the other way round");
      Shape flipped = s;
      std::reverse(flipped.curves[k].begin(), flipped.curves[k].end());
      const MedialResult f = fast(flipped);
      check_same_points(r, f, {}, identity, size);
      check_feet_on_input(flipped, f);
      if (k > 0) CHECK(f.holes_reversed[k - 1] != r.holes_reversed[k - 1]);
      else CHECK(f.reversed != r.reversed);
    }
    {
      INFO("knots of the last hole mapped by u -> 100 + u / 3");
      Shape reknotted = s;
      const std::size_t k = s.curves.size() - 1;
      for (std::size_t i = 0; i <= s.curves[k].size(); ++i)
        reknotted.knots[k].push_back(100 + Rational(static_cast<long>(i), 3));
      const MedialResult f = fast(reknotted);
      check_same_points(r, f, {}, identity, size);
      check_feet_on_input(reknotted, f);
    }
    INFO("holes in the opposite order: curve k becomes curve 1 + (h - k)");
    Shape permuted = s;
    std::reverse(permuted.curves.begin() + 1, permuted.curves.end());
    std::vector<int> curve_map{0};
    for (std::size_t k = 1; k < s.curves.size(); ++k) curve_map.push_back(static_cast<int>(s.curves.size() - k));
    const MedialResult p = fast(permuted);
    check_same_points(r, p, {}, curve_map, size);
    check_feet_on_input(permuted, p);
  }
}

TEST_CASE("region fast: a region without holes is its outer curve, byte for byte") {
  int curves = 0;
  for (const auto& e : fs::directory_iterator(fixture("curves"))) {
    const std::string path = e.path().string();
    if (!path.ends_with(".curve.json")) continue;
    INFO(path);
    const LoadedRegion region = load_region_file(path);
    REQUIRE(region.hole_count() == 0);
    const FastCurve curve = region.outer().fast_view();
    if (curve.offset_ratio > max_fast_offset_ratio) continue;  // refused by both
    CHECK(to_json_text(solve_fast(region.fast_view())) == to_json_text(solve_fast(curve)));
    ++curves;
  }
  CHECK(curves >= 20);
}

TEST_CASE("region fast: every curve must be representable in doubles") {
  // ellipse-one-hole moved 1e11 away: 3e10 times its size from the origin, beyond max_fast_offset_ratio.
  Shape s = gsm::testing::read_shape_file(fixture("regions/ellipse-one-hole.region.json"));
  for (auto& c : s.curves)
    for (auto& p : c) p[0] += Rational(100000000000L);
  try {
    fast(s);
    FAIL("no refusal");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("region: outer: the curve lies") == 0);
    CHECK(std::string(e.what()).find("double precision cannot resolve") != std::string::npos);
  }
}

TEST_CASE("region fast: gsm medial --mode fast writes the region's fast result") {
  const std::string region = fixture("regions/ellipse-two-holes.region.json");
  const auto dir = gsm::testing::fresh_scratch("region-fast", "cli");
  const std::string out = (dir / "fast.json").string();
  const auto run = gsm::testing::run_cli("medial --mode fast " + region + " -o " + out);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const std::string written = gsm::testing::slurp(out);
  CHECK(written == to_json_text(solve_fast(load_region_file(region).fast_view())));
  CHECK(written.find("\"mode\": \"fast\"") != std::string::npos);
  CHECK(written.find("\"curve\": 2") != std::string::npos);
  CHECK(written.find("certified") == std::string::npos);
  // A refused region is refused in fast mode as in exact mode: exit 2, one error line naming the curve.
  const auto bad = gsm::testing::run_cli("medial --mode fast " + fixture("regions/bad/holes-nested.region.json"));
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.rfind("error: ", 0) == 0);
  CHECK(bad.err.find("holes[1]: lies inside holes[0]") != std::string::npos);
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
}

TEST_CASE("region fast: a result that breaks #end - #junction = 2 - 2h says it is incomplete") {
  // ellipse-two-holes: no end points, two junctions (2 - 2 x 2 = -2); the fast result carries no note. Without one of
  // its junctions, or with an extra end point, the count breaks; a degenerate point leaves the count undecided.
  const MedialResult r = solve_fast(load_region_file(fixture("regions/ellipse-two-holes.region.json")).fast_view());
  REQUIRE(r.holes_reversed.size() == 2);
  CHECK(r.notes.empty());
  MedialResult lost = r;
  lost.notes.clear();
  const auto junction = std::find_if(lost.points.begin(), lost.points.end(),
                                     [](const TransitionPoint& p) { return p.type == PointType::junction; });
  REQUIRE(junction != lost.points.end());
  lost.points.erase(junction);
  note_broken_tree_count(lost, 2);
  REQUIRE(lost.notes.size() == 1);
  CHECK(lost.notes[0] == "incomplete: 0 end points and 1 junctions, but the medial graph of a region with 2 holes has 2 "
                         "independent cycles, #end - #junction = -2: the fast path missed or added points (features "
                         "below its resolution); --mode exact decides");
  MedialResult complete = r;
  note_broken_tree_count(complete, 2);
  CHECK(complete.notes.empty());
  note_broken_tree_count(complete, 1);  // counted as a region with one hole it is broken
  CHECK(complete.notes.size() == 1);
  MedialResult undecided = lost;
  undecided.notes.clear();
  undecided.points.front().status = Status::degenerate;
  note_broken_tree_count(undecided, 2);
  CHECK(undecided.notes.empty());
}
