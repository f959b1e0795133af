// The GSM of every closed mesh (`gsm run MESH --auto --slices 24`), checked from the written files by code of this
// test alone (nothing of robust/sweep is called): the bundled fixtures/meshes always, every .off of ../shared/meshes
// when present (the case "shared corpus present" says plainly when it is not). Per mesh: every vertex inside the
// closed mesh (CGAL Side_of_triangle_mesh), the written radius equal to the distance to the surface (brute force
// over all triangles, so also radius <= distance), every sheet a 2-manifold with boundary, the complex connected,
// its Euler characteristic 1 - genus (genus from the input surface) where no slice component is a gap (holes, no
// curve, no mid-structure), the reconstruction error recomputed, and gsm.json consistent with the PLY. Also: a scaled and
// translated copy gives the same sheet, curve and transition counts.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "oracle_tests/cli_run.hpp"
#include "oracle_tests/corpus_cases.hpp"

namespace {

namespace fs = std::filesystem;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using P3 = std::array<double, 3>;

const fs::path bundled = fs::path(GSM_FIXTURES) / "meshes";
const fs::path shared = fs::path(GSM_SHARED) / "meshes";

struct GsmFiles {
  std::vector<P3> points;
  std::vector<double> radius;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> sheet;
  std::vector<std::array<int, 2>> curve_edges;
  nlohmann::json json;
};

GsmFiles read_gsm(const fs::path& dir) {
  GsmFiles g;
  std::ifstream in(dir / "gsm.ply");
  REQUIRE_MESSAGE(in, "no gsm.ply in " << dir.string());
  std::string line;
  std::size_t nv = 0, nf = 0, ne = 0;
  std::vector<std::string> vertex_properties;
  std::string current;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string a, b, c;
    s >> a >> b >> c;
    if (a == "element") {
      current = b;
      (b == "vertex" ? nv : b == "face" ? nf : ne) = std::stoul(c);
    }
    if (a == "property" && current == "vertex") vertex_properties.push_back(c.empty() ? b : c);
  }
  REQUIRE(vertex_properties == std::vector<std::string>{"x", "y", "z", "radius", "u", "v"});
  for (std::size_t k = 0; k < nv; ++k) {
    double x, y, z, r, u, v;
    in >> x >> y >> z >> r >> u >> v;
    g.points.push_back({x, y, z});
    g.radius.push_back(r);
  }
  for (std::size_t k = 0; k < nf; ++k) {
    int n, a, b, c, s, red, green, blue;
    in >> n >> a >> b >> c >> s >> red >> green >> blue;
    REQUIRE(n == 3);
    g.faces.push_back({a, b, c});
    g.sheet.push_back(s);
  }
  for (std::size_t k = 0; k < ne; ++k) {
    int a, b, c;
    in >> a >> b >> c;
    g.curve_edges.push_back({a, b});
  }
  REQUIRE_MESSAGE(in, "gsm.ply ends early");
  std::ifstream j(dir / "gsm.json");
  g.json = nlohmann::json::parse(j);
  return g;
}

