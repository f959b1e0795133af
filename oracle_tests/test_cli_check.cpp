// gsm check as another implementation's author uses it: errors planted into the exact result's own JSON, each
// asserting the verdict on the planted point, the report's location data and the exit code.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "oracle_tests/cli_run.hpp"
#include "oracle_tests/xml_check.hpp"

using gsm::testing::fixture;
using gsm::testing::run_cli;
using gsm::testing::slurp;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return gsm::testing::fresh_scratch("check", name); }

struct Checked {
  int exit_code = -1;
  std::string err;
  json report;
};

Checked check(const fs::path& dir, const std::string& curve, const json& candidate, const std::string& options = "") {
  static int counter = 0;
  const fs::path in = dir / ("candidate" + std::to_string(counter) + ".json");
  const fs::path out = dir / ("report" + std::to_string(counter++) + ".json");
  std::ofstream(in) << candidate.dump();
  const auto r = run_cli("check --curve " + curve + " " + in.string() + " -o " + out.string() + " " + options);
  Checked c{r.exit_code, r.err, json()};
  if (fs::exists(out)) c.report = json::parse(slurp(out));
  return c;
}

// The report entry about exact point `id` (not a candidate merely lying in its region).
json entry_for(const Checked& c, const std::string& id) {
  for (const auto& p : c.report["points"])
    if (p.contains("exact") && p["exact"]["id"] == id && p["verdict"] != "unverified") return p;
  return json();
}

json point(json& doc, const std::string& id) {
  for (auto& p : doc["points"])
    if (p["id"] == id) return p;
  FAIL("no point " << id);
  return json();
}

void replace_point(json& doc, const json& p) {
  for (auto& q : doc["points"])
    if (q["id"] == p["id"]) q = p;
}

const std::string dumbbell = fixture("curves/dumbbell-neck-source.curve.json");

// The dumbbell's exact result without edges: point verdicts are judged on their own.
json dumbbell_points(const fs::path& dir) {
  const auto r = run_cli("medial " + dumbbell + " -o " + (dir / "exact.json").string());
  REQUIRE(r.exit_code == 0);
  return json::parse(slurp(dir / "exact.json"));
}

void expect(const Checked& c, const std::string& id, const std::string& verdict, int exit_code) {
  INFO("stderr: " << c.err);
  CHECK(c.exit_code == exit_code);
  const json e = entry_for(c, id);
  REQUIRE_MESSAGE(!e.is_null(), "no verdict on exact " << id);
  CHECK(e["verdict"] == verdict);
  CHECK(e["disagrees"] == (exit_code == 1));
  if (verdict != "matched") CHECK(c.err.find(verdict + " exact " + id) != std::string::npos);
}

}  // namespace

TEST_CASE("the exact result itself agrees, with every point matched and its errors reported") {
  const fs::path dir = scratch("self");
  const json exact = dumbbell_points(dir);
  const auto c = check(dir, dumbbell, exact);
  CHECK(c.exit_code == 0);
  CHECK(c.err.rfind("agree: exact: 7 certified, 0 degenerate; 7 matched, 0 missing; candidate: 7 points, 0 extra, 0 unverified", 0) == 0);
  for (const auto& p : c.report["points"]) {
    CHECK(p["verdict"] == "matched");
    CHECK(p["center_error"].get<double>() == 0);
    CHECK(p["foot_point_error"].get<double>() == 0);
  }
}

TEST_CASE("a radius error is radius_error, not a wrong type") {
  const fs::path dir = scratch("radius");
  const json exact = dumbbell_points(dir);
  const double diagonal = exact["diagonal"];
  for (const char* id : {"E0", "D0", "J0"})
    for (double relative : {2e-9, 1e-6}) {
      CAPTURE(id);
      CAPTURE(relative);
      json doc = exact;
      json p = point(doc, id);
      p["radius"] = p["radius"].get<double>() + relative * diagonal;
      replace_point(doc, p);
      const auto c = check(dir, dumbbell, doc);
      expect(c, id, "radius_error", 1);
      CHECK(entry_for(c, id)["radius_error"].get<double>() == doctest::Approx(relative * diagonal).epsilon(1e-3));
      CHECK(c.err.find("wrong_type") == std::string::npos);
    }
}

