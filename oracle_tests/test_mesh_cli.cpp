// `gsm slices` end to end: output directory, manifest, curve files, exit codes and one-line errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {
const std::string meshes = std::string(GSM_FIXTURES) + "/meshes/";
const fs::path scratch = fs::temp_directory_path() / "gsm_mesh_cli_test";

struct Run {
  int code;
  std::string err;
};
Run gsm(const std::string& args, const std::string& tag) {
  REQUIRE_MESSAGE(fs::exists(GSM_CLI), "gsm binary missing at " GSM_CLI " (build target gsm first)");
  fs::create_directories(scratch);
  const std::string err = (scratch / (tag + ".stderr")).string();
  const int status = std::system((std::string(GSM_CLI) + " slices " + args + " > /dev/null 2> " + err).c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WEXITSTATUS(status), s.str()};
}
void check_one_error_line(const Run& r, const std::string& what) {
  CHECK(r.code == 2);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(what) != std::string::npos);
}
}  // namespace

TEST_CASE("torus run writes manifest and meshes with uv and curves and refuses a non-empty directory without --force") {
  const fs::path dir = scratch / "torus";
  fs::remove_all(dir);
  const std::string args = meshes + "torus.off --min=-2,0,0 --max 2,0,0 --slices 3 -o " + dir.string();
  REQUIRE(gsm(args, "torus").code == 0);
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  CHECK(m["schema"] == "gsm.slices/1");
  CHECK(m["constraints"]["min"].size() == 1);
  // The 3 uniform levels and one just below and above the torus's split and merge saddles.
  REQUIRE(m["slices"].size() == 7);
  REQUIRE(m["critical"].size() == 2);
  std::vector<std::size_t> counts;
  for (const auto& s : m["slices"]) {
    if (s["placed"] == "regular") {
      counts.push_back(s["components"].size());
    } else {
      CHECK(s.contains("critical_vertex"));
    }
    CHECK(s["epsilon"].get<double>() > 0);
    for (const auto& c : s["components"]) {
      CHECK(fs::exists(dir / c["mesh"].get<std::string>()));
      REQUIRE(!c["curve"].is_null());
      std::ifstream cf(dir / c["curve"].get<std::string>());
      const auto curve = nlohmann::json::parse(cf);
      CHECK(curve["schema"] == "gsm.curve/1");
      CHECK(curve["knots"].size() == curve["control_points"].size() + 1);
      CHECK(c["fit_error"].get<double>() <= c["fit_tolerance"].get<double>());
      // The manifest names only curves gsm medial accepts: ask it.
      const std::string medial = std::string(GSM_CLI) + " medial --mode fast " + (dir / c["curve"].get<std::string>()).string() +
                                 " -o " + (scratch / "medial.json").string() + " 2> " + (scratch / "medial.err").string();
      const int status = std::system(medial.c_str());
      CHECK_MESSAGE(WEXITSTATUS(status) == 0, "gsm medial refused " << c["curve"].get<std::string>());
      CHECK(c["flipped"] == 0);
      std::ifstream ply(dir / c["mesh"].get<std::string>());
      std::stringstream header;
      header << ply.rdbuf();
      CHECK(header.str().find("property double u\nproperty double v\n") != std::string::npos);
    }
  }
  // The free range lies between the split and the merge: the uniform levels all cut both sides of the hole.
  CHECK(counts == std::vector<std::size_t>{2, 2, 2});
  CHECK(m["slices"].front()["components"].size() == 1);
  CHECK(m["slices"].back()["components"].size() == 1);
  CHECK(m["spacing"]["pinned_levels"] == 0);
  check_one_error_line(gsm(args, "torus"), "not empty");
  CHECK(gsm(args + " --force", "torus").code == 0);
}

TEST_CASE("bad input files: exit 2 with one error line naming the file") {
  for (const char* file : {"open_mesh.off", "nonmanifold_edge.off", "self_intersecting.off", "empty.off", "garbage.off",
                           "nan_coordinate.off", "degenerate_face.off"}) {
    CAPTURE(file);
    const fs::path dir = scratch / "bad";
    fs::remove_all(dir);
    check_one_error_line(gsm(meshes + "bad/" + file + " --min 0 --max 1 --slices 2 -o " + dir.string(), "bad"), file);
    CHECK(!fs::exists(dir));
  }
}