double point_triangle_distance(const P3& p, const P3& a, const P3& b, const P3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5: closest point by Voronoi regions of the triangle.
  auto sub = [](const P3& x, const P3& y) { return P3{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  auto dot = [](const P3& x, const P3& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  auto at = [&](const P3& o, const P3& u, double s, const P3& w, double t) {
    return P3{o[0] + s * u[0] + t * w[0], o[1] + s * u[1] + t * w[1], o[2] + s * u[2] + t * w[2]};
  };
  auto dist = [&](const P3& q) { return std::sqrt(dot(sub(p, q), sub(p, q))); };
  const P3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist(a);
  const P3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist(at(a, ab, d1 / (d1 - d3), ac, 0));
  const P3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist(at(a, ab, 0, ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist(at(b, sub(c, b), w, ab, 0));
  }
  const double denom = 1 / (va + vb + vc);
  return dist(at(a, ab, vb * denom, ac, vc * denom));
}

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(std::size_t n) : p(n) {
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<int>(i);
  }
  int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
};

void check_gsm(const fs::path& mesh_path, const fs::path& dir) {
  Mesh surface;
  {
    std::vector<K::Point_3> soup_points;
    std::vector<std::vector<std::size_t>> soup;
    REQUIRE_MESSAGE(CGAL::IO::read_polygon_soup(mesh_path.string(), soup_points, soup), "CGAL cannot read " << mesh_path.string());
    CGAL::Polygon_mesh_processing::orient_polygon_soup(soup_points, soup);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup_points, soup, surface);
    REQUIRE(surface.number_of_faces() == soup.size());
  }
  const long surface_chi = static_cast<long>(surface.number_of_vertices()) - static_cast<long>(surface.number_of_edges()) +
                           static_cast<long>(surface.number_of_faces());
  const long genus = (2 - surface_chi) / 2;
  std::vector<std::array<P3, 3>> triangles;
  for (auto f : surface.faces()) {
    std::array<P3, 3> t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      const auto& q = surface.point(v);
      t[k++] = {q.x(), q.y(), q.z()};
    }
    triangles.push_back(t);
  }
  const auto box = CGAL::bbox_3(surface.points().begin(), surface.points().end());
  const double diagonal = std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());

  const GsmFiles g = read_gsm(dir);
  REQUIRE(g.json.at("schema") == "gsm.gsm/1");
  const auto& counts = g.json.at("counts");
  CHECK(counts.at("vertices") == g.points.size());
  CHECK(counts.at("faces") == g.faces.size());
  REQUIRE(!g.faces.empty());
  const std::size_t sheet_count = g.json.at("sheets").size();
  std::size_t listed_faces = 0;
  for (const auto& s : g.json.at("sheets")) listed_faces += s.at("faces").get<std::size_t>();
  CHECK(listed_faces == g.faces.size());
  for (int s : g.sheet) REQUIRE((s >= 0 && static_cast<std::size_t>(s) < sheet_count));

  // Inside the solid. The medial axis reaches the surface at sharp convex edges (radius 0, couplingdown has many):
  // rounding puts such a vertex on either side, so outside is allowed only within 1e-12 of the diagonal.
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(surface);
  std::size_t outside = 0;
  double farthest_outside = 0;
  for (const auto& p : g.points)
    if (side(K::Point_3(p[0], p[1], p[2])) == CGAL::ON_UNBOUNDED_SIDE) {
      ++outside;
      double d = INFINITY;
      for (const auto& t : triangles) d = std::min(d, point_triangle_distance(p, t[0], t[1], t[2]));
      farthest_outside = std::max(farthest_outside, d);
    }
  CHECK_MESSAGE(farthest_outside <= 1e-12 * diagonal, outside << " of " << g.points.size()
                                                             << " GSM vertices outside the mesh, the farthest "
                                                             << farthest_outside / diagonal << " of the diagonal");
  if (outside > 0)
    MESSAGE(outside << " GSM vertices on the surface, outside by rounding (at most " << farthest_outside / diagonal
                    << " of the diagonal)");

  // Radius = distance to the surface, by brute force on an evenly strided subset of the vertices.
  const std::size_t stride = std::max<std::size_t>(1, g.points.size() / 300);
  double worst_radius_error = 0;
  for (std::size_t k = 0; k < g.points.size(); k += stride) {
    double d = INFINITY;
    for (const auto& t : triangles) d = std::min(d, point_triangle_distance(g.points[k], t[0], t[1], t[2]));
    CHECK(g.radius[k] <= d + 1e-9 * diagonal);
    worst_radius_error = std::max(worst_radius_error, std::fabs(g.radius[k] - d));
  }
  CHECK(worst_radius_error <= 1e-9 * diagonal);

  // Every sheet a 2-manifold with boundary: each edge in at most two of its faces, each vertex's link in the sheet
  // one path or one cycle.
  std::map<int, std::vector<std::size_t>> faces_of;
  for (std::size_t k = 0; k < g.faces.size(); ++k) faces_of[g.sheet[k]].push_back(k);
  std::size_t bad_sheets = 0;
  for (const auto& [sheet, faces] : faces_of) {
    std::map<std::pair<int, int>, int> edge_use;
    std::map<int, std::vector<std::pair<int, int>>> link;
    for (std::size_t k : faces) {
      const auto& f = g.faces[k];
      for (int e = 0; e < 3; ++e) {
        const int a = f[e], b = f[(e + 1) % 3], c = f[(e + 2) % 3];
        ++edge_use[{std::min(a, b), std::max(a, b)}];
        link[c].push_back({a, b});
      }
    }
    bool ok = std::all_of(edge_use.begin(), edge_use.end(), [](const auto& e) { return e.second <= 2; });
    for (const auto& [v, edges] : link) {
      std::map<int, int> id;
      for (const auto& [a, b] : edges) id.emplace(a, id.size()), id.emplace(b, id.size());
      UnionFind uf(id.size());
      for (const auto& [a, b] : edges) uf.p[uf.find(id[a])] = uf.find(id[b]);
      std::set<int> roots;
      for (const auto& [w, i] : id) roots.insert(uf.find(i));
      ok = ok && roots.size() == 1;
    }
    bad_sheets += !ok;
  }
  CHECK_MESSAGE(bad_sheets == 0, bad_sheets << " of " << faces_of.size() << " sheets are not 2-manifolds with boundary");

  // Connected, and its Euler characteristic.
  UnionFind uf(g.points.size());
  std::set<std::pair<int, int>> edges;
  auto join = [&](int a, int b) {
    edges.insert({std::min(a, b), std::max(a, b)});
    uf.p[uf.find(a)] = uf.find(b);
  };
  for (const auto& f : g.faces)
    for (int e = 0; e < 3; ++e) join(f[e], f[(e + 1) % 3]);
  for (const auto& e : g.curve_edges) join(e[0], e[1]);
  std::set<int> pieces;
  for (std::size_t v = 0; v < g.points.size(); ++v) pieces.insert(uf.find(static_cast<int>(v)));
  const long chi = static_cast<long>(g.points.size()) - static_cast<long>(edges.size()) + static_cast<long>(g.faces.size());
  CHECK(counts.at("euler_characteristic") == chi);
  const std::size_t gaps = g.json.at("gaps").size(), unresolved = g.json.at("unresolved").size();
  MESSAGE(mesh_path.filename().string() << ": " << sheet_count << " sheets, " << g.json.at("curves").size()
                                        << " curve elements, chi " << chi << " (solid: " << 1 - genus << "), "
                                        << pieces.size() << " connected piece(s), " << gaps << " gap components, "
                                        << unresolved << " unresolved slice pairs, reconstruction error "
                                        << g.json.at("reconstruction_error").get<double>());
  // The corpus meshes the sweep resolves completely at these settings stay resolved: a regression in matching shows
  // here as a failure, not as a message.
  static const std::set<std::string> resolved_corpus{"armadillo", "bunny",       "couplingdown", "dolphin",
                                                     "eight",     "elephant",    "fandisk",      "fertility",
                                                     "hand",      "kitten",      "kitten-2500",  "rockerarm",
                                                     "sphere",    "spot",        "torus"};
  if (resolved_corpus.count(mesh_path.stem().string())) {
    CHECK(gaps == 0);
    CHECK(unresolved == 0);
  }
  // The sweep never gets the topology wrong silently: where it resolved every slice pair and every component has a
  // mid-structure, the complex is connected with the solid's Euler characteristic; otherwise it says where it did not.
  if (gaps == 0 && unresolved == 0) {
    CHECK(pieces.size() == 1);
    CHECK(chi == 1 - genus);
  } else {
    MESSAGE("connectivity and Euler characteristic not required: " << gaps << " components with holes or without a "
            "mid-structure, " << unresolved << " unresolved slice pairs (listed in gsm.json)");
  }

  // Reconstruction error: on meshes with at most 4000 vertices the sweep measures every vertex; recompute it.
  if (surface.number_of_vertices() <= 4000) {
    double worst = 0;
    for (const auto& q : surface.points()) {
      double best = INFINITY;
      for (std::size_t k = 0; k < g.points.size(); ++k)
        best = std::min(best, std::max(0.0, std::hypot(q.x() - g.points[k][0], q.y() - g.points[k][1], q.z() - g.points[k][2]) -
                                                 g.radius[k]));
      worst = std::max(worst, best);
    }
    CHECK(std::fabs(worst / diagonal - g.json.at("reconstruction_error").get<double>()) <= 1e-9);
  }
}