TEST_CASE("feet: count, parameter and point are compared: a parameter is compared modulo the period") {
  const fs::path dir = scratch("feet");
  const json exact = dumbbell_points(dir);
  auto planted = [&](const std::string& id, auto&& change) {
    json doc = exact;
    json p = point(doc, id);
    p.erase("enclosure");  // its foot enclosures would no longer fit the planted feet
    change(p["feet"]);
    replace_point(doc, p);
    return check(dir, dumbbell, doc);
  };
  expect(planted("J0", [](json& f) { f.erase(f.begin()); }), "J0", "feet_error", 1);
  const auto five = planted("J0", [](json& f) { f.push_back(f[0]); f.push_back(f[1]); });
  expect(five, "J0", "feet_error", 1);
  CHECK(five.err.find("5 feet; a junction point has 3") != std::string::npos);
  expect(planted("D0", [](json& f) { f[0]["u"] = f[0]["u"].get<double>() + 3; }), "D0", "feet_error", 1);
  expect(planted("D0", [](json& f) { f[1]["u"] = f[1]["u"].get<double>() + 0.01; }), "D0", "feet_error", 1);
  expect(planted("E0", [](json& f) { f[0]["point"][0] = f[0]["point"][0].get<double>() + 0.3; }), "E0", "feet_error", 1);
  // The dumbbell's period is 12 (uniform knots 0..12): a whole period later is the same foot.
  expect(planted("D0", [](json& f) { f[0]["u"] = f[0]["u"].get<double>() + 12; }), "D0", "matched", 0);
  // Feet in another order are the same feet.
  expect(planted("J1", [](json& f) { std::swap(f[0], f[2]); }), "J1", "matched", 0);
  // No feet at all: not compared, and said so.
  const auto none = planted("J1", [](json& f) { f = json::array(); });
  expect(none, "J1", "matched", 0);
  CHECK(none.err.find("skipped feet: 1 matched candidate points list none") != std::string::npos);
}

TEST_CASE("type, kind and role errors are named with both values") {
  const fs::path dir = scratch("labels");
  const json exact = dumbbell_points(dir);
  json retyped = exact;
  json d = point(retyped, "D0");
  d["type"] = "junction";
  d.erase("role");
  replace_point(retyped, d);
  const auto t = check(dir, dumbbell, retyped);
  expect(t, "D0", "wrong_type", 1);
  CHECK(t.err.find("candidate says junction, exact says distance_critical") != std::string::npos);

  json rekinded = exact;
  json e = point(rekinded, "E0");
  e["kind"] = e["kind"] == "knot" ? "smooth" : "knot";
  replace_point(rekinded, e);
  expect(check(dir, dumbbell, rekinded), "E0", "wrong_kind", 1);

  json flipped = exact;
  json r = point(flipped, "D0");
  r["role"] = "sink";
  replace_point(flipped, r);
  const auto f = check(dir, dumbbell, flipped);
  expect(f, "D0", "wrong_role", 1);
  CHECK(f.err.find("candidate role sink, exact source") != std::string::npos);
}

TEST_CASE("a missing point is reported with the exact point's center, radius and feet") {
  const fs::path dir = scratch("missing");
  json doc = dumbbell_points(dir);
  const json d0 = point(doc, "D0");
  doc["points"].erase(std::find(doc["points"].begin(), doc["points"].end(), d0));
  const auto c = check(dir, dumbbell, doc);
  expect(c, "D0", "missing", 1);
  const json e = entry_for(c, "D0");
  CHECK(e["exact"]["center"] == d0["center"]);
  CHECK(e["exact"]["radius"] == d0["radius"]);
  CHECK(e["exact"]["feet"] == d0["feet"]);
  CHECK(c.err.find("missing exact D0 (distance_critical, center (") != std::string::npos);
  CHECK(c.err.find("feet u 5 at (") != std::string::npos);
  CHECK(c.err.find("; 6 matched, 1 missing;") != std::string::npos);
}

