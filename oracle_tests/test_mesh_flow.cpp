// Gradient-flow lines (eps_i spacing) on fields with known flow lines, and the flip-free flattening fallback.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "robust/mesh/flow.hpp"
#include "robust/mesh/lscm.hpp"
#include "robust/mesh/slices.hpp"
#include "robust/mesh/surface_io.hpp"
#include "robust/mesh/tet.hpp"

using namespace gsm::mesh;

namespace {
const std::string meshes = std::string(GSM_FIXTURES) + "/meshes/";

// The unit cube [0, 1]^3, outward triangles, refined inside by TetGen.
TetMesh unit_cube() {
  SurfaceMesh cube;
  for (int i = 0; i < 8; ++i) cube.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    cube.triangles.push_back({q[0], q[1], q[2]});
    cube.triangles.push_back({q[0], q[2], q[3]});
  }
  validate_surface(cube, "cube");
  return tetrahedralize(cube, "pq1.5a0.0005");
}

int locate(const TetMesh& m, const Point3& p) {
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    auto vol = [&](const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
      const double e[3][3] = {{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {c[0] - a[0], c[1] - a[1], c[2] - a[2]}, {d[0] - a[0], d[1] - a[1], d[2] - a[2]}};
      return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
             e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    };
    const auto& X = m.points;
    if (vol(p, X[v[1]], X[v[2]], X[v[3]]) >= 0 && vol(X[v[0]], p, X[v[2]], X[v[3]]) >= 0 &&
        vol(X[v[0]], X[v[1]], p, X[v[3]]) >= 0 && vol(X[v[0]], X[v[1]], X[v[2]], p) >= 0)
      return static_cast<int>(t);
  }
  return -1;
}

std::vector<double> field(const TetMesh& m, double cx, double cy, double cz) {
  std::vector<double> f;
  for (const auto& p : m.points) f.push_back(cx * p[0] + cy * p[1] + cz * p[2]);
  return f;
}
}  // namespace

TEST_CASE("harmonic f = z on a cube: flow lines are vertical, eps_i is the level difference") {
  const TetMesh m = unit_cube();
  std::vector<int> bottom, top;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (m.points[v][2] == 0) bottom.push_back(static_cast<int>(v));
    if (m.points[v][2] == 1) top.push_back(static_cast<int>(v));
  }
  REQUIRE(bottom.size() >= 4);
  const HarmonicResult h = solve_harmonic(m, bottom, top, {});
  for (std::size_t v = 0; v < m.points.size(); ++v) REQUIRE(h.values[v] == doctest::Approx(m.points[v][2]).epsilon(1e-7));
  const FlowTracer tracer(m, h.values);
  for (auto [a, b] : {std::pair{0.1, 0.3}, {0.25, 0.9}, {0.6, 1.0}}) {
    CAPTURE(a);
    const FlowGap g = tracer.gap(a, b, default_flow_seeds);
    CHECK(g.seeds > 50);
    CHECK(g.stalled == 0);
    CHECK(g.epsilon == doctest::Approx(b - a).epsilon(1e-6));
  }
  const EpsilonSpacing spacing = epsilon_spacing(tracer, 0.2, 100, default_flow_seeds);
  REQUIRE(spacing.levels.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) CHECK(spacing.levels[i] == doctest::Approx(0.2 * (i + 1)).epsilon(1e-5));
}

TEST_CASE("a flow line leaving the boundary slides along the face, and along the edge of two faces") {
  const TetMesh m = unit_cube();
  SUBCASE("one face: f = x + z from (0.9, 0.5, 0.1) to f = 1.9") {
    const FlowTracer tracer(m, field(m, 1, 0, 1));
    const Point3 p{0.9, 0.5, 0.1};
    const int t = locate(m, p);
    REQUIRE(t >= 0);
    // Straight along (1, 0, 1) to x = 1 (f = 1.2), then up the face x = 1 by 0.7.
    const FlowLine line = tracer.trace(t, p, 1.9, std::numeric_limits<double>::infinity());
    CHECK(!line.stalled);
    CHECK(line.end_value == doctest::Approx(1.9));
    CHECK(line.length == doctest::Approx(0.1 * std::sqrt(2.0) + 0.7).epsilon(1e-9));
    // The length budget stops it part way.
    const FlowLine part = tracer.trace(t, p, 1.9, 0.3);
    CHECK(part.length == doctest::Approx(0.3));
    CHECK(part.end_value == doctest::Approx(1.2 + (0.3 - 0.1 * std::sqrt(2.0))).epsilon(1e-9));
  }
  SUBCASE("two faces: f = x + y + z from (0.9, 0.9, 0.1) to f = 2.9") {
    const FlowTracer tracer(m, field(m, 1, 1, 1));
    const Point3 p{0.9, 0.9, 0.1};
    const int t = locate(m, p);
    REQUIRE(t >= 0);
    const FlowLine line = tracer.trace(t, p, 2.9, std::numeric_limits<double>::infinity());
    CHECK(!line.stalled);
    CHECK(line.length == doctest::Approx(0.1 * std::sqrt(3.0) + 0.7).epsilon(1e-9));
  }
  SUBCASE("a corner where f cannot increase any more stalls") {
    const FlowTracer tracer(m, field(m, 1, 1, 1));
    const Point3 p{0.5, 0.5, 0.5};
    const FlowLine line = tracer.trace(locate(m, p), p, 5.0, std::numeric_limits<double>::infinity());
    CHECK(line.stalled);
    CHECK(line.end_value == doctest::Approx(3.0).epsilon(1e-9));
    CHECK(line.length == doctest::Approx(0.5 * std::sqrt(3.0)).epsilon(1e-9));
  }
}