// Case names (CMake lists them, as for test_mesh_corpus): "shared corpus present", then "gsm bundled FILE" and
// "gsm shared FILE" for fixtures/meshes/FILE and the .off meshes of ../shared/meshes not bundled.
void run_case(const std::string& name) {
  if (name == "shared corpus present") {
    std::error_code ec;
    if (fs::is_directory(shared, ec))
      MESSAGE("../shared/meshes found: the corpus meshes run too");
    else
      MESSAGE("../shared/meshes NOT found (" << shared.string() << "): only the bundled meshes run");
    return;
  }
  const bool is_bundled = name.rfind("gsm bundled ", 0) == 0;
  const fs::path mesh = (is_bundled ? bundled : shared) / name.substr(name.rfind(' ') + 1);
  const fs::path out = fs::temp_directory_path() / ("gsm-sweep-test-" + std::to_string(::getpid()) + "-" + mesh.stem().string());
  fs::remove_all(out);
  const auto r = gsm::testing::run_cli("run " + mesh.string() + " --auto --slices 24 -o " + out.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  check_gsm(mesh, out);
  fs::remove_all(out);
}

}  // namespace

#include "test_sweep_gsm.cases"

// A copy of a bundled OFF mesh with every vertex moved by `motion`, at 17 digits.
fs::path moved_copy(const std::string& name, const std::function<P3(const P3&)>& motion, const std::string& tag) {
  std::ifstream in(bundled / (name + ".off"));
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> header >> nv >> nf >> ne;
  const fs::path copy = fs::temp_directory_path() / ("gsm-sweep-" + tag + "-" + std::to_string(::getpid()) + ".off");
  std::ofstream out(copy);
  out.precision(17);
  out << "OFF\n" << nv << ' ' << nf << " 0\n";
  for (std::size_t k = 0; k < nv; ++k) {
    P3 p;
    in >> p[0] >> p[1] >> p[2];
    const P3 q = motion(p);
    out << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
  }
  std::string rest;
  std::getline(in, rest);
  while (std::getline(in, rest)) out << rest << '\n';
  return copy;
}