TEST_CASE("an extra candidate point is a disagreement: one in a degenerate region is unverified, not a disagreement") {
  const fs::path dir = scratch("extra");
  json doc = dumbbell_points(dir);
  json bogus = point(doc, "J0");
  bogus["id"] = "J9";
  bogus["center"] = {0.1, 0.2};
  doc["points"].push_back(bogus);
  const auto c = check(dir, dumbbell, doc);
  CHECK(c.exit_code == 1);
  CHECK(c.err.find("extra candidate J9 (junction, center (0.1, 0.2)") != std::string::npos);
  CHECK(c.err.find("1 extra, 0 unverified") != std::string::npos);

  // The rounded square's center disk touches four times: the exact path reports it degenerate.
  const std::string square = fixture("curves/rounded-square-center-four-contacts.curve.json");
  REQUIRE(run_cli("medial " + square + " -o " + (dir / "square.json").string()).exit_code == 0);
  json exact = json::parse(slurp(dir / "square.json"));
  json near_center;
  for (const auto& p : exact["points"])
    if (p["status"] == "degenerate") near_center = p;
  REQUIRE(!near_center.is_null());
  exact["points"].erase(std::find(exact["points"].begin(), exact["points"].end(), near_center));
  near_center["id"] = "J7";
  near_center["center"][0] = near_center["center"][0].get<double>() + 1e-3 * exact["diagonal"].get<double>();
  near_center["feet"] = json::array();
  near_center["status"] = "converged";
  near_center.erase("reason");
  near_center.erase("approximate");  // a candidate's own point: no box, no enclosure
  near_center.erase("enclosure");
  exact["points"].push_back(near_center);
  const auto u = check(dir, square, exact);
  INFO(u.err);
  CHECK(u.exit_code == 0);
  CHECK(u.err.find("0 extra, 1 unverified") != std::string::npos);
  CHECK(u.err.find("unverified candidate J7") != std::string::npos);
  bool reported = false;
  for (const auto& p : u.report["points"])
    if (p["verdict"] == "unverified") reported = p["candidate"]["id"] == "J7" && p["disagrees"] == false;
  CHECK(reported);
}

TEST_CASE("--types: a junction-only candidate is checked on junctions: other types are refused unless ignored") {
  const fs::path dir = scratch("types");
  const json exact = dumbbell_points(dir);
  json junctions = exact;
  junctions["points"] = json::array();
  for (const auto& p : exact["points"])
    if (p["type"] == "junction") junctions["points"].push_back(p);

  const auto all = check(dir, dumbbell, junctions);
  CHECK(all.exit_code == 1);
  CHECK(all.err.find("5 missing") != std::string::npos);

  const auto only = check(dir, dumbbell, junctions, "--types junction");
  INFO(only.err);
  CHECK(only.exit_code == 0);
  CHECK(only.err.rfind("agree: exact: 2 certified, 0 degenerate; 2 matched, 0 missing;", 0) == 0);
  for (const auto& p : only.report["points"]) CHECK(p["exact"]["type"] == "junction");

  json moved = junctions;
  moved["points"][0]["center"][0] = moved["points"][0]["center"][0].get<double>() + 1e-3;
  const auto far = check(dir, dumbbell, moved, "--types junction");
  expect(far, "J0", "missing", 1);
  CHECK(far.err.find("nearest candidate junction J0 at 0.001, beyond T") != std::string::npos);

  const auto refused = check(dir, dumbbell, exact, "--types junction,distance_critical");
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.rfind("error: ", 0) == 0);
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK(refused.err.find("points[0] (E0) is of type end, not in --types junction,distance_critical") != std::string::npos);
  CHECK(refused.report.is_null());

  const auto ignored = check(dir, dumbbell, exact, "--types junction,distance_critical --ignore-other-types");
  CHECK(ignored.exit_code == 0);
  CHECK(ignored.err.find("exact: 3 certified") != std::string::npos);
  CHECK(ignored.err.find("candidate: 3 points") != std::string::npos);

  const auto unknown = check(dir, dumbbell, exact, "--types junction,ends");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("error: --types: unknown type 'ends'") == 0);
}