TEST_CASE("bad constraints and options") {
  const fs::path dir = scratch / "bad_args";
  fs::remove_all(dir);
  const std::string torus = meshes + "torus.off ";
  check_one_error_line(gsm(torus + "--min 0 --max 99999 --slices 2 -o " + dir.string(), "args"), "out of range");
  check_one_error_line(gsm(torus + "--min 3 --min 7 --max 7 --slices 2 -o " + dir.string(), "args"), "in both sets");
  check_one_error_line(gsm(torus + "--min 0 --max 1 --slices 3 --epsilon 0.1 -o " + dir.string(), "args"), "at most one");
  check_one_error_line(gsm(torus + "--min 0 --slices 2 -o " + dir.string(), "args"), "--max");
  check_one_error_line(gsm(torus + "--min 0,x,1 --max 1 --slices 2 -o " + dir.string(), "args"), "0,x,1");
}

TEST_CASE("--auto chooses and reports its constraints") {
  const fs::path dir = scratch / "auto";
  fs::remove_all(dir);
  REQUIRE(gsm(meshes + "eight.off --auto --slices 2 -o " + dir.string(), "auto").code == 0);
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  CHECK(m["constraints"]["mode"] == "auto");
  CHECK(!m["constraints"]["reason"].get<std::string>().empty());
  CHECK(m["constraints"]["min"][0]["vertex"] != m["constraints"]["max"][0]["vertex"]);
  fs::remove_all(dir);
}

TEST_CASE("--epsilon: every eps_i between regular levels at E but the last, reported in the manifest, and too many levels an input error") {
  const fs::path dir = scratch / "epsilon";
  fs::remove_all(dir);
  const std::string torus = meshes + "torus.off --min=-2,0,0 --max 2,0,0 ";
  REQUIRE(gsm(torus + "--epsilon 0.5 -o " + dir.string(), "epsilon").code == 0);
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  CHECK(m["spacing"]["mode"] == "epsilon");
  CHECK(m["spacing"]["target"] == 0.5);
  if (m["slices"][0]["placed"] == "regular") CHECK(m["spacing"]["epsilon_first"].get<double>() == doctest::Approx(0.5).epsilon(0.02));
  const auto& slices = m["slices"];
  REQUIRE(slices.size() >= 3);
  for (std::size_t i = 0; i < slices.size(); ++i) {
    CAPTURE(i);
    const double eps = slices[i]["epsilon"].get<double>();
    // Gaps next to a level placed around a critical value are not bound by E (lines from it may run longer).
    if (i + 1 < slices.size() && slices[i]["placed"] == "regular" && slices[i + 1]["placed"] == "regular")
      CHECK(eps == doctest::Approx(0.5).epsilon(0.02));
    CHECK(slices[i]["epsilon_seeds"].get<int>() > 0);
    for (const auto& c : slices[i]["components"]) CHECK(c["flatten_method"] == "lscm");
  }
  fs::remove_all(dir);
  check_one_error_line(gsm(torus + "--epsilon 0.05 --max-slices 3 -o " + dir.string(), "epsilon"), "--max-slices");
  CHECK(!fs::exists(dir));
}

TEST_CASE("bad meshes that crashed, aborted or ran out of memory: exit 2 with one error line") {
  const fs::path dir = scratch / "bad_mesh";
  const std::string rest = " --min 0 --max 1 --slices 2 -o " + dir.string();
  // z scaled by 1e-9: TetGen crashed (SIGSEGV); now refused before TetGen as too thin.
  fs::remove_all(dir);
  check_one_error_line(gsm(meshes + "bad/sphere_flat.off" + rest, "flat"), "too thin");
  CHECK(!fs::exists(dir));
  // Headers claiming 10^9 vertices in files of a few hundred bytes: refused before anything is allocated.
  for (const char* file : {"huge_vertex_count.off", "huge_vertex_count.ply", "huge_vertex_count.mesh"}) {
    CAPTURE(file);
    fs::remove_all(dir);
    check_one_error_line(gsm(meshes + "bad/" + file + rest, "huge"), "1000000000");
    CHECK(!fs::exists(dir));
  }
}