// gsm run on the bundled mesh and on its moved copy with the same pin options; the two GSMs must agree in every
// count, in the levels each sheet spans and (for --auto) in the pins chosen.
void check_same_gsm(const std::string& name, const fs::path& copy, const std::string& pins) {
  const fs::path a = fs::temp_directory_path() / ("gsm-sweep-a-" + std::to_string(::getpid()));
  const fs::path b = fs::temp_directory_path() / ("gsm-sweep-b-" + std::to_string(::getpid()));
  fs::remove_all(a);
  fs::remove_all(b);
  const auto ra = gsm::testing::run_cli("run " + (bundled / (name + ".off")).string() + " " + pins + " -o " + a.string());
  const auto rb = gsm::testing::run_cli("run " + copy.string() + " " + pins + " -o " + b.string());
  REQUIRE_MESSAGE(ra.exit_code == 0, ra.err);
  REQUIRE_MESSAGE(rb.exit_code == 0, rb.err);
  const GsmFiles ga = read_gsm(a), gb = read_gsm(b);
  for (const char* key : {"sheets", "curves", "euler_characteristic", "transitions", "unresolved"})
    CHECK_MESSAGE(ga.json.at("counts").at(key) == gb.json.at("counts").at(key), key);
  REQUIRE(ga.json.at("sheets").size() == gb.json.at("sheets").size());
  for (std::size_t k = 0; k < ga.json.at("sheets").size(); ++k)
    CHECK(ga.json.at("sheets")[k].at("slices") == gb.json.at("sheets")[k].at("slices"));
  std::ifstream ma(a / "slices" / "manifest.json"), mb(b / "slices" / "manifest.json");
  const auto ja = nlohmann::json::parse(ma), jb = nlohmann::json::parse(mb);
  for (const char* key : {"min", "max"})
    for (std::size_t k = 0; k < ja.at("constraints").at(key).size(); ++k)
      CHECK(ja.at("constraints").at(key)[k].at("vertex") == jb.at("constraints").at(key)[k].at("vertex"));
  CHECK(ja.at("slices").size() == jb.at("slices").size());
  MESSAGE(name << ": faces " << ga.faces.size() << " and " << gb.faces.size());
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(copy);
}

