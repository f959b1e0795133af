// `gsm sweep` and `gsm run` refusing bad input through the CLI, as a user meets it: exit 2 and one stderr line
// starting "error:" that names the file and field or value; the input left as it was. The bad slices directories
// are copies of a good one (the bundled sphere) with one thing broken each.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "oracle_tests/cli_run.hpp"
#include "robust/sweep/gsm_output.hpp"
#include "robust/sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using gsm::testing::fixture;
using gsm::testing::run_cli;
using gsm::testing::slurp;

fs::path scratch(const std::string& name) { return fs::temp_directory_path() / ("gsm-sweep-cli-" + std::to_string(::getpid()) + "-" + name); }

const fs::path& good_slices() {
  static const fs::path dir = [] {
    const fs::path d = scratch("good");
    fs::remove_all(d);
    const auto r = run_cli("slices " + fixture("meshes/sphere.off") + " --auto --slices 6 -o " + d.string());
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return d;
  }();
  return dir;
}

// A copy of the good slices directory with `edit` applied to its manifest.
fs::path broken_manifest(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  const fs::path d = scratch(name);
  fs::remove_all(d);
  fs::copy(good_slices(), d, fs::copy_options::recursive);
  nlohmann::json j = nlohmann::json::parse(slurp(d / "manifest.json"));
  edit(j);
  std::ofstream(d / "manifest.json") << j.dump();
  return d;
}

void expect_refusal(const std::string& arguments, const std::string& must_mention) {
  const auto r = run_cli(arguments);
  CHECK_MESSAGE(r.exit_code == 2, arguments << "\nstderr: " << r.err);
  CHECK_MESSAGE(r.err.rfind("error:", 0) == 0, r.err);
  CHECK_MESSAGE(std::count(r.err.begin(), r.err.end(), '\n') == 1, r.err);
  CHECK_MESSAGE(r.err.find(must_mention) != std::string::npos, "expected '" << must_mention << "' in: " << r.err);
}

}  // namespace

TEST_CASE("gsm sweep refuses a missing or non-slices directory") {
  expect_refusal("sweep " + scratch("absent").string() + " -o " + scratch("out-absent").string(), "not a directory");
  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  expect_refusal("sweep " + empty.string() + " -o " + scratch("out-empty").string(), "manifest.json");
  CHECK(!fs::exists(scratch("out-empty")));
}

TEST_CASE("gsm sweep refuses a garbage manifest") {
  const fs::path d = scratch("garbage");
  fs::remove_all(d);
  fs::copy(good_slices(), d, fs::copy_options::recursive);
  std::ofstream(d / "manifest.json") << "{ not json";
  expect_refusal("sweep " + d.string() + " -o " + scratch("out-garbage").string(), "not valid JSON");
}

TEST_CASE("gsm sweep names the manifest field that is wrong") {
  struct Case {
    std::string name, mention;
    std::function<void(nlohmann::json&)> edit;
  };
  const std::vector<Case> cases = {
      {"schema", "schema", [](nlohmann::json& j) { j["schema"] = "gsm.slices/0"; }},
      {"epsilon", "slices[1].epsilon", [](nlohmann::json& j) { j["slices"][1]["epsilon"] = "wide"; }},
      {"negative-epsilon", "slices[2].epsilon", [](nlohmann::json& j) { j["slices"][2]["epsilon"] = -1; }},
      {"levels", "slices[3].value", [](nlohmann::json& j) { j["slices"][3]["value"] = 0; }},
      {"index", "slices[0].index", [](nlohmann::json& j) { j["slices"][0]["index"] = 7; }},
      {"next", "components[0].next", [](nlohmann::json& j) { j["slices"][0]["components"][0]["next"] = {99}; }},
      {"prev-type", "components[0].prev", [](nlohmann::json& j) { j["slices"][1]["components"][0]["prev"] = "0"; }},
      {"mesh-escape", "components[0].mesh", [](nlohmann::json& j) { j["slices"][0]["components"][0]["mesh"] = "../x.ply"; }},
      {"missing-slices", "slices", [](nlohmann::json& j) { j.erase("slices"); }},
      {"tet-mesh", "tet_mesh", [](nlohmann::json& j) { j["tet_mesh"]["file"] = 3; }},
      {"placed", "slices[2].placed", [](nlohmann::json& j) { j["slices"][2]["placed"] = "sideways"; }},
      {"placed-missing", "slices[1].placed", [](nlohmann::json& j) { j["slices"][1].erase("placed"); }},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    const fs::path d = broken_manifest(c.name, c.edit);
    const std::string before = slurp(d / "manifest.json");
    expect_refusal("sweep " + d.string() + " -o " + scratch("out-" + c.name).string(), c.mention);
    CHECK(slurp(d / "manifest.json") == before);
  }
}

