// The output contract every command follows (README, "Exit codes and the output contract"), through the CLI as a
// user meets it: no output replaces an input or another output, writes are atomic, option values are finite and
// in range, deep JSON is refused, and every failure is one "error:" line with its documented exit code.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "oracle_tests/cli_run.hpp"

namespace fs = std::filesystem;
using gsm::testing::fixture;
using gsm::testing::run_cli;
using gsm::testing::slurp;

namespace {

fs::path scratch(const std::string& name) { return gsm::testing::fresh_scratch("contract", name); }

// One line on stderr starting "error:", mentioning `what`, and the expected exit code.
void failed_cleanly(const gsm::testing::CliRun& r, int code, const std::string& what) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == code);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.size() < 400);
  CHECK(r.err.find(what) != std::string::npos);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Files in dir whose name says they are a writer's unfinished output.
std::vector<std::string> partial_files(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".gsm-partial") != std::string::npos) found.push_back(e.path().string());
  return found;
}

}  // namespace

TEST_CASE("INPUT_NEVER_OVERWRITTEN: every command refuses an output that is one of its inputs, however spelled") {
  const fs::path dir = scratch("inputs");
  const fs::path curve = dir / "ellipse.curve.json", result = dir / "ellipse.result.json", shape = dir / "shape.json";
  fs::copy_file(fixture("curves/ellipse-two-ends-one-sink.curve.json"), curve);
  REQUIRE(run_cli("medial --mode fast " + curve.string() + " -o " + result.string()).exit_code == 0);
  write(shape, R"({"schema":"gsm.polygon/1","points":[[0,0],[4,0],[4,3],[0,3]]})");
  fs::create_symlink(curve.filename(), dir / "link-to-curve.json");
  fs::create_hard_link(result, dir / "hard-link-to-result.json");
  const std::string c = curve.string(), r = result.string(), dot = (dir / "." / curve.filename()).string();
  const std::string link = (dir / "link-to-curve.json").string(), hard = (dir / "hard-link-to-result.json").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"medial " + c + " -o " + dot, "is the input curve"},
      {"medial " + c + " -o " + link, "is the input curve"},
      {"midstructure " + c + " --epsilon 0.1 -o " + c, "is the input curve"},
      {"render " + c + " -o " + link, "is the input curve"},
      {"render " + c + " --result " + r + " -o " + r, "is the --result"},
      {"render " + c + " --result " + r + " -o " + hard, "is the --result"},
      {"check " + r + " --curve " + c + " -o " + hard, "is the candidate"},
      {"check " + r + " --curve " + c + " --junit " + dot, "is the curve"},
      {"fit " + shape.string() + " -o " + shape.string(), "is the input shape"},
      // The first curve's NAME.expected.json is the second input (a curve that happens to carry that name).
      {"golden " + c + " " + (dir / "g" / "ellipse.expected.json").string() + " --force -o " + (dir / "g").string(),
       "is an input curve"},
  };
  fs::create_directories(dir / "g");
  fs::copy_file(curve, dir / "g" / "ellipse.expected.json");
  const std::string curve_before = slurp(curve), result_before = slurp(result), shape_before = slurp(shape);
  for (const auto& [arguments, what] : cases) {
    CAPTURE(arguments);
    failed_cleanly(run_cli(arguments), 2, what);
  }
  CHECK(slurp(curve) == curve_before);
  CHECK(slurp(result) == result_before);
  CHECK(slurp(shape) == shape_before);
  CHECK(slurp(dir / "g" / "ellipse.expected.json") == curve_before);
}

TEST_CASE("OUTPUTS_DISTINCT: two outputs of one run never share a file, and nothing is written when they would") {
  const fs::path dir = scratch("outputs");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  fs::copy_file(fixture("curves/ellipse-two-ends-one-sink.curve.json"), dir / "a" / "shape.curve.json");
  fs::copy_file(fixture("curves/dumbbell-neck-source.curve.json"), dir / "b" / "shape.curve.json");
  const auto r = run_cli("golden " + (dir / "a" / "shape.curve.json").string() + " " +
                         (dir / "b" / "shape.curve.json").string() + " -o " + (dir / "golden").string());
  failed_cleanly(r, 2, "would both write it");
  CHECK_FALSE(fs::exists(dir / "golden"));

  // Golden data written into the folder that holds the curve keeps the curve as its own copy.
  const std::string before = slurp(dir / "a" / "shape.curve.json");
  const auto in_place = run_cli("golden " + (dir / "a" / "shape.curve.json").string() + " -o " + (dir / "a").string());
  CHECK(in_place.exit_code == 0);
  CHECK(slurp(dir / "a" / "shape.curve.json") == before);
  CHECK(fs::exists(dir / "a" / "shape.expected.json"));
}