TEST_CASE("constraint ids must be surface vertices, and NaN and infinite option values are refused") {
  const fs::path dir = scratch / "bad_values";
  fs::remove_all(dir);
  const std::string sphere = meshes + "sphere.off ";
  // The sphere has 162 surface vertices; TetGen's first interior point is 162.
  check_one_error_line(gsm(sphere + "--min 162 --max 1 --slices 2 -o " + dir.string(), "interior"), "not a surface vertex");
  check_one_error_line(gsm(sphere + "--min 0 --max 162 --slices 2 -o " + dir.string(), "interior"), "not a surface vertex");
  for (const char* option : {"--fit-tol", "--smoothing", "--epsilon"})
    for (const char* value : {"nan", "-nan", "inf"}) {
      CAPTURE(option);
      CAPTURE(value);
      const std::string spacing = std::string(option) == "--epsilon" ? " " : " --slices 2 ";
      check_one_error_line(gsm(sphere + "--min 0 --max 1" + spacing + option + " " + value + " -o " + dir.string(), "nan"),
                           option);
    }
  CHECK(!fs::exists(dir));
}

namespace {
struct SliceSet {
  std::vector<double> values;
  std::vector<std::size_t> counts;                        // components per slice
  std::vector<std::pair<int, std::string>> critical;      // vertex and kind
  std::vector<std::vector<std::array<double, 3>>> components;  // slice vertices per component, in slice order
  std::vector<double> fit_errors;
};
SliceSet read_slices(const fs::path& dir, const std::array<double, 3>& centre, double scale) {
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  SliceSet set;
  for (const auto& c : m["critical"]) set.critical.push_back({c["vertex"].get<int>(), c["kind"].get<std::string>()});
  for (const auto& s : m["slices"]) {
    set.values.push_back(s["value"].get<double>());
    set.counts.push_back(s["components"].size());
    for (const auto& c : s["components"]) {
      std::ifstream ply(dir / c["mesh"].get<std::string>());
      std::string line;
      std::size_t count = 0;
      while (std::getline(ply, line) && line != "end_header")
        if (line.rfind("element vertex ", 0) == 0) count = std::stoul(line.substr(15));
      std::vector<std::array<double, 3>> points(count);
      for (auto& p : points) {
        std::getline(ply, line);
        std::istringstream words(line);
        for (int k = 0; k < 3; ++k) words >> p[k], p[k] = (p[k] - centre[k]) / scale;
      }
      set.components.push_back(points);
      set.fit_errors.push_back(c["fit_error"].is_null() ? -1 : c["fit_error"].get<double>() / scale);
    }
  }
  return set;
}
// Largest distance from a point of one set to the nearest point of the other, both ways.
double point_set_distance(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b) {
  double worst = 0;
  for (const auto* from : {&a, &b}) {
    const auto& to = from == &a ? b : a;
    for (const auto& p : *from) {
      double best = INFINITY;
      for (const auto& q : to) best = std::min(best, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
      worst = std::max(worst, best);
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("scaled by 1e300 and translated by 1e12: the same slices as the original (TetGen aborted and hung on them)") {
  const std::string pins = " --min 559 --max 16 --slices 5 -o ";
  const fs::path base = scratch / "similar_base", scaled = scratch / "similar_scaled", moved = scratch / "similar_moved";
  for (const auto& d : {base, scaled, moved}) fs::remove_all(d);
  REQUIRE(gsm(meshes + "torus.off" + pins + base.string(), "similar").code == 0);
  REQUIRE(gsm(meshes + "similar/torus_scaled_1e300.off" + pins + scaled.string(), "similar").code == 0);
  REQUIRE(gsm(meshes + "similar/torus_translated_1e12.off" + pins + moved.string(), "similar").code == 0);
  const SliceSet a = read_slices(base, {0, 0, 0}, 1), b = read_slices(scaled, {0, 0, 0}, 1e300),
                 c = read_slices(moved, {1e12, 1e12, 1e12}, 1);
  // Scaling: the unit frame sees the same numbers once rounding is cleared, so TetGen makes the same tets.
  CHECK(a.values == b.values);
  CHECK(a.critical == b.critical);
  REQUIRE(a.components.size() == b.components.size());
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    CAPTURE(i);
    CHECK(point_set_distance(a.components[i], b.components[i]) < 1e-12);
    CHECK(b.fit_errors[i] == doctest::Approx(a.fit_errors[i]).epsilon(1e-6));
  }
  // Translation by 1e12 rounds the input itself by up to 1e-4 (the torus is 6 wide), so TetGen places its Steiner
  // points differently and f moves a little (a saddle by up to 0.04): the same critical vertices, the same sequence of
  // component counts along f (a saddle may move past a uniform level), levels close.
  CHECK(a.critical == c.critical);
  auto along_f = [](std::vector<std::size_t> counts) {
    counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
    return counts;
  };
  CHECK(along_f(a.counts) == along_f(c.counts));
  REQUIRE(a.values.size() == c.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) CHECK(std::abs(a.values[i] - c.values[i]) < 0.05);
  // --auto ran the skeleton on the 1e12 coordinates and did not finish in 120 s; in the unit frame it is immediate.
  fs::remove_all(moved);
  CHECK(gsm(meshes + "similar/torus_translated_1e12.off --auto --slices 5 -o " + moved.string(), "similar").code == 0);
  for (const auto& d : {base, scaled, moved}) fs::remove_all(d);
}

TEST_CASE("a torus cut across its axis: every annulus is also written as gsm.region/1 with its hole") {
  const fs::path dir = scratch / "torus_annuli";
  fs::remove_all(dir);
  // The bottom and the top circle of the torus (axis z, tube radius 0.316, centre radius 0.684) as constraints,
  // so the levels are horizontal: annuli.
  std::ostringstream args;
  args << meshes << "torus.off --slices 3 -o " << dir.string();
  for (int k = 0; k < 8; ++k) {
    const double x = 0.684 * std::cos(k * M_PI / 4), y = 0.684 * std::sin(k * M_PI / 4);
    args << " --min " << x << "," << y << ",-0.316 --max " << x << "," << y << ",0.316";
  }
  REQUIRE(gsm(args.str(), "torus_annuli").code == 0);
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  int regions = 0;
  for (const auto& s : m["slices"])
    for (const auto& c : s["components"]) {
      CAPTURE(c["mesh"].get<std::string>());
      REQUIRE(c["holes"] == 1);
      REQUIRE(c["region"].is_string());
      ++regions;
      std::ifstream cf(dir / c["curve"].get<std::string>()), rf(dir / c["region"].get<std::string>());
      const auto curve = nlohmann::json::parse(cf), region = nlohmann::json::parse(rf);
      CHECK(curve["schema"] == "gsm.curve/1");
      CHECK(region["schema"] == "gsm.region/1");
      CHECK(region["outer"]["control_points"] == curve["control_points"]);
      REQUIRE(region["holes"].size() == 1);
      const double tolerance = c["fit_tolerance"].get<double>();
      CHECK(c["region_fit_error"].get<double>() <= tolerance);
      CHECK(region["holes"][0]["fit_error"].get<double>() <= tolerance);
      // The hole's control polygon runs clockwise around the centre of the outer one (an annulus).
      auto centre_and_turn = [](const nlohmann::json& points, double& cx, double& cy) {
        cx = cy = 0;
        for (const auto& p : points) cx += p[0].get<double>() / points.size(), cy += p[1].get<double>() / points.size();
        double area = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
          const auto &a = points[i], &b = points[(i + 1) % points.size()];
          area += a[0].get<double>() * b[1].get<double>() - a[1].get<double>() * b[0].get<double>();
        }
        return area;
      };
      double ox, oy, hx, hy;
      CHECK(centre_and_turn(region["outer"]["control_points"], ox, oy) > 0);
      CHECK(centre_and_turn(region["holes"][0]["control_points"], hx, hy) < 0);
      CHECK(std::hypot(hx - ox, hy - oy) < 0.1 * std::sqrt(std::abs(centre_and_turn(curve["control_points"], ox, oy))));
    }
  CHECK(regions >= 3);
  // Written regions are what gsm medial solves: the middle level's annulus on the exact path, every point certified,
  // and as many end points as junctions (#end - #junction = 2 - 2h, h = 1), counted here from its output.
  const auto& middle = m["slices"][m["slices"].size() / 2]["components"][0];
  const fs::path result = dir / "middle.medial.json";
  const std::string command = std::string(GSM_CLI) + " medial " + (dir / middle["region"].get<std::string>()).string() +
                              " -o " + result.string() + " 2> /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream rin(result);
  const auto medial = nlohmann::json::parse(rin);
  int ends = 0, junctions = 0;
  for (const auto& p : medial["points"]) {
    CHECK(p["status"] == "certified");
    ends += p["type"] == "end", junctions += p["type"] == "junction";
  }
  CHECK(ends == junctions);
  CHECK(medial["points"].size() > 0);
}
