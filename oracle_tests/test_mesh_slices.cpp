// Tet meshes, harmonic function, level-set slices, flattening and fitting on small fixtures.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include "reference/core/input_error.hpp"
#include "robust/mesh/auto_pins.hpp"
#include "robust/mesh/slices.hpp"
#include "robust/mesh/surface_io.hpp"
#include "robust/mesh/tet.hpp"

using namespace gsm::mesh;

namespace {
const std::string meshes = std::string(GSM_FIXTURES) + "/meshes/";
// The icosphere fixture is coarse (162 vertices); refining inside and on the boundary keeps its slices smooth.
const char* sphere_switches = "pq1.3a0.002";

struct Setup {
  SurfaceMesh surface;
  TetMesh mesh;
  HarmonicResult harmonic;
};

Setup solve(const std::string& file, const std::string& switches, const std::string& lo, const std::string& hi,
            Solver solver = Solver::cg) {
  Setup s;
  s.mesh = load_tet_mesh(meshes + file, switches, s.surface);
  HarmonicOptions o;
  o.solver = solver;
  s.harmonic = solve_harmonic(s.mesh, resolve_constraints({lo}, s.mesh, s.surface, "--min"),
                              resolve_constraints({hi}, s.mesh, s.surface, "--max"), o);
  return s;
}

// Slices at the given levels: component counts, and every component's checks.
std::vector<int> component_counts(const Setup& s, const std::vector<double>& levels, bool check_components = true) {
  std::vector<double> sorted = s.harmonic.values;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> counts;
  for (double c : levels) {
    const auto comps = split_components(level_set(s.mesh, s.harmonic.values, separate_level(sorted, c)));
    counts.push_back(static_cast<int>(comps.size()));
    if (!check_components) continue;
    for (const auto& comp : comps) {
      CAPTURE(c);
      CHECK(comp.boundary_loops.size() >= 1);  // every slice reaches the surface
      if (!comp.is_disk()) continue;
      const ProcessedComponent pc = process_component(comp, {});
      CHECK(pc.flat.flipped == 0);
      REQUIRE(pc.has_curve);
      CHECK(pc.fit.max_error <= pc.fit.tolerance);
      CHECK(pc.fit.simple);
    }
  }
  return counts;
}
}  // namespace

TEST_CASE("TetGen keeps the input vertices and the boundary") {
  SurfaceMesh surface;
  const TetMesh m = load_tet_mesh(meshes + "torus.off", "pq1.5Y", surface);
  for (std::size_t i = 0; i < surface.points.size(); ++i) CHECK(m.points[i] == surface.points[i]);
  CHECK(m.boundary_faces.size() == surface.triangles.size());
  CHECK(m.tets.size() > surface.triangles.size() / 2);
}

// Measured by the page faults of this thread touching a fresh block afterwards, not by anything PrefaultedHeap reports.
TEST_CASE("PrefaultedHeap leaves its blocks in this thread's heap faulted in") {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // as gsm's main: blocks from the heap, and freed memory kept there
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  SurfaceMesh surface;
  surface.triangles.resize(8192);  // 16 MB of blocks
  auto faults = [](int who) {
    rusage r{};
    getrusage(who, &r);
    return r.ru_minflt;
  };
  const std::size_t bytes = std::size_t(12) << 20, pages = bytes / 4096;
  {
    const long before = faults(RUSAGE_SELF);
    const PrefaultedHeap heap(surface);
    // The helper's faults show in the process's count; wait for most of them (at most 30 s).
    for (int waited = 0; faults(RUSAGE_SELF) - before < 4000 && waited < 3000; ++waited) usleep(10000);
  }
  const long before = faults(RUSAGE_THREAD);
  char* block = static_cast<char*>(std::malloc(bytes));
  for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(block)[i] = 1;
  const long touched = faults(RUSAGE_THREAD) - before;
  std::free(block);
  CHECK_MESSAGE(touched < static_cast<long>(pages / 10), touched << " faults touching " << pages << " pages");
}

TEST_CASE("TetGen switches outside the allowed set are an input error") {
  SurfaceMesh surface = read_surface(meshes + "sphere.off");
  CHECK_THROWS_AS(tetrahedralize(surface, "pq1.5;rm"), gsm::InputError);
}

TEST_CASE("Medit .mesh input: a cube of five tets") {
  const auto path = (std::filesystem::temp_directory_path() / "gsm_cube5.mesh").string();
  {
    std::ofstream f(path);
    f << "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n";
    for (int i = 0; i < 8; ++i) f << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << " 0\n";
    // Standard 5-tet split of the unit cube (1-based ids).
    f << "Tetrahedra\n5\n1 2 3 5 0\n2 4 3 8 0\n2 5 6 8 0\n3 5 7 8 0\n2 3 5 8 0\nEnd\n";
  }
  const TetMesh m = read_medit(path);
  CHECK(m.tets.size() == 5);
  CHECK(m.boundary_faces.size() == 12);
  const auto h = solve_harmonic(m, {0}, {7}, {});
  CHECK(h.values[0] == 0);
  CHECK(h.values[7] == 1);
  std::filesystem::remove(path);
  std::ofstream(path) << "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 1 1 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n";
  CHECK_THROWS_WITH_AS(read_medit(path), doctest::Contains("out of range"), gsm::InputError);
  std::filesystem::remove(path);
}