namespace {

json edge_verdict(const Checked& c, const std::string& a, const std::string& b) {
  for (const auto& e : c.report["edges"])
    if (e.contains("exact") && ((e["exact"][0] == a && e["exact"][1] == b) || (e["exact"][0] == b && e["exact"][1] == a)))
      return e;
  return json();
}

}  // namespace

TEST_CASE("edges: sampled edges are compared in geometry, each edge reported: another sampling of the same curve agrees") {
  const fs::path dir = scratch("edges");
  REQUIRE(run_cli("medial --edges " + dumbbell + " -o " + (dir / "exact.json").string()).exit_code == 0);
  const json exact = json::parse(slurp(dir / "exact.json"));
  const double tolerance = 1e-9 * exact["diagonal"].get<double>();
  REQUIRE(exact["edges"].size() == 6);

  const auto same = check(dir, dumbbell, exact);
  CHECK(same.exit_code == 0);
  REQUIRE(same.report["edges"].size() == 6);
  for (const auto& e : same.report["edges"]) {
    CHECK(e["verdict"] == "matched");
    CHECK(e["distance"].get<double>() <= tolerance);
  }

  // Every fourth sample: the chords cut corners far beyond T, yet the vertices lie on the same medial curves.
  json thinned = exact;
  for (auto& e : thinned["edges"]) {
    json kept = json::array();
    for (std::size_t k = 0; k < e["samples"].size(); ++k)
      if (k % 4 == 0 || k + 1 == e["samples"].size()) kept.push_back(e["samples"][k]);
    e["samples"] = kept;
  }
  const auto sparse = check(dir, dumbbell, thinned);
  INFO(sparse.err);
  CHECK(sparse.exit_code == 0);
  double worst_hausdorff = 0;
  for (const auto& e : sparse.report["edges"]) {
    CHECK(e["verdict"] == "matched");
    worst_hausdorff = std::max(worst_hausdorff, e["hausdorff"].get<double>());
  }
  CHECK(worst_hausdorff > 1000 * tolerance);

  // One edge's interior pushed off the medial curve by 1e-6 x diagonal; its end points stay.
  json bent = exact;
  auto& samples = bent["edges"][4]["samples"];
  for (std::size_t k = 1; k + 1 < samples.size(); ++k) samples[k][1] = samples[k][1].get<double>() + 1000 * tolerance;
  const std::string from = bent["edges"][4]["from"], to = bent["edges"][4]["to"];
  const auto b = check(dir, dumbbell, bent);
  CHECK(b.exit_code == 1);
  const json v = edge_verdict(b, from, to);
  REQUIRE(!v.is_null());
  CHECK(v["verdict"] == "geometry_error");
  CHECK(v["distance"].get<double>() == doctest::Approx(1000 * tolerance).epsilon(0.01));
  CHECK(b.err.find("geometry_error edge exact ") != std::string::npos);
  for (const auto& e : b.report["edges"])
    if (e != v) CHECK(e["verdict"] == "matched");

  // An edge lost, and one between the wrong points.
  json rewired = exact;
  rewired["edges"].erase(rewired["edges"].begin());
  rewired["edges"][0]["to"] = rewired["edges"][0]["to"] == "J0" ? "J1" : "J0";
  const auto r = check(dir, dumbbell, rewired);
  CHECK(r.exit_code == 1);
  int missing = 0, extra = 0;
  for (const auto& e : r.report["edges"]) {
    missing += e["verdict"] == "missing";
    extra += e["verdict"] == "extra";
  }
  CHECK(missing == 2);
  CHECK(extra == 1);
  CHECK(r.err.find("missing edge exact ") != std::string::npos);
  CHECK(r.err.find("extra edge candidate ") != std::string::npos);
}

