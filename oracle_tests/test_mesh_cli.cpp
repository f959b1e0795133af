// `gsm slices` end to end: output directory, manifest, curve files, exit codes and one-line errors.
#include <doctest/doctest.h>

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
  REQUIRE(m["slices"].size() == 3);
  std::vector<std::size_t> counts;
  for (const auto& s : m["slices"]) {
    counts.push_back(s["components"].size());
    CHECK(s["epsilon"].get<double>() > 0);
    for (const auto& c : s["components"]) {
      CHECK(fs::exists(dir / c["mesh"].get<std::string>()));
      REQUIRE(!c["curve"].is_null());
      std::ifstream cf(dir / c["curve"].get<std::string>());
      const auto curve = nlohmann::json::parse(cf);
      CHECK(curve["schema"] == "gsm.curve/1");
      CHECK(curve["knots"].size() == curve["control_points"].size() + 1);
      CHECK(c["fit_error"].get<double>() <= c["fit_tolerance"].get<double>());
      CHECK(c["flipped"] == 0);
      std::ifstream ply(dir / c["mesh"].get<std::string>());
      std::stringstream header;
      header << ply.rdbuf();
      CHECK(header.str().find("property double u\nproperty double v\n") != std::string::npos);
    }
  }
  CHECK(counts == std::vector<std::size_t>{1, 2, 1});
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
  check_one_error_line(gsm(torus + "--min 0 --max 1 -o " + dir.string(), "args"), "--slices");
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

TEST_CASE("--epsilon: every eps_i at E but the last, reported in the manifest; too many levels is an input error") {
  const fs::path dir = scratch / "epsilon";
  fs::remove_all(dir);
  const std::string torus = meshes + "torus.off --min=-2,0,0 --max 2,0,0 ";
  REQUIRE(gsm(torus + "--epsilon 0.5 -o " + dir.string(), "epsilon").code == 0);
  std::ifstream in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(in);
  CHECK(m["spacing"]["mode"] == "epsilon");
  CHECK(m["spacing"]["target"] == 0.5);
  CHECK(m["spacing"]["epsilon_first"].get<double>() == doctest::Approx(0.5).epsilon(0.02));
  const auto& slices = m["slices"];
  REQUIRE(slices.size() >= 3);
  for (std::size_t i = 0; i < slices.size(); ++i) {
    CAPTURE(i);
    const double eps = slices[i]["epsilon"].get<double>();
    if (i + 1 < slices.size()) CHECK(eps == doctest::Approx(0.5).epsilon(0.02));
    else CHECK(eps <= 0.5 * 1.02);
    CHECK(slices[i]["epsilon_seeds"].get<int>() > 0);
    for (const auto& c : slices[i]["components"]) CHECK(c["flatten_method"] == "lscm");
  }
  fs::remove_all(dir);
  check_one_error_line(gsm(torus + "--epsilon 0.05 --max-slices 3 -o " + dir.string(), "epsilon"), "--max-slices");
  CHECK(!fs::exists(dir));
}
