// Components linked across levels against the Reeb graph: `gsm slices` on meshes of genus 1, 2, 1 and 4 with pins
// whose f runs through every handle (given as ids; kitten's and fertility's are the pairs an earlier, skeleton-based
// --auto picked, the eight's keep its first and last saddles out of the pins' tets); the graph
// of the manifest's components and prev/next links with degree-2 chains contracted must equal the Reeb graph of f
// computed by oracle_tests/reeb_oracle.hpp from all vertices of the written tet mesh, labels included (critical
// vertex per split, merge, birth and death), and have genus-many independent cycles. The slice PLYs' tet edges
// are checked against the tet mesh: each point is on its edge, at the slice's level.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "oracle_tests/reeb_oracle.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  fs::path mesh;
  std::string min, max;
  int genus;
};

void check_reeb(const Case& c) {
  INFO("mesh " << c.mesh.string() << " --min " << c.min << " --max " << c.max);
  if (!fs::exists(c.mesh)) {
    MESSAGE(c.mesh.string() << " is not present: this Reeb-graph case was not run");
    return;
  }
  REQUIRE_MESSAGE(fs::exists(GSM_CLI), "gsm binary missing at " GSM_CLI " (build target gsm first)");
  const fs::path dir = fs::temp_directory_path() / ("gsm_mesh_reeb_" + std::to_string(::getpid())) / c.mesh.stem();
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const std::string command = std::string(GSM_CLI) + " slices '" + c.mesh.string() + "' --min " + c.min + " --max " +
                              c.max + " --slices 8 -o '" + dir.string() + "' > /dev/null 2> '" + dir.string() + ".err'";
  const int status = std::system(command.c_str());
  REQUIRE_MESSAGE((WIFEXITED(status) && WEXITSTATUS(status) == 0), "gsm slices failed: " << command);
  std::ifstream in(dir / "manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  const auto& slices = manifest["slices"];
  REQUIRE(slices.size() >= 8);
  const gsm::testing::TetMeshFile tets = gsm::testing::read_tet_mesh_ply(dir / manifest["tet_mesh"]["file"].get<std::string>());
  CHECK(tets.tets.size() == manifest["tet_mesh"]["tets"].get<std::size_t>());

  const auto reeb = gsm::testing::reeb_graph(tets, slices.front()["value"].get<double>(), slices.back()["value"].get<double>());
  const auto linked = gsm::testing::slice_graph(manifest);
  CHECK(linked.edges == reeb.edges);
  CHECK(linked.nodes == reeb.nodes);
  CHECK(reeb.cycles() == c.genus);
  CHECK(linked.cycles() == c.genus);

  // Every slice vertex lies on the tet edge its PLY names, where f crosses the slice's level.
  double worst_offset = 0;
  for (const auto& s : slices) {
    const double level = s["value"].get<double>();
    for (const auto& comp : s["components"]) {
      std::ifstream ply(dir / comp["mesh"].get<std::string>());
      std::string line;
      std::size_t count = 0, properties = 0;
      while (std::getline(ply, line) && line != "end_header") {
        if (line.rfind("element vertex ", 0) == 0) count = std::stoul(line.substr(15));
        if (line.rfind("property double", 0) == 0 || line.rfind("property int", 0) == 0) ++properties;
      }
      for (std::size_t i = 0; i < count; ++i) {
        std::getline(ply, line);
        std::istringstream words(line);
        std::vector<double> values(properties);
        for (auto& x : values) words >> x;
        const int lo = static_cast<int>(values[properties - 2]), hi = static_cast<int>(values[properties - 1]);
        REQUIRE((lo >= 0 && hi >= 0 && lo < static_cast<int>(tets.f.size()) && hi < static_cast<int>(tets.f.size())));
        CHECK(tets.f[lo] < level);
        CHECK(tets.f[hi] >= level);
        const double t = (level - tets.f[lo]) / (tets.f[hi] - tets.f[lo]);
        for (int k = 0; k < 3; ++k)
          worst_offset = std::max(worst_offset, std::abs(tets.points[lo][k] + t * (tets.points[hi][k] - tets.points[lo][k]) - values[k]));
      }
    }
  }
  double extent = 0;
  for (int k = 0; k < 3; ++k) {
    double a = INFINITY, b = -INFINITY;
    for (const auto& p : tets.points) a = std::min(a, p[k]), b = std::max(b, p[k]);
    extent = std::max(extent, b - a);
  }
  CHECK(worst_offset <= 1e-12 * extent);
  MESSAGE(c.mesh.filename().string() << ": " << slices.size() << " levels, " << manifest["critical"].size()
                                     << " critical vertices, " << manifest["events"].size() << " events; Reeb graph "
                                     << reeb.nodes << " nodes, " << reeb.edges.size() << " arcs, " << reeb.cycles()
                                     << " cycles (genus " << c.genus << ")");
  fs::remove_all(dir);
  fs::remove(dir.string() + ".err");
}

const fs::path bundled = fs::path(GSM_FIXTURES) / "meshes";
const fs::path shared = fs::path(GSM_SHARED) / "meshes";

}  // namespace

TEST_CASE("Reeb graph: torus, genus 1, pins 559 and 16 (opposite sides of the hole)") { check_reeb({bundled / "torus.off", "559", "16", 1}); }
TEST_CASE("Reeb graph: eight, genus 2, pins 65 and 54 (near the two ends of the long axis)") { check_reeb({bundled / "eight.off", "65", "54", 2}); }
TEST_CASE("Reeb graph: kitten, genus 1, pins 17554 and 14471 (the --auto pair)") { check_reeb({shared / "kitten.off", "17554", "14471", 1}); }
TEST_CASE("Reeb graph: fertility, genus 4, pins 284 and 3599 (the --auto pair)") { check_reeb({shared / "fertility.off", "284", "3599", 4}); }