TEST_CASE("--junit: well-formed JUnit XML, one test case per exact point and per edge, failures carrying the verdict") {
  const fs::path dir = scratch("junit");
  REQUIRE(run_cli("medial --edges " + dumbbell + " -o " + (dir / "exact.json").string()).exit_code == 0);
  json doc = json::parse(slurp(dir / "exact.json"));
  json d0 = point(doc, "D0");
  d0["radius"] = d0["radius"].get<double>() * 1.001;
  replace_point(doc, d0);
  const auto c = check(dir, dumbbell, doc, "--junit " + (dir / "report.xml").string());
  CHECK(c.exit_code == 1);
  const std::string xml = slurp(dir / "report.xml");
  std::string why;
  CHECK_MESSAGE(gsm::testing::well_formed_xml(xml, why), why);
  auto occurrences = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = xml.find(what); at != std::string::npos; at = xml.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(occurrences("<testcase ") == 7 + 6);
  CHECK(occurrences("classname=\"gsm.check.exact_points\"") == 7);
  CHECK(occurrences("classname=\"gsm.check.edges\"") == 6);
  CHECK(occurrences("<failure ") == 1);
  CHECK(xml.find("tests=\"13\" failures=\"1\"") != std::string::npos);
  CHECK(xml.find("name=\"D0 distance_critical\"><failure message=\"radius_error\" type=\"radius_error\">radius ") !=
        std::string::npos);
}

TEST_CASE("the summary line and the JSON report: counts with fixed meanings, every verdict with its locations") {
  const fs::path dir = scratch("summary");
  json doc = dumbbell_points(dir);
  doc["points"].erase(doc["points"].begin());  // E0
  json bogus = point(doc, "J1");
  bogus["id"] = "J5";
  bogus["center"] = {0.0, 1.9};
  doc["points"].push_back(bogus);
  for (const char* tol : {"1e-9", "1e-3"}) {
    const auto c = check(dir, dumbbell, doc, std::string("--tol ") + tol);
    CAPTURE(tol);
    CHECK(c.exit_code == 1);
    const std::string head = c.err.substr(0, c.err.find('\n'));
    CHECK(head.rfind("disagree: exact: 7 certified, 0 degenerate; 6 matched, 1 missing; candidate: 7 points, 1 extra, "
                     "0 unverified; worst center error ", 0) == 0);
    REQUIRE(c.report["points"].size() == 8);
    for (const auto& p : c.report["points"]) {
      if (p["verdict"] != "extra") CHECK(p["exact"]["center"].size() == 2);
      if (p["verdict"] != "missing") CHECK(p["candidate"]["center"].size() == 2);
    }
  }
}

TEST_CASE("reports are never written over an input or over each other") {
  const fs::path dir = scratch("overwrite");
  const json doc = dumbbell_points(dir);
  const fs::path candidate = dir / "mine.json";
  std::ofstream(candidate) << doc.dump();
  const std::string before = slurp(candidate);
  for (const std::string option : {"-o ", "--junit "}) {
    const auto r = run_cli("check --curve " + dumbbell + " " + candidate.string() + " " + option + candidate.string());
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("error: ", 0) == 0);
    CHECK(r.err.find("is the candidate; refusing to overwrite it") != std::string::npos);
    const auto k = run_cli("check --curve " + dumbbell + " " + candidate.string() + " " + option + dumbbell);
    CHECK(k.exit_code == 2);
    CHECK(k.err.find("is the curve; refusing to overwrite it") != std::string::npos);
  }
  CHECK(slurp(candidate) == before);
  const auto both = run_cli("check --curve " + dumbbell + " " + candidate.string() + " -o " + (dir / "r").string() +
                            " --junit " + (dir / "r").string());
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("--junit and -o would both write it") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "r"));
}