TEST_CASE("ATOMIC_WRITES: a write that fails leaves what was there and no partial file, with exit 4") {
  const fs::path dir = scratch("atomic");
  const std::string curve = fixture("curves/ellipse-two-ends-one-sink.curve.json");
  // A directory in the output's place: the finished file cannot be renamed onto it.
  fs::create_directories(dir / "taken" / "inside");
  write(dir / "taken" / "inside" / "keep.txt", "the user's file");
  failed_cleanly(run_cli("medial --mode fast " + curve + " -o " + (dir / "taken").string()), 4, "cannot write");
  CHECK(slurp(dir / "taken" / "inside" / "keep.txt") == "the user's file");
  failed_cleanly(run_cli("medial --mode fast " + curve + " -o " + (dir / "missing" / "x.json").string()), 4,
                 "No such file or directory");
  failed_cleanly(run_cli("fit " + fixture("shapes/mpeg7/Heart-1.ctx") + " -o " + (dir / "taken").string()), 4,
                 "cannot write");
  CHECK(partial_files(dir).empty());

  // A successful write replaces the old file as a whole.
  write(dir / "old.json", std::string(100000, 'x'));
  REQUIRE(run_cli("medial --mode fast " + curve + " -o " + (dir / "old.json").string()).exit_code == 0);
  CHECK(slurp(dir / "old.json").rfind("{", 0) == 0);
  CHECK(slurp(dir / "old.json").find('x') == std::string::npos);
  CHECK(partial_files(dir).empty());
}

TEST_CASE("FINITE_OPTIONS: NaN, infinities and out-of-range values are refused naming the option, briefly") {
  const std::string curve = fixture("curves/ellipse-two-ends-one-sink.curve.json");
  const std::string shape = fixture("shapes/mpeg7/Heart-1.ctx"), mesh = fixture("meshes/sphere.off");
  const fs::path dir = scratch("options");
  const std::string out = (dir / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"check " + curve + " --curve " + curve + " --tol nan", "--tol"},
      {"check " + curve + " --curve " + curve + " --tol 1e400", "--tol"},
      {"midstructure " + curve + " --epsilon nan", "--epsilon"},
      {"midstructure " + curve + " --epsilon -inf", "--epsilon"},
      {"explain " + curve + " --at 0,0 --radius -1e300", "--radius"},
      {"explain " + curve + " --at nan,0", "--at"},
      {"fit " + shape + " -o " + out + " --tolerance nan", "--tolerance"},
      {"fit " + shape + " -o " + out + " --relative-tolerance inf", "--relative-tolerance"},
      {"fit " + shape + " -o " + out + " --presmooth nan", "--presmooth"},
      {"fit " + shape + " -o " + out + " --smoothing -1", "--smoothing"},
      {"medial " + curve + " --limit junction_boxes_early=nan", "junction_boxes_early"},
      {"slices " + mesh + " --auto -o " + out + " --epsilon nan", "--epsilon"},
      {"slices " + mesh + " --auto -o " + out + " --pin-radius nan", "--pin-radius"},
      {"slices " + mesh + " --auto -o " + out + " --fit-tol inf", "--fit-tol"},
      {"slices " + mesh + " --auto -o " + out + " --smoothing nan", "--smoothing"},
  };
  for (const auto& [arguments, option] : cases) {
    CAPTURE(arguments);
    failed_cleanly(run_cli(arguments), 2, option);
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("JSON_DEPTH_LIMIT: deeply nested JSON in any reader is refused with exit 2, not a crash") {
  const fs::path dir = scratch("depth");
  const std::string curve = fixture("curves/ellipse-two-ends-one-sink.curve.json");
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  write(dir / "curve.json", R"({"schema":"gsm.curve/1","degree":3,"control_points":)" + deep + "}");
  write(dir / "result.json", R"({"schema":"gsm.medial/1","points":)" + deep + "}");
  write(dir / "polygon.json", R"({"schema":"gsm.polygon/1","points":)" + deep + "}");
  // Brackets inside strings are text, not nesting.
  write(dir / "strings.json", R"({"schema":"gsm.polygon/1","note":")" + std::string(1000, '[') +
                                  R"(\"","points":[[0,0],[4,0],[4,3],[0,3]]})");
  const std::string nested = "nested deeper than 64 levels";
  failed_cleanly(run_cli("medial " + (dir / "curve.json").string()), 2, nested);
  failed_cleanly(run_cli("check " + (dir / "result.json").string() + " --curve " + curve), 2, nested);
  failed_cleanly(run_cli("render " + curve + " --result " + (dir / "result.json").string() + " -o " +
                         (dir / "x.svg").string()),
                 2, nested);
  failed_cleanly(run_cli("fit " + (dir / "polygon.json").string() + " -o " + (dir / "x.json").string()), 2, nested);
  CHECK(run_cli("fit " + (dir / "strings.json").string() + " -o " + (dir / "y.json").string()).exit_code == 0);
}

TEST_CASE("NAMED_FAILURES: a polygon that cannot be fitted names its file") {
  const fs::path dir = scratch("named");
  write(dir / "line.json", R"({"schema":"gsm.polygon/1","points":[[0,0],[1,1],[2,2]]})");
  failed_cleanly(run_cli("fit " + (dir / "line.json").string() + " -o " + (dir / "x.json").string()), 2,
                 (dir / "line.json").string() + ": cannot fit a curve: the outline encloses zero area");
}

TEST_CASE("SLICES_KEEP_THE_MESH: --force never replaces the mesh being sliced") {
  const fs::path dir = scratch("slices");
  const fs::path mesh = dir / "slice_sphere.off";
  fs::copy_file(fixture("meshes/sphere.off"), mesh);
  const std::string before = slurp(mesh);
  failed_cleanly(run_cli("slices " + mesh.string() + " --auto --force -o " + dir.string()), 2,
                 "refusing to overwrite it");
  CHECK(slurp(mesh) == before);
}