TEST_CASE("harmonic function obeys the maximum principle with small residual and CG agrees with CHOLMOD") {
  const Setup cg = solve("sphere.off", sphere_switches, "0,0,-1", "0,0,1");
  const Setup ch = solve("sphere.off", sphere_switches, "0,0,-1", "0,0,1", Solver::cholmod);
  CHECK(cg.harmonic.outside_range == 0);
  CHECK(cg.harmonic.interior_extrema == 0);
  CHECK(cg.harmonic.min_free > 0);
  CHECK(cg.harmonic.max_free < 1);
  CHECK(cg.harmonic.residual < 1e-8);
  CHECK(ch.harmonic.residual < 1e-8);
  for (std::size_t v = 0; v < cg.harmonic.values.size(); ++v) CHECK(cg.harmonic.values[v] == doctest::Approx(ch.harmonic.values[v]).epsilon(1e-6));
  const Setup torus = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  CHECK(torus.harmonic.outside_range == 0);
  CHECK(torus.harmonic.interior_extrema == 0);
}

TEST_CASE("constraint resolution of ids and points with range and syntax errors") {
  SurfaceMesh surface;
  const TetMesh m = load_tet_mesh(meshes + "torus.off", "pq1.5Y", surface);
  CHECK(resolve_constraints({"5", "3", "5"}, m, surface, "--min") == std::vector<int>{3, 5});
  const auto far = resolve_constraints({"100,0,0"}, m, surface, "--min");
  REQUIRE(far.size() == 1);
  for (const auto& p : surface.points) CHECK(m.points[far[0]][0] >= p[0]);
  CHECK_THROWS_WITH_AS(resolve_constraints({"999999"}, m, surface, "--min"), doctest::Contains("out of range"), gsm::InputError);
  CHECK_THROWS_WITH_AS(resolve_constraints({"-1"}, m, surface, "--max"), doctest::Contains("out of range"), gsm::InputError);
  CHECK_THROWS_AS(resolve_constraints({"1,2"}, m, surface, "--max"), gsm::InputError);
  CHECK_THROWS_AS(resolve_constraints({"abc"}, m, surface, "--max"), gsm::InputError);
}

TEST_CASE("sphere gives one flattened and fitted disk per slice") {
  const Setup s = solve("sphere.off", sphere_switches, "0,0,-1", "0,0,1");
  for (int n : component_counts(s, uniform_levels(9))) CHECK(n == 1);
}

TEST_CASE("torus swept across its hole has one component at the ends and two in the middle") {
  const Setup s = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  const auto counts = component_counts(s, {0.1, 0.5, 0.9});
  CHECK(counts == std::vector<int>{1, 2, 1});
}

TEST_CASE("a level through a tet vertex still gives closed manifold slices") {
  const Setup s = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  int hits = 0;
  for (std::size_t v = 0; v < s.harmonic.values.size() && hits < 5; ++v) {
    const double c = s.harmonic.values[v];
    if (c <= 0.05 || c >= 0.95) continue;
    ++hits;
    const SliceMesh slice = level_set(s.mesh, s.harmonic.values, c);  // exactly at f[v], no separation
    std::vector<SliceComponent> comps;
    CHECK_NOTHROW(comps = split_components(slice));
    for (const auto& comp : comps) CHECK(comp.boundary_loops.size() >= 1);
  }
  CHECK(hits == 5);
}