TEST_CASE("levels placed at critical values are simplified at the whole regular gap they lie in") {
  // Slice 2 marked as placed below a critical value: slices 1 and 2 form one run from the regular level 1 to the
  // next regular level 3, and both are simplified at ε1 + ε2; every other level at its own ε, but the last, whose
  // gap ends at the top of the free range, at least at the gap below it.
  const fs::path d = broken_manifest("placed-critical", [](nlohmann::json& j) { j["slices"][2]["placed"] = "below_critical"; });
  const nlohmann::json manifest = nlohmann::json::parse(slurp(d / "manifest.json"));
  const fs::path out = scratch("out-placed-critical");
  fs::remove_all(out);
  const auto r = run_cli("sweep " + d.string() + " -o " + out.string() + " --leaf-measure length");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json gsm = nlohmann::json::parse(slurp(out / "gsm.json"));
  CHECK(gsm["leaf_measure"] == "length");
  const nlohmann::json& slices = manifest["slices"];
  for (const auto& s : gsm["slices"]) {
    const int i = s["index"];
    const double own = slices[i]["epsilon"];
    const std::size_t last = slices.size() - 1;
    const double expected = i == 1 || i == 2                       ? double(slices[1]["epsilon"]) + double(slices[2]["epsilon"])
                            : static_cast<std::size_t>(i) == last ? std::max(own, double(slices[last - 1]["epsilon"]))
                                                                   : own;
    for (const auto& c : s["components"]) {
      CAPTURE(i);
      CHECK(double(c["epsilon"]) == doctest::Approx(expected).epsilon(1e-12));
    }
  }
  expect_refusal("sweep " + d.string() + " -o " + scratch("out-bad-measure").string() + " --leaf-measure depth",
                 "--leaf-measure");
}