TEST_CASE("option values and candidate fields are validated: exit 2, one error line naming the option or field") {
  const fs::path dir = scratch("validation");
  const json exact = dumbbell_points(dir);
  auto refused = [&](const Checked& c, const std::string& must_mention) {
    INFO("stderr: " << c.err);
    CHECK(c.exit_code == 2);
    CHECK(c.err.rfind("error: ", 0) == 0);
    CHECK(std::count(c.err.begin(), c.err.end(), '\n') == 1);
    CHECK(c.err.find(must_mention) != std::string::npos);
    CHECK(c.report.is_null());
  };
  for (const char* tol : {"nan", "inf", "-1", "0"})
    refused(check(dir, dumbbell, exact, std::string("--tol ") + tol), std::string("--tol: '") + tol + "' is not a finite number > 0");

  auto planted = [&](auto&& change) {
    json doc = exact;
    change(doc);
    return check(dir, dumbbell, doc);
  };
  refused(planted([](json& d) { d["mode"] = "banana"; }), "mode: expected \"exact\", \"fast\" or \"external\", found \"banana\"");
  CHECK(planted([](json& d) { d["mode"] = "external"; }).exit_code == 0);
  refused(planted([](json& d) { d["points"][0]["enclosure"]["center"][0] = {"1", "0"}; }),
          "points[0].enclosure.center[0]: lower bound 1 above upper bound 0");
  refused(planted([](json& d) { d["points"][0]["enclosure"]["radius"][1] = "big"; }),
          "points[0].enclosure.radius[1]: \"big\" is not a decimal number");
  refused(planted([](json& d) { d["points"][0]["enclosure"]["feet"] = 5; }), "points[0].enclosure.feet: not an array");
  refused(planted([](json& d) { d["points"][0]["type"] = "corner"; }), "points[0].type: unknown type \"corner\"");
  refused(planted([](json& d) { d["points"][0]["kind"] = "sharp"; }), "points[0].kind: expected \"smooth\" or \"knot\"");
  refused(planted([](json& d) { d["points"][0]["role"] = "sink"; }), "points[0].role: only distance_critical points have a role");
  refused(planted([](json& d) { d["points"][4]["role"] = "neck"; }), "points[4].role: expected \"source\" or \"sink\"");
  refused(planted([](json& d) { d["points"][0]["status"] = "proven"; }), "points[0].status: expected ");
  refused(planted([](json& d) { d["points"][1]["id"] = "E0"; }), "points[1].id: \"E0\" repeats points[0].id");
  refused(planted([](json& d) { d["points"][1]["feet"][0].erase("point"); }), "points[1].feet[0].point: missing");
  refused(planted([](json& d) { d["edges"] = {{{"from", "E0"}, {"to", "J7"}}}; }), "edges[0].to: no point has id \"J7\"");
}

TEST_CASE("a candidate inside an approximate degenerate point's box is unverified, also far from its estimate") {
  const fs::path dir = scratch("box");
  const std::string heart = fixture("curves/heart10-sink-beside-junction.curve.json");
  // A junction budget far below the default leaves wide undecided boxes; check solves under the same one.
  const std::string budget = " --limit junction_boxes_per_triple=100";
  REQUIRE(run_cli("medial " + heart + budget + " -o " + (dir / "heart.json").string()).exit_code == 0);
  json exact = json::parse(slurp(dir / "heart.json"));
  const double diagonal = exact["diagonal"].get<double>();
  json wide;  // the approximate point with the widest centre box
  double widest = 0;
  for (const auto& p : exact["points"]) {
    if (!p.contains("approximate") || !p.contains("enclosure")) continue;
    const auto& b = p["enclosure"]["center"][0];
    const double w = std::stod(b[1].get<std::string>()) - std::stod(b[0].get<std::string>());
    if (w > widest) {
      widest = w;
      wide = p;
    }
  }
  REQUIRE(widest > 0.05 * diagonal);  // wider than the 1e-2 x diagonal region around the estimate
  json candidate = exact;
  json inside;
  inside["id"] = "J99";
  inside["type"] = "junction";
  // Near a corner of the box: inside it, but more than 1e-2 x diagonal from the point's estimate.
  const auto& box = wide["enclosure"]["center"];
  const double x = std::stod(box[0][0].get<std::string>()) + 0.01 * widest;
  const double y = std::stod(box[1][0].get<std::string>()) + 0.01 * widest;
  REQUIRE(std::hypot(x - wide["center"][0].get<double>(), y - wide["center"][1].get<double>()) > 1e-2 * diagonal);
  inside["center"] = {x, y};
  inside["radius"] = wide["radius"];
  inside["feet"] = json::array();
  inside["status"] = "converged";
  candidate["mode"] = "external";
  candidate["points"].push_back(inside);
  const auto c = check(dir, heart, candidate, budget);
  INFO(c.err);
  CHECK(c.exit_code == 0);
  CHECK(c.err.find("unverified candidate J99") != std::string::npos);
}

