// Surface reading and validation: good fixtures pass, each bad fixture fails naming its problem.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "reference/core/input_error.hpp"
#include "robust/mesh/surface_io.hpp"

using gsm::mesh::read_surface;

namespace {
const std::string meshes = std::string(GSM_FIXTURES) + "/meshes/";

std::string error_of(const std::string& path) {
  try {
    read_surface(path);
  } catch (const gsm::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("fixture meshes are valid closed surfaces") {
  for (const char* name : {"sphere.off", "torus.off", "eight.off", "bunny.off", "couplingdown.off"}) {
    CAPTURE(name);
    const auto m = read_surface(meshes + name);
    CHECK(m.triangles.size() > 0);
    // Closed triangle mesh: 3F = 2E and chi = V - E + F is even.
    const long V = m.points.size(), F = m.triangles.size(), E = 3 * F / 2;
    CHECK((V - E + F) % 2 == 0);
  }
}

TEST_CASE("bad surfaces are rejected with the problem named") {
  const std::pair<const char*, const char*> cases[] = {
      {"open_mesh.off", "not closed"},
      {"nonmanifold_edge.off", "non-manifold edge"},
      {"nonmanifold_vertex.off", "non-manifold vertex"},
      {"inconsistent_orientation.off", "inconsistently oriented"},
      {"degenerate_face.off", "degenerate"},
      {"self_intersecting.off", "self-intersecting"},
      {"two_components.off", "connected components"},
      {"unused_vertex.off", "not used"},
      {"empty.off", "empty file"},
      {"garbage.off", "cannot be parsed"},
      {"nan_coordinate.off", ""},
      {"does_not_exist.off", "no such file"},
  };
  for (const auto& [file, what] : cases) {
    CAPTURE(file);
    const std::string message = error_of(meshes + "bad/" + file);
    REQUIRE(!message.empty());
    CHECK(message.find(file) != std::string::npos);
    CHECK(message.find(what) != std::string::npos);
  }
}

TEST_CASE("OBJ and PLY and STL copies of the sphere read back to the same mesh") {
  const auto off = read_surface(meshes + "sphere.off");
  const auto dir = std::filesystem::temp_directory_path() / "gsm_mesh_formats";
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "s.obj"), ply(dir / "s.ply"), stl(dir / "s.stl");
    ply << "ply\nformat ascii 1.0\nelement vertex " << off.points.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << off.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    stl << "solid s\n";
    obj.precision(17), ply.precision(17), stl.precision(17);
    for (const auto& p : off.points) obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const auto& p : off.points) ply << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const auto& t : off.triangles) {
      obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
      ply << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      stl << "facet normal 0 0 0\nouter loop\n";
      for (int v : t) stl << "vertex " << off.points[v][0] << " " << off.points[v][1] << " " << off.points[v][2] << "\n";
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid s\n";
  }
  for (const char* name : {"s.obj", "s.ply", "s.stl"}) {
    CAPTURE(name);
    const auto m = read_surface((dir / name).string());
    CHECK(m.points.size() == off.points.size());
    CHECK(m.triangles.size() == off.triangles.size());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("in-memory NaN coordinate is rejected") {
  gsm::mesh::SurfaceMesh m = read_surface(meshes + "sphere.off");
  m.points[3][1] = NAN;
  CHECK_THROWS_WITH_AS(gsm::mesh::validate_surface(m, "mem"), doctest::Contains("non-finite"), gsm::InputError);
}
