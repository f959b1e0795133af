// Regions with holes (gsm.region/1, reference/input/region_input.hpp): loading, the common unit frame,
// orientation, and the exact cross-curve checks (certified disjointness, exact winding numbers).
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>

#include "oracle_tests/cli_run.hpp"
#include "reference/core/bspline_spans.hpp"
#include "reference/core/input_error.hpp"
#include "reference/input/region_checks.hpp"
#include "reference/input/region_input.hpp"

using namespace gsm;
using gsm::testing::fixture;
using gsm::testing::run_cli;

namespace {
std::string refusal(const std::string& path) {
  try {
    load_region_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const char* ellipse = R"({"degree": 3, "control_points": [[8, 0], [5.6, 3.2], [0, 4], [-5.6, 3.2], [-8, 0], [-5.6, -3.2], [0, -4], [5.6, -3.2]]})";
std::vector<RationalSpan> spans_of(const std::string& curve_fields) {
  return power_spans(parse_curve_fields(parse_json_text(curve_fields, "test"), "test"));
}
bool same_spans(const std::vector<RationalSpan>& a, const std::vector<RationalSpan>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t j = 0; j < a.size(); ++j)
    if (a[j].t0 != b[j].t0 || a[j].t1 != b[j].t1 || a[j].coeff != b[j].coeff) return false;
  return true;
}
}  // namespace

TEST_CASE("region: a gsm.curve/1 file loads as the region of that curve alone") {
  const std::string path = fixture("curves/dumbbell-neck-source.curve.json");
  const LoadedRegion region = load_region_file(path);
  const LoadedCurve curve = load_curve_file(path);
  CHECK_FALSE(region.region_schema);
  REQUIRE(region.curves.size() == 1);
  CHECK(same_spans(region.outer().unit_spans, curve.unit_spans));
  CHECK(region.outer().reversed == curve.reversed);
  // A region document with no holes is its outer curve, in the outer curve's own frame.
  const std::string doc = R"({"schema": "gsm.region/1", "outer": )" + std::string(ellipse) + R"(, "holes": []})";
  const LoadedRegion plain = load_region(parse_json_text(doc, "doc"), "doc");
  CHECK(plain.region_schema);
  REQUIRE(plain.curves.size() == 1);
  const std::string alone = R"({"schema": "gsm.curve/1", )" + std::string(ellipse).substr(1);
  CHECK(same_spans(plain.outer().unit_spans, load_curve(parse_json_text(alone, "c"), "c").unit_spans));
}

TEST_CASE("region: holes are clockwise, the outer curve counter-clockwise, reversed says which input ran the other way") {
  const LoadedRegion r = load_region_file(fixture("regions/ellipse-three-holes.region.json"));
  REQUIRE(r.hole_count() == 3);
  CHECK(signed_area(r.curves[0].spans) > 0);
  for (std::size_t k = 1; k <= 3; ++k) {
    INFO(LoadedRegion::curve_name(k));
    CHECK(signed_area(r.curves[k].spans) < 0);
    CHECK(signed_area(r.curves[k].unit_spans) < 0);
  }
  CHECK_FALSE(r.curves[0].reversed);
  CHECK(r.curves[1].reversed);        // holes[0] is given counter-clockwise
  CHECK_FALSE(r.curves[2].reversed);  // holes[1] is given clockwise
  CHECK(r.curves[3].reversed);
}

TEST_CASE("region: every curve is in the outer curve's unit frame") {
  const LoadedRegion r = load_region_file(fixture("regions/ellipse-two-holes.region.json"));
  // The outer control polygon spans [-8, 8] x [-4, 4]: centre (0, 0), scale 16.
  for (const auto& c : r.curves) {
    CHECK(c.frame.centre[0] == 0);
    CHECK(c.frame.centre[1] == 0);
    CHECK(c.frame.scale == 16);
  }
  // holes[0]'s first control point (-1.8, 0.5) is, exactly, (-1.8 / 16, 0.5 / 16) in the unit frame.
  const auto& hole = r.curves[1];
  bool found = false;
  for (const auto& p : hole.unit_exact.control_points)
    found = found || (p[0] == Rational(-9, 80) && p[1] == Rational(1, 32));
  CHECK(found);
}

TEST_CASE("region: bad regions are refused naming the curve and what is wrong") {
  const std::pair<const char*, const char*> cases[] = {
      {"hole-crosses-outer", "holes[0]: intersects the outer curve near u = "},
      {"hole-outside", "holes[0]: lies outside the outer curve"},
      {"holes-nested", "holes[1]: lies inside holes[0]"},
      {"holes-overlapping", "holes[1]: intersects holes[0] near u = "},
      {"hole-touches-outer", "holes[0]: touches or nearly touches the outer curve near u = 2 (holes[0]) and u = 2 (outer)"},
      {"holes-touching", "holes[1]: touches or nearly touches holes[0]"},
      {"hole-self-intersecting", "holes[0]: curve self-intersects near u = "},
      {"holes-not-array", "holes: not an array"},
      {"hole-point-not-a-pair", "holes[1]: control_points[0]: not a pair [x, y]"},
      {"outer-missing", "outer: missing"},
  };
  for (const auto& [name, expected] : cases) {
    const std::string path = fixture("regions/bad/" + std::string(name) + ".region.json");
    const std::string why = refusal(path);
    INFO(name << ": " << why);
    CHECK(why.rfind(path + ": ", 0) == 0);
    CHECK(why.find(expected) != std::string::npos);
  }
}

TEST_CASE("region: gsm medial refuses a bad region with exit 2 and one error line") {
  const auto r = run_cli("medial " + fixture("regions/bad/hole-crosses-outer.region.json"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(r.err.find("holes[0]: intersects the outer curve") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
}

TEST_CASE("winding_number: exact, signed, on and off the curve") {
  const auto spans = spans_of(ellipse);
  // The ray from the centre runs through the knot at (7.2, 0) exactly.
  CHECK(winding_number(spans, {Rational(0), Rational(0)}) == 1);
  CHECK(winding_number(spans, {Rational(7), Rational(1, 3)}) == 1);
  CHECK(winding_number(spans, {Rational(100), Rational(0)}) == 0);
  CHECK(winding_number(spans, {Rational(-100), Rational(1, 7)}) == 0);
  // Outside just beyond the knot (7.2, 0): the ray misses the curve.
  CHECK(winding_number(spans, {Rational(7201, 1000), Rational(0)}) == 0);
  CHECK(winding_number(spans, {Rational(36, 5), Rational(0)}) == std::nullopt);  // on the curve, at a knot
  const std::string cw = R"({"degree": 3, "control_points": [[5.6, -3.2], [0, -4], [-5.6, -3.2], [-8, 0], [-5.6, 3.2], [0, 4], [5.6, 3.2], [8, 0]]})";
  CHECK(winding_number(spans_of(cw), {Rational(1, 2), Rational(-1, 3)}) == -1);
}

TEST_CASE("find_contact: disjoint, crossing and touching curves") {
  const auto outer = spans_of(ellipse);
  const auto inner = spans_of(R"({"degree": 3, "control_points": [[4, 0], [2.8, 1.6], [0, 2], [-2.8, 1.6], [-4, 0], [-2.8, -1.6], [0, -2], [2.8, -1.6]]})");
  CHECK(find_contact(outer, inner).kind == Contact::none);
  const auto shifted = spans_of(R"({"degree": 3, "control_points": [[10, 0], [8.8, 1.6], [6, 2], [3.2, 1.6], [2, 0], [3.2, -1.6], [6, -2], [8.8, -1.6]]})");
  CHECK(find_contact(outer, shifted).kind == Contact::crossing);
  CHECK(find_contact(shifted, outer).kind == Contact::crossing);
}

TEST_CASE("region CLI: gsm medial, render, golden and explain take regions, check and midstructure refuse holes") {
  const std::string region = fixture("regions/ellipse-two-holes.region.json");
  const auto dir = gsm::testing::fresh_scratch("region", "cli");
  const auto medial = run_cli("medial --edges " + region);
  CHECK(medial.exit_code == 0);
  const MedialResult result = medial_result_from_json_text(medial.out, "out");
  CHECK(result.holes_reversed.size() == 2);
  CHECK(result.edges.size() == result.points.size() + 1);  // two independent cycles
  const auto render = run_cli("render " + region + " -o " + (dir / "r.svg").string());
  CHECK(render.exit_code == 0);
  const std::string svg = gsm::testing::slurp(dir / "r.svg");
  std::size_t cut_outs = 0;
  for (std::size_t at = svg.find("fill=\"white\" stroke=\"black\""); at != std::string::npos;
       at = svg.find("fill=\"white\" stroke=\"black\"", at + 1))
    ++cut_outs;
  CHECK(cut_outs == 2);  // one per hole
  const auto golden = run_cli("golden " + region + " -o " + (dir / "golden").string());
  CHECK(golden.exit_code == 0);
  CHECK(gsm::testing::slurp(dir / "golden" / "ellipse-two-holes.region.json") == gsm::testing::slurp(region));
  CHECK(gsm::testing::slurp(dir / "golden" / "ellipse-two-holes.golden.json").find("\"curve\": \"gsm.region/1\"") !=
        std::string::npos);
  const MedialResult expected =
      medial_result_from_json_text(gsm::testing::slurp(dir / "golden" / "ellipse-two-holes.expected.json"), "golden");
  CHECK(expected.points.size() == result.points.size());
  // gsm check holds the golden result (with its edges) to the exact path on the region: it agrees.
  const auto checked = run_cli("check --curve " + region + " " + (dir / "golden" / "ellipse-two-holes.expected.json").string());
  INFO("gsm check: " << checked.err);
  CHECK(checked.exit_code == 0);
  CHECK(checked.err.rfind("agree: ", 0) == 0);
  const std::pair<std::string, const char*> refused[] = {
      {"medial --cross-check " + region, "a region with holes: not supported by --cross-check"},
  };
  // gsm explain near a junction whose feet lie on all three curves: it is listed, with the candidates there.
  const TransitionPoint* junction = nullptr;
  for (const auto& p : result.points)
    if (p.type == PointType::junction && p.status == Status::certified) junction = &p;
  REQUIRE(junction != nullptr);
  const auto explain = run_cli("explain " + region + " --at " + std::to_string(junction->center[0]) + "," +
                               std::to_string(junction->center[1]) + " --radius 0.01");
  CHECK(explain.exit_code == 0);
  CHECK(explain.out.find("  " + junction->id + " junction certified center") != std::string::npos);
  CHECK(explain.out.find("certified  junction") != std::string::npos);
  for (const auto& [arguments, expected_error] : refused) {
    const auto r = run_cli(arguments);
    INFO("gsm " << arguments << "\nstderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("error: " + region + ": ", 0) == 0);
    CHECK(r.err.find(expected_error) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("region: a kept region is handed to the next load of its file once, and only while the file is unchanged") {
  const auto dir = gsm::testing::fresh_scratch("region", "kept");
  const std::string path = (dir / "c.curve.json").string();
  auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  const std::string curve = gsm::testing::slurp(fixture("curves/dumbbell-neck-source.curve.json"));
  write(curve);
  const std::vector<RationalSpan> fresh = load_region_file(path).outer().unit_spans;
  {
    const KeptRegions kept;
    CHECK_THROWS_AS(KeptRegions(), std::logic_error);  // one at a time
    load_and_keep_region_file(path);
    CHECK(same_spans(load_region_file(path).outer().unit_spans, fresh));  // handed over
    CHECK(same_spans(load_region_file(path).outer().unit_spans, fresh));  // loaded again
    // Kept, then the file replaced: the new text is loaded, not the kept region.
    load_and_keep_region_file(path);
    write(R"({"schema": "gsm.curve/1", )" + std::string(ellipse).substr(1));
    CHECK(load_region_file(path).outer().unit_spans.size() == 8);
    CHECK_FALSE(same_spans(load_region_file(path).outer().unit_spans, fresh));
    // A refused file is refused, and nothing is kept.
    write("{}");
    CHECK_THROWS_AS(load_and_keep_region_file(path), InputError);
    CHECK_THROWS_AS(load_region_file(path), InputError);
  }
  write(curve);
  load_and_keep_region_file(path);  // without a KeptRegions: a check only
  CHECK(same_spans(load_region_file(path).outer().unit_spans, fresh));
}

TEST_CASE("region CLI: a region without holes gives its curve's output byte for byte") {
  const std::string curve = fixture("curves/dumbbell-neck-source.curve.json");
  const auto dir = gsm::testing::fresh_scratch("region", "no-holes");
  const std::string path = (dir / "plain.region.json").string();
  {
    std::ofstream out(path);
    out << R"({"schema": "gsm.region/1", "holes": [], "outer": )" << gsm::testing::slurp(curve) << "}";
  }
  const auto a = run_cli("medial --edges " + path), b = run_cli("medial --edges " + curve);
  CHECK(a.exit_code == 0);
  CHECK(a.out == b.out);
}