namespace {

const std::string two_holes = fixture("regions/ellipse-two-holes.region.json");

// A region's exact result with its edges, as gsm medial --edges writes it.
json region_exact(const fs::path& dir, const std::string& region) {
  const fs::path out = dir / ("exact-" + fs::path(region).stem().string() + ".json");
  const auto r = run_cli("medial --edges " + region + " -o " + out.string());
  REQUIRE(r.exit_code == 0);
  return json::parse(slurp(out));
}

// The first certified point with a foot on curve `curve`, and that foot's index.
std::pair<std::size_t, std::size_t> point_with_foot_on(const json& doc, int curve) {
  for (std::size_t i = 0; i < doc["points"].size(); ++i)
    for (std::size_t k = 0; k < doc["points"][i]["feet"].size(); ++k)
      if (doc["points"][i]["feet"][k]["curve"] == curve && doc["points"][i]["status"] == "certified") return {i, k};
  FAIL("no point with a foot on curve " << curve);
  return {0, 0};
}

int count_edges(const Checked& c, const std::string& verdict) {
  int n = 0;
  for (const auto& e : c.report["edges"]) n += e["verdict"] == verdict;
  return n;
}

}  // namespace

TEST_CASE("regions: the exact result with its edges agrees with itself, feet matched per curve") {
  const fs::path dir = scratch("region-self");
  const json exact = region_exact(dir, two_holes);
  REQUIRE(exact["holes_reversed"].size() == 2);
  const auto same = check(dir, two_holes, exact);
  INFO(same.err);
  CHECK(same.exit_code == 0);
  CHECK(same.err.rfind("agree: ", 0) == 0);
  REQUIRE(same.report["points"].size() == exact["points"].size());
  for (const auto& p : same.report["points"]) {
    CHECK(p["verdict"] == "matched");
    for (const auto& f : p["exact"]["feet"]) CHECK(f.contains("curve"));
  }
  REQUIRE(same.report["edges"].size() == exact["edges"].size());
  for (const auto& e : same.report["edges"]) CHECK(e["verdict"] == "matched");
  // One parameter tolerance per hole, each 1e-9 x that hole's period (the fixture's holes: 8 uniform spans).
  REQUIRE(same.report["hole_parameter_tolerances"].size() == 2);
  for (const auto& t : same.report["hole_parameter_tolerances"]) CHECK(t.get<double>() == doctest::Approx(8e-9));
}