TEST_CASE("gsm sweep refuses broken PLY files of the slices directory") {
  const fs::path d = scratch("ply");
  fs::remove_all(d);
  fs::copy(good_slices(), d, fs::copy_options::recursive);
  std::ofstream(d / "tet_mesh.ply") << "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty double x\nend_header\n1\n";
  expect_refusal("sweep " + d.string() + " -o " + scratch("out-ply").string(), "tet_mesh.ply");
  fs::copy(good_slices() / "tet_mesh.ply", d / "tet_mesh.ply", fs::copy_options::overwrite_existing);
  std::ofstream(d / "slice_0002_c0.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nend_header\nnan\n";
  expect_refusal("sweep " + d.string() + " -o " + scratch("out-ply2").string(), "slice_0002_c0.ply");
}

TEST_CASE("gsm sweep and gsm run refuse a non-empty output directory without --force") {
  const fs::path out = scratch("nonempty");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  expect_refusal("sweep " + good_slices().string() + " -o " + out.string(), "not empty");
  expect_refusal("run " + fixture("meshes/sphere.off") + " --auto -o " + out.string(), "not empty");
  CHECK(slurp(out / "keep.txt") == "mine");
}

TEST_CASE("gsm run refuses a bad mesh before writing anything") {
  const fs::path out = scratch("badmesh");
  fs::remove_all(out);
  expect_refusal("run " + fixture("meshes/bad/open_mesh.off") + " --auto -o " + out.string(), "open_mesh.off");
  expect_refusal("run " + fixture("meshes/bad/garbage.off") + " --auto -o " + out.string(), "garbage.off");
  expect_refusal("run " + fixture("meshes/sphere.off") + " --auto --threads -1 -o " + out.string(), "threads");
}

TEST_CASE("gsm sweep writes the four files and they agree on counts") {
  const fs::path out = scratch("four");
  fs::remove_all(out);
  const auto r = run_cli("sweep " + good_slices().string() + " -o " + out.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto j = nlohmann::json::parse(slurp(out / "gsm.json"));
  const std::size_t nv = j["counts"]["vertices"], nf = j["counts"]["faces"];
  // .ma: "V E F" header, then v / e / f lines (Q-MAT, MATFP, MATTopo).
  std::ifstream ma(out / "gsm.ma");
  std::size_t mv = 0, me = 0, mf = 0;
  ma >> mv >> me >> mf;
  CHECK(mv == nv);
  CHECK(mf == nf);
  std::size_t v_lines = 0, e_lines = 0, f_lines = 0;
  std::string line;
  std::getline(ma, line);
  while (std::getline(ma, line)) (line[0] == 'v' ? v_lines : line[0] == 'e' ? e_lines : f_lines)++;
  CHECK(v_lines == nv);
  CHECK(e_lines == me);
  CHECK(f_lines == nf);
  // .obj: as many v and f lines, one group per sheet.
  std::ifstream obj(out / "gsm.obj");
  std::size_t ov = 0, of = 0, groups = 0;
  while (std::getline(obj, line)) {
    ov += line.rfind("v ", 0) == 0;
    of += line.rfind("f ", 0) == 0;
    groups += line.rfind("g sheet_", 0) == 0;
  }
  CHECK(ov == nv);
  CHECK(of == nf);
  CHECK(groups == j["sheets"].size());
}

TEST_CASE("gsm sweep --exact takes every mid-structure from the exact path and lists exactly its degenerate points") {
  // The good slices with one curve replaced by a rounded square, whose centre disk touches it four times: a point
  // the exact path leaves degenerate by construction, so the listing has something to list.
  const fs::path slices = scratch("exact-slices"), out = scratch("exact");
  fs::remove_all(slices);
  fs::remove_all(out);
  fs::copy(good_slices(), slices, fs::copy_options::recursive);
  const auto manifest = nlohmann::json::parse(slurp(slices / "manifest.json"));
  const std::string replaced = manifest["slices"][3]["components"][0]["curve"];
  fs::copy_file(fixture("curves/rounded-square-center-four-contacts.curve.json"), slices / replaced,
                fs::copy_options::overwrite_existing);
  const auto r = run_cli("sweep " + slices.string() + " --exact -o " + out.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto j = nlohmann::json::parse(slurp(out / "gsm.json"));
  CHECK(j["mode"] == "exact");
  std::map<std::string, std::set<std::string>> listed;  // curve file -> ids gsm.json calls degenerate
  CHECK(!j["degenerate_points"].empty());
  for (const auto& d : j["degenerate_points"]) {
    listed[d["curve"].get<std::string>()].insert(d["id"].get<std::string>());
    // The listed command is one a user can paste: it runs and names the point.
    const std::string command = d["explain"];
    REQUIRE(command.rfind("gsm explain ", 0) == 0);
    const auto e = run_cli(command.substr(4));
    CHECK_MESSAGE(e.exit_code == 0, e.err);
    CHECK(e.out.find(std::string(d["id"])) != std::string::npos);
  }
  std::size_t solved = 0;
  for (const auto& slice : j["slices"])
    for (const auto& c : slice["components"]) {
      if (!c.contains("curve")) continue;
      INFO("slice " << slice["index"] << " component " << c["id"] << ": " << c.value("note", ""));
      if (c["status"] == "sheet" || c["status"] == "curve")
        CHECK((c["mode"] == "exact" || std::string(c.value("note", "")).find("exact tree incomplete") != std::string::npos));
      // The exact result of the same curve, solved apart: its degenerate points are the ones listed.
      const fs::path medial = out / ("medial-" + std::to_string(solved++) + ".json");
      const auto m = run_cli("medial --mode exact " + std::string(c["curve"]) + " -o " + medial.string());
      REQUIRE_MESSAGE(m.exit_code == 0, m.err);
      std::set<std::string> degenerate;
      const auto solved_apart = nlohmann::json::parse(slurp(medial));
      for (const auto& p : solved_apart["points"])
        if (p["status"] == "degenerate") degenerate.insert(p["id"].get<std::string>());
      const std::set<std::string>& in_gsm = listed[c["curve"].get<std::string>()];
      CHECK_MESSAGE(degenerate == in_gsm, "gsm medial: " << degenerate.size() << " degenerate, gsm.json lists "
                                                         << in_gsm.size());
    }
  CHECK(solved > 0);
}

TEST_CASE("gsm run --max-refine inserts a level between unresolved slice pairs, bounded, and reports each one") {
  expect_refusal("run " + fixture("meshes/sphere.off") + " --auto --max-refine 9 -o " + scratch("refine-9").string(),
                 "--max-refine");
  const fs::path out = scratch("refine");
  fs::remove_all(out);
  const auto r = run_cli("run " + fixture("meshes/sphere.off") + " --auto --max-refine 1 -o " + out.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto j = nlohmann::json::parse(slurp(out / "gsm.json"));
  const auto manifest = nlohmann::json::parse(slurp(out / "slices" / "manifest.json"));
  std::vector<double> refined;  // levels the slices placed as refinements
  for (const auto& s : manifest["slices"])
    if (s["placed"] == "refined") refined.push_back(s["value"]);
  CHECK(refined.size() == j["refinements"].size());
  CHECK((r.out.find("refine round 1:") != std::string::npos) == !j["refinements"].empty());
  for (const auto& f : j["refinements"]) {
    CHECK(f["round"] == 1);  // bounded by --max-refine 1
    const double below = f["between_levels"][0], above = f["between_levels"][1], level = f["level"];
    CHECK(below < level);
    CHECK(level < above);
    CHECK(std::any_of(refined.begin(), refined.end(), [&](double v) { return std::fabs(v - level) <= 1e-6; }));
  }
  if (j["refinements"].empty()) {
    // Nothing was refined: every pair left unresolved is a split or a merge, which a level in between only moves.
    for (const auto& u : j["unresolved"]) CHECK((u["below"].size() != 1 || u["above"].size() != 1));
  }
}

// gsm run hands the sweep the curves its slicing checked and the fast solves it began while slicing (SolvesAhead);
// with one thread it begins none. Both must give what the two stages give run one after the other, file for file:
// the cup's annular slices take the region path, its others the curve path.
TEST_CASE("gsm run gives what gsm slices then gsm sweep give, with its solves begun ahead or not") {
  const std::string mesh = fixture("meshes/hole-events/cup-tilted-rim.off"), levels = " --min 0,0,0 --max=-1,0,0.92";
  const fs::path ahead = scratch("ahead"), serial = scratch("serial"), staged = scratch("staged"), sliced = scratch("sliced");
  for (const auto& d : {ahead, serial, staged, sliced}) fs::remove_all(d);
  auto ok = [](const gsm::testing::CliRun& r) { REQUIRE_MESSAGE(r.exit_code == 0, r.err); };
  ok(run_cli("run " + mesh + levels + " -o " + ahead.string()));
  ok(run_cli("run " + mesh + levels + " --threads 1 -o " + serial.string()));
  ok(run_cli("slices " + mesh + levels + " -o " + sliced.string()));
  ok(run_cli("sweep " + sliced.string() + " -o " + staged.string()));
  const auto regions = nlohmann::json::parse(slurp(ahead / "gsm.json"));
  int region_components = 0;
  for (const auto& s : regions["slices"])
    for (const auto& c : s["components"])
      region_components += c["curve"].is_string() && c["curve"].get<std::string>().find(".region.json") != std::string::npos;
  CHECK(region_components >= 10);
  for (const fs::path& other : {serial, staged}) {
    INFO(other.string());
    for (const char* file : {"gsm.ply", "gsm.obj", "gsm.ma", "gsm.svg"}) CHECK_MESSAGE(slurp(ahead / file) == slurp(other / file), file);
    auto comparable = [](const fs::path& dir) {
      nlohmann::json j = nlohmann::json::parse(slurp(dir / "gsm.json"));
      for (const char* varies : {"timings", "input", "slices_dir"}) j.erase(varies);
      for (auto& s : j["slices"])
        for (auto& c : s["components"])
          if (c["curve"].is_string()) c["curve"] = fs::path(c["curve"].get<std::string>()).filename().string();
      return j;
    };
    CHECK(comparable(ahead) == comparable(other));
  }
  for (const auto& d : {ahead, serial, staged, sliced}) fs::remove_all(d);
}

TEST_CASE("SolvesAhead hands a solve over once, and only while the file holds the text it was solved from") {
  const fs::path curve = scratch("ahead-curve.json");
  fs::copy_file(fixture("curves/clockwise-ellipse-reversed.curve.json"), curve, fs::copy_options::overwrite_existing);
  gsm::sweep::SolvesAhead ahead(2);
  ahead.start(curve.string());
  ahead.finish();
  CHECK(ahead.take(curve.string()) != nullptr);
  CHECK(ahead.take(curve.string()) == nullptr);  // taken already
  ahead.start(curve.string());
  ahead.finish();
  fs::copy_file(fixture("curves/degree5-ellipse.curve.json"), curve, fs::copy_options::overwrite_existing);
  CHECK(ahead.take(curve.string()) == nullptr);  // solved from another text
  gsm::sweep::SolvesAhead none(1);  // one thread: nothing is begun early
  none.start(curve.string());
  none.finish();
  CHECK(none.take(curve.string()) == nullptr);
  fs::remove(curve);
}

namespace {
// A zigzag strip of `faces` triangles, the first half in sheet 0, the rest in sheet 1, inside a tetrahedron.
gsm::sweep::GsmResult strip(std::size_t faces) {
  gsm::sweep::GsmResult g;
  g.surface.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  g.surface.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (std::size_t k = 0; k < faces + 2; ++k) {
    gsm::sweep::GsmVertex v;
    v.point = {0.1 + 0.5 * static_cast<double>(k) / static_cast<double>(faces), 0.1 + 0.05 * static_cast<double>(k % 2), 0.2};
    g.vertices.push_back(v);
  }
  for (std::size_t k = 0; k < faces; ++k)
    g.faces.push_back({{static_cast<int>(k), static_cast<int>(k + 1), static_cast<int>(k + 2)}, k < faces / 2 ? 0 : 1});
  g.sheets.resize(2);
  return g;
}

// Triangles drawn: one per <polygon>, one per subpath ("M") of every <path>; and the number of shapes.
std::pair<std::size_t, std::size_t> drawn(const std::string& svg) {
  std::size_t triangles = 0, shapes = 0;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    if (svg.compare(at, 9, "<polygon ") == 0) ++triangles, ++shapes;
    if (svg.compare(at, 9, "<path d=\"") != 0) continue;
    ++shapes;
    const std::size_t end = svg.find('"', at + 9);
    triangles += static_cast<std::size_t>(std::count(svg.begin() + static_cast<long>(at), svg.begin() + static_cast<long>(end), 'M'));
  }
  return {triangles, shapes};
}
}  // namespace

TEST_CASE("gsm.svg draws every face: one polygon each up to max_picture_faces, beyond that as many in fewer shapes") {
  using gsm::sweep::max_picture_faces;
  const auto [small_triangles, small_shapes] = drawn(gsm::sweep::picture_svg(gsm::sweep::gsm_picture(strip(1000))));
  CHECK(small_triangles == 1000 + 4);  // the surface's 4 triangles too
  CHECK(small_shapes == 1000 + 4);
  const std::size_t faces = 3 * max_picture_faces + 7;
  const auto [triangles, shapes] = drawn(gsm::sweep::picture_svg(gsm::sweep::gsm_picture(strip(faces))));
  CHECK(triangles == faces + 4);
  CHECK(shapes <= max_picture_faces + 2 + 4);  // a run ends at a sheet change too
}

namespace {
// gsm.png's pixels, undoing the compression and the per-row filter PngCanvas writes (type 1: less the pixel before).
std::vector<std::array<int, 3>> pixels(const std::string& png, int size) {
  REQUIRE(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const std::size_t idat = png.find("IDAT");
  REQUIRE(idat != std::string::npos);
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  std::vector<unsigned char> raw(static_cast<std::size_t>(size) * (3 * size + 1));
  uLongf raw_size = raw.size();
  REQUIRE(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(png.data() + idat + 4), be32(idat - 4)) == Z_OK);
  REQUIRE(raw_size == raw.size());
  std::vector<std::array<int, 3>> out;
  for (int y = 0; y < size; ++y) {
    const unsigned char* row = &raw[static_cast<std::size_t>(y) * (3 * size + 1)];
    REQUIRE(row[0] == 1);
    std::array<int, 3> before{0, 0, 0};
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) before[c] = (before[c] + row[1 + 3 * x + c]) & 0xff;
      out.push_back(before);
    }
  }
  return out;
}
}  // namespace

TEST_CASE("gsm.png: each pixel painted by the area of it a shape covers, a path's overlapping triangles once") {
  using gsm::sweep::PngCanvas;
  const int size = 4;
  auto at = [&](const std::vector<std::array<int, 3>>& image, int x, int y) { return image[static_cast<std::size_t>(y * size + x)]; };
  PngCanvas canvas(size);
  // The left half as two triangles of one path overlapping along a diagonal: black, painted once.
  canvas.fill({{0, 0}, {2, 0}, {2, 4}, {0, 0}, {2, 4}, {0, 4}, {0, 0}, {2, 0}, {0, 4}}, {0, 0, 0}, 1);
  // Pixel (3, 0) cut in half by its diagonal, red at half opacity: a quarter of the way to red.
  canvas.fill({{3, 0}, {4, 0}, {4, 1}}, {255, 0, 0}, 0.5);
  // A line 1 wide along the middle of row 2 from x = 2 to 4, butt ends: green over exactly those two pixels.
  canvas.line({2, 2.5}, {4, 2.5}, 1, {0, 255, 0});
  const auto image = pixels(canvas.png(), size);
  CHECK(at(image, 0, 0) == std::array<int, 3>{0, 0, 0});
  CHECK(at(image, 1, 3) == std::array<int, 3>{0, 0, 0});
  CHECK(at(image, 2, 0) == std::array<int, 3>{255, 255, 255});
  CHECK(at(image, 3, 0) == std::array<int, 3>{255, 191, 191});
  CHECK(at(image, 2, 2) == std::array<int, 3>{0, 255, 0});
  CHECK(at(image, 3, 2) == std::array<int, 3>{0, 255, 0});
  CHECK(at(image, 3, 1) == std::array<int, 3>{255, 255, 255});
  // An outline grows a shape: a triangle of no area, widened by 0.5 on either side, covers its row of pixels.
  PngCanvas outlined(size);
  outlined.fill({{0, 1.5}, {2, 1.5}, {4, 1.5}}, {0, 0, 255}, 1, 0.5);
  const auto lined = pixels(outlined.png(), size);
  for (int x = 0; x < size; ++x) CHECK(at(lined, x, 1) == std::array<int, 3>{0, 0, 255});
  CHECK(at(lined, 0, 0) == std::array<int, 3>{255, 255, 255});
}
