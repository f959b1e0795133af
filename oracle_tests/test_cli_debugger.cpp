// The user-facing tools around the exact path: check, golden, render, midstructure, fit, as a user runs them.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "oracle_tests/cli_run.hpp"
#include "oracle_tests/xml_check.hpp"
#include "reference/core/sha256.hpp"

using gsm::testing::fixture;
using gsm::testing::run_cli;
using gsm::testing::slurp;
using gsm::testing::well_formed_xml;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return gsm::testing::fresh_scratch("debugger", name); }

void check_error(const gsm::testing::CliRun& r, const std::string& must_mention) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(must_mention) != std::string::npos);
}

}  // namespace

TEST_CASE("gsm check: exit 0 on agreement, 1 on disagreement with a report, 2 on a malformed candidate") {
  const fs::path dir = scratch("check");
  const std::string curve = fixture("curves/dumbbell-neck-source.curve.json");
  const auto exact = run_cli("medial " + curve + " --edges -o " + (dir / "exact.json").string());
  REQUIRE(exact.exit_code == 0);
  const auto same = run_cli("check --curve " + curve + " " + (dir / "exact.json").string());
  CHECK(same.exit_code == 0);
  CHECK(same.err.rfind("agree", 0) == 0);

  auto doc = nlohmann::json::parse(slurp(dir / "exact.json"));
  const std::string dropped_id = doc["points"][0]["id"];
  doc["points"].erase(doc["points"].begin());
  nlohmann::json kept = nlohmann::json::array();  // an edge naming a point the candidate lacks is malformed
  for (const auto& e : doc["edges"])
    if (e["from"] != dropped_id && e["to"] != dropped_id) kept.push_back(e);
  doc["edges"] = kept;
  std::ofstream(dir / "dropped.json") << doc.dump();
  const auto dropped = run_cli("check --curve " + curve + " " + (dir / "dropped.json").string() + " -o " + (dir / "report.json").string());
  CHECK(dropped.exit_code == 1);
  CHECK(dropped.err.find("missing") != std::string::npos);
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  CHECK(report["schema"] == "gsm.check/1");
  CHECK(report["agree"] == false);

  std::ofstream(dir / "malformed.json") << R"({"schema":"gsm.medial/1","points":[{"type":"end","center":[0,"x"],"radius":1}]})";
  check_error(run_cli("check --curve " + curve + " " + (dir / "malformed.json").string()), "points[0].center[1]: not a number");
  check_error(run_cli("check --curve " + fixture("bad-curves/degree-one.curve.json") + " " + (dir / "exact.json").string()),
              "degree");
}

TEST_CASE("gsm golden: curve, exact result and provenance with the input's SHA-256: never overwrites silently") {
  const fs::path dir = scratch("golden");
  const std::string curve = fixture("curves/ellipse-two-ends-one-sink.curve.json");
  REQUIRE(run_cli("golden " + curve + " -o " + dir.string()).exit_code == 0);
  const auto meta = nlohmann::json::parse(slurp(dir / "ellipse-two-ends-one-sink.golden.json"));
  CHECK(meta["schema"] == "gsm.golden/1");
  CHECK(meta["curve_sha256"] == gsm::sha256_hex(slurp(curve)));
  CHECK(slurp(dir / "ellipse-two-ends-one-sink.curve.json") == slurp(curve));
  const auto result = nlohmann::json::parse(slurp(dir / "ellipse-two-ends-one-sink.expected.json"));
  CHECK(result["mode"] == "exact");
  CHECK(result["points"].size() == 3);

  const std::string before = slurp(dir / "ellipse-two-ends-one-sink.expected.json");
  check_error(run_cli("golden " + curve + " -o " + dir.string()), "--force");
  CHECK(run_cli("golden --force " + curve + " -o " + dir.string()).exit_code == 0);
  CHECK(slurp(dir / "ellipse-two-ends-one-sink.expected.json") == before);  // deterministic

  const fs::path fresh = scratch("golden-bad");
  check_error(run_cli("golden " + curve + " " + fixture("bad-curves/knots-wrong-count.curve.json") + " -o " + fresh.string()),
              "knots");
  CHECK(fs::is_empty(fresh));  // a bad curve anywhere means nothing is written
}

TEST_CASE("gsm render: well-formed SVG with every point, its circle, and the reasons of degenerate points") {
  const fs::path dir = scratch("render");
  const std::string curve = fixture("curves/rounded-square-center-four-contacts.curve.json");
  REQUIRE(run_cli("medial --mode fast --edges " + curve + " -o " + (dir / "fast.json").string()).exit_code == 0);
  REQUIRE(run_cli("render " + curve + " --result " + (dir / "fast.json").string() + " -o " + (dir / "out.svg").string()).exit_code == 0);
  const std::string svg = slurp(dir / "out.svg");
  std::string why;
  CHECK_MESSAGE(well_formed_xml(svg, why), why);
  const auto result = nlohmann::json::parse(slurp(dir / "fast.json"));
  for (const auto& p : result["points"]) CHECK(svg.find(">" + p["id"].get<std::string>() + "<") != std::string::npos);
  for (const auto& p : result["points"])
    if (p["status"] == "degenerate") CHECK(svg.find(p["reason"].get<std::string>()) != std::string::npos);
  CHECK(svg.find("<polyline") != std::string::npos);  // medial edges
  std::string broken = "<svg><g></svg>";
  CHECK_FALSE(well_formed_xml(broken, why));
  check_error(run_cli("render " + curve + " --result " + fixture("curves/corpus.txt") + " -o " + (dir / "x.svg").string()),
              "not JSON");
}

TEST_CASE("gsm midstructure: a dumbbell keeps its five edges at a small epsilon and contracts at a large one") {
  const std::string curve = fixture("curves/dumbbell-neck-source.curve.json");
  const auto small = run_cli("midstructure " + curve + " --epsilon 0.1");
  REQUIRE(small.exit_code == 0);
  const auto m = nlohmann::json::parse(small.out);
  CHECK(m["schema"] == "gsm.midstructure/1");
  CHECK(m["edges"].size() == 5);  // the neck's distance-critical point is merged away
  const auto large = run_cli("midstructure " + curve + " --epsilon 100");
  REQUIRE(large.exit_code == 0);
  const auto c = nlohmann::json::parse(large.out);
  CHECK(c["nodes"].size() == 1);
  CHECK(c["nodes"][0]["type"] == "centroid");
}

TEST_CASE("gsm fit: a bundled MPEG-7 silhouette becomes a valid curve: bad shapes are refused") {
  const fs::path dir = scratch("fit");
  const auto r = run_cli("fit " + fixture("shapes/mpeg7/Heart-1.ctx") + " -o " + (dir / "heart.curve.json").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("control points") != std::string::npos);
  CHECK(run_cli("medial --mode fast " + (dir / "heart.curve.json").string()).exit_code == 0);
  std::ofstream(dir / "two.json") << R"({"schema":"gsm.polygon/1","points":[[0,0],[1,1]]})";
  check_error(run_cli("fit " + (dir / "two.json").string() + " -o " + (dir / "x.json").string()), "fewer than 3");
  std::ofstream(dir / "bad.ctx") << "<ctx><nothing/></ctx>";
  check_error(run_cli("fit " + (dir / "bad.ctx").string() + " -o " + (dir / "x.json").string()), "silhouette");
}
