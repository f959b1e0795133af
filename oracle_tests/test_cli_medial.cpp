// gsm medial as a user runs it: every validation rule gives exit 2 and one "error:" line naming the problem.
#include <doctest/doctest.h>

#include <algorithm>

#include "oracle_tests/cli_run.hpp"
#include "reference/core/medial_result.hpp"

using gsm::testing::fixture;
using gsm::testing::run_cli;
using gsm::testing::CliRun;
using namespace gsm;

namespace {
void check_refused(const std::string& arguments, const std::string& must_mention) {
  const auto r = run_cli(arguments);
  INFO("gsm " << arguments << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(r.err.find(must_mention) != std::string::npos);
  CHECK(r.out.empty());
}
}  // namespace

TEST_CASE("every bad curve is refused with exit 2 and one error line naming the field or value") {
  const std::pair<const char*, const char*> cases[] = {
      {"not-json", "not JSON"},
      {"wrong-schema", "schema: expected \"gsm.curve/1\", found \"gsm.curve/2\""},
      {"missing-schema", "schema: missing"},
      {"missing-control-points", "control_points: missing"},
      {"missing-degree", "degree: missing"},
      {"degree-one", "degree: 1 is below 2"},
      {"degree-not-integer", "degree: 2.5 is not an integer"},
      {"too-few-control-points", "control_points: 3 points; degree 3 needs at least 4"},
      {"coordinate-not-numeric", "control_points[1][1]: \"x\" is not a finite number"},
      {"coordinate-beyond-double", "number 1e400 is beyond double range"},
      {"point-not-a-pair", "control_points[1]: not a pair"},
      {"knots-not-increasing", "knots[3]: 2 is not greater than knots[2]"},
      {"knots-wrong-count", "knots: 8 values; 8 control points need 9"},
      {"repeated-control-points-zero-speed", "zero speed"},
      {"figure-eight-self-intersecting", "self-intersects"},
      {"collinear-zero-area", "zero area"},
  };
  for (const auto& [name, mention] : cases) {
    const std::string path = fixture(std::string("bad-curves/") + name + ".curve.json");
    check_refused("medial " + path, path);
    check_refused("medial " + path, mention);
    check_refused("medial --mode fast " + path, mention);
  }
}

TEST_CASE("usage errors and unreadable files are refused the same way") {
  check_refused("medial", "curve");
  check_refused("medial " + fixture("curves/ellipse-two-ends-one-sink.curve.json") + " --mode sloppy", "sloppy");
  check_refused("medial " + fixture("curves/no-such-curve.curve.json"), "no-such-curve.curve.json: cannot read");
  check_refused("medial " + fixture("curves"), "cannot read");
  check_refused("frobnicate", "frobnicate");
}

TEST_CASE("the input is never overwritten and a clockwise curve is reversed, saying so") {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / ("gsm-medial-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto copy = dir / "cw.curve.json";
  fs::copy_file(fixture("curves/clockwise-ellipse-reversed.curve.json"), copy, fs::copy_options::overwrite_existing);
  const std::string before = gsm::testing::slurp(copy);
  check_refused("medial " + copy.string() + " -o " + copy.string(), "refusing to overwrite");
  CHECK(gsm::testing::slurp(copy) == before);

  const auto out = dir / "result.json";
  const auto r = run_cli("medial --mode fast " + copy.string() + " -o " + out.string());
  CHECK(r.exit_code == 0);
  CHECK(r.out.empty());
  const auto result = gsm::medial_result_from_json_text(gsm::testing::slurp(out), out.string());
  CHECK(result.reversed);
  CHECK(result.mode == "fast");
  // Only the exact path writes "certified": a double-precision Newton root claims no proof.
  const std::string text = gsm::testing::slurp(out);
  CHECK(text.find("\"certified\"") == std::string::npos);
  CHECK(text.find("\"status\": \"converged\"") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("--help works on the subcommand") {
  const auto r = run_cli("medial --help");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("--mode") != std::string::npos);
}

TEST_CASE("--limit sets a budget of the exact solver, the result echoes every limit, bad names and values are refused") {
  const std::string curve = std::string(GSM_FIXTURES) + "/curves/ellipse-two-ends-one-sink.curve.json";
  const CliRun plain = run_cli("medial " + curve);
  REQUIRE(plain.exit_code == 0);
  CHECK(plain.out.find("\"limits\"") != std::string::npos);
  CHECK(plain.out.find("\"junction_boxes_per_triple\": 2000000") != std::string::npos);
  const CliRun raised = run_cli("medial " + curve + " --limit junction_boxes_per_triple=900000 --limit fallback_bits=256");
  REQUIRE(raised.exit_code == 0);
  CHECK(raised.out.find("\"junction_boxes_per_triple\": 900000") != std::string::npos);
  CHECK(raised.out.find("\"fallback_bits\": 256") != std::string::npos);
  for (const char* bad : {"nosuch=3", "fallback_bits=12", "dc_mpfi_cap=nan", "dc_mpfi_cap=2", "maximality_boxes=-5",
                          "maximality_boxes=1.5", "tightening_iterations"}) {
    INFO(bad);
    const CliRun r = run_cli("medial " + curve + " --limit " + bad);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("error: --limit", 0) == 0);
    CHECK(r.out.empty());
  }
}

TEST_CASE("exact mode refuses a degree above max_degree with exit 2, naming the limit: fast mode solves it") {
  const std::string curve = std::string(GSM_FIXTURES) + "/bench/degree12-20-spans-star.curve.json";
  const CliRun exact = run_cli("medial " + curve + " --limit max_degree=11");
  CHECK(exact.exit_code == 2);
  CHECK(exact.err.find(": degree 12 is above the exact path's max_degree 11") != std::string::npos);
  CHECK(exact.err.find("--limit max_degree=12") != std::string::npos);
  CHECK(exact.out.empty());
  for (const char* bad : {"max_degree=1", "max_degree=65"}) {
    INFO(bad);
    CHECK(run_cli("medial " + curve + " --limit " + bad).exit_code == 2);
  }
  const CliRun fast = run_cli("medial --mode fast " + curve);
  CHECK(fast.exit_code == 0);
  CHECK(medial_result_from_json_text(fast.out, "stdout").points.size() > 0);
}

TEST_CASE("far from the origin: exact mode certifies the one sink: fast mode refuses with exit 2 and a reason") {
  const std::string curve = std::string(GSM_FIXTURES) + "/curves/ellipse-translated-1e12-x-one-sink.curve.json";
  const CliRun exact = run_cli("medial " + curve);
  REQUIRE(exact.exit_code == 0);
  const MedialResult r = medial_result_from_json_text(exact.out, "stdout");
  int sinks = 0;
  for (const auto& p : r.points) sinks += p.type == PointType::distance_critical && p.status == Status::certified;
  CHECK(sinks == 1);
  const CliRun fast = run_cli("medial --mode fast " + curve);
  CHECK(fast.exit_code == 2);
  CHECK(fast.err.rfind("error: " + curve + ": the curve lies", 0) == 0);
  CHECK(fast.err.find("double precision cannot resolve") != std::string::npos);
  CHECK(fast.out.empty());
}