TEST_CASE("slice triangles face increasing f") {
  const Setup s = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  const SliceMesh slice = level_set(s.mesh, s.harmonic.values, 0.37);
  // The torus sweep runs along +x, so the area-weighted normal of a slice points along +x.
  double nx = 0;
  for (const auto& t : slice.triangles) {
    const auto &a = slice.points[t[0]], &b = slice.points[t[1]], &c = slice.points[t[2]];
    nx += (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
  }
  CHECK(nx > 0);
}

TEST_CASE("metamorphic: rigid motion and uniform scaling keep slice and component counts") {
  const auto levels = uniform_levels(7);
  const Setup base = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  const auto lo = resolve_constraints({"-2,0,0"}, base.mesh, base.surface, "--min");
  const auto hi = resolve_constraints({"2,0,0"}, base.mesh, base.surface, "--max");
  // Rotate about z by 0.6 rad and x by 0.2, scale by 7.3, translate; the constraints follow the same vertices.
  auto motion = [](Point3 p) {
    const double c = std::cos(0.6), s = std::sin(0.6), c2 = std::cos(0.2), s2 = std::sin(0.2), k = 7.3;
    p = {c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]};
    p = {p[0], c2 * p[1] - s2 * p[2], s2 * p[1] + c2 * p[2]};
    return Point3{k * p[0] + 11, k * p[1] - 4, k * p[2] + 2};
  };
  SUBCASE("same tet mesh moved: identical counts at every level") {
    Setup t = base;
    for (auto& p : t.mesh.points) p = motion(p);
    t.harmonic = solve_harmonic(t.mesh, lo, hi, {});
    CHECK(component_counts(t, levels, false) == component_counts(base, levels, false));
  }
  SUBCASE("surface moved and tetrahedralized again: same counts away from the saddle levels") {
    SurfaceMesh moved = read_surface(meshes + "torus.off");
    for (auto& p : moved.points) p = motion(p);
    validate_surface(moved, "moved torus");
    Setup t;
    t.mesh = tetrahedralize(moved, "pq1.5Y");
    t.harmonic = solve_harmonic(t.mesh, lo, hi, {});
    const std::vector<double> safe{0.1, 0.5, 0.9};
    CHECK(component_counts(t, safe, false) == component_counts(base, safe, false));
  }
}

TEST_CASE("epsilon spacing on the torus: more levels for a smaller epsilon, every gap but the last at epsilon") {
  const Setup s = solve("torus.off", "pq1.5Y", "-2,0,0", "2,0,0");
  const FlowTracer tracer(s.mesh, s.harmonic.values);
  const double total = tracer.gap(1e-6, 1.0, default_flow_seeds).epsilon;  // the longest line from f = 0 to the top
  // Every flow line from near the f = 0 vertex to the top is at least about as long as the straight distance.
  const Point3 a = s.mesh.points[resolve_constraints({"-2,0,0"}, s.mesh, s.surface, "--min")[0]];
  const Point3 b = s.mesh.points[resolve_constraints({"2,0,0"}, s.mesh, s.surface, "--max")[0]];
  CHECK(total > 0.95 * std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  const auto coarse = epsilon_spacing(tracer, total / 4, 100, default_flow_seeds).levels;
  const auto fine = epsilon_spacing(tracer, total / 12, 100, default_flow_seeds).levels;
  CHECK(coarse.size() >= 3);
  CHECK(fine.size() > coarse.size());
  for (std::size_t i = 0; i + 1 < fine.size(); ++i) {
    CAPTURE(i);
    REQUIRE(fine[i] < fine[i + 1]);
    CHECK(tracer.gap(fine[i], fine[i + 1], default_flow_seeds).epsilon == doctest::Approx(total / 12).epsilon(1e-6));
  }
  CHECK(tracer.gap(fine.back(), 1.0, default_flow_seeds).epsilon <= total / 12 * (1 + 1e-9));
  CHECK_THROWS_AS(epsilon_spacing(tracer, total / 12, 5, default_flow_seeds), gsm::InputError);
}

TEST_CASE("--auto pins: far apart, and the same vertices when the mesh is turned and moved") {
  for (const std::string name : {"torus.off", "eight.off", "bunny.off", "sphere.off"}) {
    INFO(name);
    const SurfaceMesh surface = read_surface(meshes + name);
    const AutoConstraints pins = auto_constraints(surface);
    REQUIRE(pins.min_vertex >= 0);
    REQUIRE(pins.max_vertex >= 0);
    CHECK(pins.min_vertex != pins.max_vertex);
    // The ends of a geodesic diameter lie far apart in space too: measured against the largest distance between
    // any two vertices, found here by brute force.
    auto dist = [&](int a, int b) {
      const auto &p = surface.points[a], &q = surface.points[b];
      return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    };
    double diameter = 0;
    for (int a = 0; a < static_cast<int>(surface.points.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(surface.points.size()); ++b) diameter = std::max(diameter, dist(a, b));
    MESSAGE(name << ": pins " << pins.min_vertex << " and " << pins.max_vertex << ", " << dist(pins.min_vertex, pins.max_vertex)
                 << " apart; vertex diameter " << diameter);
    CHECK(dist(pins.min_vertex, pins.max_vertex) >= 0.9 * diameter);
    // Turned about an oblique axis and moved: the same two vertices.
    SurfaceMesh turned = surface;
    const double c = std::cos(1.1), s = std::sin(1.1);
    for (auto& p : turned.points) p = {c * p[0] - s * p[2] + 3, p[1] - 2, s * p[0] + c * p[2] + 1};
    const AutoConstraints again = auto_constraints(turned);
    CHECK(again.min_vertex == pins.min_vertex);
    CHECK(again.max_vertex == pins.max_vertex);
  }
}