TEST_CASE("regions: mutants are caught: a hole foot moved, a foot's curve changed, a point or an edge dropped or rewired") {
  const fs::path dir = scratch("region-mutants");
  const json exact = region_exact(dir, two_holes);

  // A hole's foot moved along its hole by 1e-6 of a span: far beyond T in that hole's parameter.
  {
    json moved = exact;
    const auto [i, k] = point_with_foot_on(moved, 2);
    auto& foot = moved["points"][i]["feet"][k];
    foot["u"] = foot["u"].get<double>() + 1e-6;
    const auto c = check(dir, two_holes, moved);
    expect(c, moved["points"][i]["id"], "feet_error", 1);
    CHECK(entry_for(c, moved["points"][i]["id"])["foot_parameter_error"].get<double>() == doctest::Approx(1e-6).epsilon(1e-3));
  }
  // The same foot said to lie on the other hole, parameter and point unchanged.
  {
    json relabelled = exact;
    const auto [i, k] = point_with_foot_on(relabelled, 2);
    relabelled["points"][i]["feet"][k]["curve"] = 1;
    const auto c = check(dir, two_holes, relabelled);
    expect(c, relabelled["points"][i]["id"], "feet_error", 1);
    CHECK(entry_for(c, relabelled["points"][i]["id"])["detail"].get<std::string>().find("on curve 1 vs exact") !=
          std::string::npos);
  }
  // A point dropped, with its edges: the point and its edges missing.
  {
    json dropped = exact;
    const auto [i, k] = point_with_foot_on(dropped, 1);
    const std::string id = dropped["points"][i]["id"];
    dropped["points"].erase(dropped["points"].begin() + static_cast<long>(i));
    json kept = json::array();
    int gone = 0;
    for (const auto& e : dropped["edges"])
      if (e["from"] != id && e["to"] != id) kept.push_back(e);
      else ++gone;
    dropped["edges"] = kept;
    REQUIRE(gone >= 2);
    const auto c = check(dir, two_holes, dropped);
    expect(c, id, "missing", 1);
    CHECK(count_edges(c, "missing") == gone);
  }
  // An edge dropped; another rewired to a point it does not reach; another said to sweep the wrong curves.
  {
    json lost = exact;
    lost["edges"].erase(lost["edges"].begin());
    const auto c = check(dir, two_holes, lost);
    CHECK(c.exit_code == 1);
    CHECK(count_edges(c, "missing") == 1);
    CHECK(c.err.find("missing edge exact ") != std::string::npos);
  }
  {
    json rewired = exact;
    auto& e = rewired["edges"][0];
    for (const auto& p : rewired["points"])
      if (p["id"] != e["from"] && p["id"] != e["to"]) {
        e["to"] = p["id"];
        break;
      }
    const auto c = check(dir, two_holes, rewired);
    CHECK(c.exit_code == 1);
    CHECK(count_edges(c, "missing") == 1);
    CHECK(count_edges(c, "extra") == 1);
    CHECK_FALSE(c.report["degree_differences"].empty());
  }
  {
    json swept = exact;
    auto& curves = swept["edges"][0]["curves"];
    REQUIRE(curves.size() == 2);
    curves[0] = curves[0] == 0 ? 1 : 0;
    curves[1] = curves[0];
    const auto c = check(dir, two_holes, swept);
    CHECK(c.exit_code == 1);
    REQUIRE(count_edges(c, "geometry_error") == 1);
    CHECK(c.err.find("feet on curves ") != std::string::npos);
  }
}

TEST_CASE("regions: a candidate for another region is refused or disagrees") {
  const fs::path dir = scratch("region-wrong");
  const json exact = region_exact(dir, two_holes);
  // Another region's hole count: refused, naming the field and both counts.
  const auto refused = check(dir, fixture("regions/ellipse-one-hole.region.json"), exact);
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.rfind("error: ", 0) == 0);
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK(refused.err.find("holes_reversed: a result for 2 hole(s), but ") != std::string::npos);
  CHECK(refused.report.is_null());
  // A single curve's result for a region, and a region's for a single curve: refused the same way.
  const auto single = run_cli("medial " + dumbbell + " -o " + (dir / "single.json").string());
  REQUIRE(single.exit_code == 0);
  const auto curve_for_region = check(dir, two_holes, json::parse(slurp(dir / "single.json")));
  CHECK(curve_for_region.exit_code == 2);
  CHECK(curve_for_region.err.find("a result for 0 hole(s), but ") != std::string::npos);
  CHECK(check(dir, dumbbell, exact).exit_code == 2);
  // A region of one hole against another of one hole: every point missing or extra, exit 1.
  const json one = region_exact(dir, fixture("regions/ellipse-one-hole.region.json"));
  const auto wrong = check(dir, fixture("regions/ring-concentric.region.json"), one);
  INFO(wrong.err);
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.err.rfind("disagree: ", 0) == 0);
  int matched = 0;
  for (const auto& p : wrong.report["points"]) matched += p["verdict"] == "matched";
  CHECK(matched == 0);
}