TEST_CASE("slices where LSCM flips triangles are flattened flip-free by the convex fallback") {
  // The meshes named in the issue, with the constraints `gsm slices --auto` picks (fixed here: CGAL's skeleton orders
  // sets by handle address, so a second call in one process can pick others) and TetGen switches under which these
  // levels gave LSCM flips (rejected before the fallback existed).
  struct Case {
    const char* file;
    const char* switches;
    int lo, hi;
  };
  for (const Case& k : {Case{"couplingdown.off", "pq1.5Y", 1562, 1486}, Case{"sphere.off", "pY", 108, 160},
                        Case{"eight.off", "pq2Y", 27, 34}}) {
    CAPTURE(k.file);
    SurfaceMesh surface;
    const TetMesh m = load_tet_mesh(meshes + k.file, k.switches, surface);
    const HarmonicResult h = solve_harmonic(m, {k.lo}, {k.hi}, {});
    std::vector<double> sorted = h.values;
    std::sort(sorted.begin(), sorted.end());
    int lscm_flipped = 0, fitted = 0;
    for (int i = 1; i <= 100; ++i) {
      const double c = separate_level(sorted, i / 101.0);
      for (auto& comp : split_components(level_set(m, h.values, c))) {
        if (comp.genus > 0) continue;
        const Flattening lscm = flatten_lscm(comp.mesh);
        if (lscm.ok()) continue;
        ++lscm_flipped;
        CAPTURE(c);
        const Flattening convex = flatten_convex(comp.mesh, comp.boundary_loops, &lscm);
        REQUIRE(convex.failure.empty());
        CHECK(convex.flipped == 0);
        CHECK((convex.method == "mean_value" || convex.method == "tutte"));
        for (const auto& loop : comp.boundary_loops) CHECK(polygon_is_simple(convex.uv, loop));
        // Without the LSCM map to blend towards: the plain convex map, flip-free as well.
        const Flattening plain = flatten_convex(comp.mesh, comp.boundary_loops);
        CHECK(plain.flipped == 0);
        CHECK(plain.lscm_blend == 0);
        const ProcessedComponent pc = process_component(comp, {});
        CHECK(pc.flat.method != "lscm");
        CHECK(pc.flat.flipped == 0);
        CHECK(pc.lscm_flipped == lscm.flipped);
        CHECK(!pc.flat.uv.empty());
        fitted += pc.has_curve;
      }
    }
    MESSAGE(std::string(k.file) << " (" << std::string(k.switches) << "): " << lscm_flipped << " components with LSCM flips, " << fitted
                   << " with a fitted curve after the fallback");
    CHECK(lscm_flipped > 0);
  }
}

TEST_CASE("convex fallback on an annulus: holes are closed virtually, the map is injective") {
  // A flat ring 1 <= r <= 2 with its hole, bent into 3D (z = 0.3 x^2) so the map is not the identity.
  SliceMesh ring;
  const int k = 24;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < k; ++i) {
      const double rad = 1 + 0.5 * r, ang = 2 * M_PI * i / k;
      const double x = rad * std::cos(ang), y = rad * std::sin(ang);
      ring.points.push_back({x, y, 0.3 * x * x});
    }
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < k; ++i) {
      const int a = r * k + i, b = r * k + (i + 1) % k, c = (r + 1) * k + i, d = (r + 1) * k + (i + 1) % k;
      ring.triangles.push_back({a, b, d});
      ring.triangles.push_back({a, d, c});
    }
  const auto comps = split_components(ring);
  REQUIRE(comps.size() == 1);
  REQUIRE(comps[0].boundary_loops.size() == 2);
  const Flattening f = flatten_convex(comps[0].mesh, comps[0].boundary_loops);
  REQUIRE(f.failure.empty());
  CHECK(f.flipped == 0);
  CHECK(f.method == "mean_value");
  for (const auto& loop : comps[0].boundary_loops) CHECK(polygon_is_simple(f.uv, loop));
  // A bow-tie is not simple.
  CHECK(!polygon_is_simple({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {0, 1, 2, 3}));
  CHECK(polygon_is_simple({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 2, 3}));
}