TEST_CASE("a scaled and translated sphere gives the same GSM") {
  // Scale 8 and integer offsets: exact in doubles, so only the unit frame's rounding separates the two runs.
  const auto motion = [](const P3& p) { return P3{8 * p[0] + 5, 8 * p[1] - 3, 8 * p[2] + 3}; };
  check_same_gsm("sphere", moved_copy("sphere", motion, "scaled"), "--min 108 --max 160");
}

// A rotation changes every coordinate's rounding; the pipeline turns the mesh onto its own canonical axes before
// TetGen, and --auto picks its pins from intrinsic distances, so the GSM must not change (before, the torus had 6
// sheets rotated and 5 upright, and --auto's skeleton picked different pins from run to run).
TEST_CASE("rotated, scaled and translated copies give the same GSM") {
  const auto quarter_turn = [](const P3& p) { return P3{-p[1], p[0], p[2]}; };
  const auto generic = [](const P3& p) {
    const double cx = std::cos(0.3), sx = std::sin(0.3), cz = std::cos(0.7), sz = std::sin(0.7);
    const P3 q{p[0], cx * p[1] - sx * p[2], sx * p[1] + cx * p[2]};
    return P3{7.3 * (cz * q[0] - sz * q[1]) + 11, 7.3 * (sz * q[0] + cz * q[1]) - 4, 7.3 * q[2] + 2};
  };
  for (const std::string name : {"torus", "bunny"}) {
    INFO(name);
    check_same_gsm(name, moved_copy(name, quarter_turn, "quarter"), "--auto");
    check_same_gsm(name, moved_copy(name, generic, "generic"), "--auto");
  }
}

// A cup whose dent's tip is the first point of its inner surface the levels reach (a hole born from a point) and
// whose tilted rim's lowest point cuts the ring (the hole closed at a saddle): the annular slices are solved as
// regions, the hole's cycle sweeps a tube capped at the tip and cut open at the rim, so the complex is one piece
// with the solid's Euler characteristic (genus 0: 1). Without regions those slices were gaps.
TEST_CASE("cup: a hole born from a point is capped, one closed at a pinch is cut open") {
  const fs::path mesh = bundled / "hole-events" / "cup-tilted-rim.off";
  const fs::path out = fs::temp_directory_path() / ("gsm-sweep-test-" + std::to_string(::getpid()) + "-cup");
  fs::remove_all(out);
  const auto r = gsm::testing::run_cli("run " + mesh.string() + " --min 0,0,0 --max=-1,0,0.92 -o " + out.string());
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto manifest = nlohmann::json::parse(std::ifstream(out / "slices" / "manifest.json"));
  std::set<std::string> hole_events;
  for (const auto& e : manifest.at("events")) hole_events.insert(e.at("kind").get<std::string>());
  CHECK(hole_events.count("hole_born") == 1);
  CHECK(hole_events.count("hole_closed") == 1);
  const auto gsm_json = nlohmann::json::parse(std::ifstream(out / "gsm.json"));
  int regions = 0;
  for (const auto& s : gsm_json.at("slices"))
    for (const auto& c : s.at("components"))
      if (c.at("curve").get<std::string>().find(".region.json") != std::string::npos) {
        ++regions;
        CHECK(c.at("status") == "sheet");
      }
  CHECK(regions >= 10);
  CHECK(gsm_json.at("gaps").empty());
  CHECK(gsm_json.at("unresolved").empty());
  check_gsm(mesh, out);  // with no gap and nothing unresolved: connected, Euler characteristic 1
  fs::remove_all(out);
}
