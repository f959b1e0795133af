// Every closed mesh through `gsm slices --auto --slices 16`, each mesh its own test: the bundled fixtures/meshes
// always, and the surfaces (.off) and the Medit tet mesh (.mesh) of ../shared/meshes when that folder is present
// (the test "shared corpus present" says plainly when it is not). Checks on the written output: harmonic values
// in [0, 1] with the maximum-principle counts reported, eps_i reported, every slice boundary closed, no flipped uv
// triangle, every genus-0 component flattened, levels = the uniform ones plus at most two per critical vertex, no
// level crossing only pinned tets (recounted from tet_mesh.ply), symmetric prev/next links, and every written curve
// within tolerance of its boundary by the test's own dense Hausdorff sampler (a component without a curve must have
// a note). Then --epsilon E with E a third of the largest eps_i of that run, with the vertices --auto chose (no
// second skeleton) and curves fitted loosely (--fit-tol 0.05: this run checks the spacing, and tight fits cost): increasing levels, every eps_i between
// two regular levels in [0.9 E, 1.02 E], a last regular one at most E.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "oracle_tests/corpus_cases.hpp"
#include "oracle_tests/reeb_oracle.hpp"
#include "reference/core/vec2.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path bundled = fs::path(GSM_FIXTURES) / "meshes";
const fs::path shared = fs::path(GSM_SHARED) / "meshes";
constexpr int slice_count = 16;


struct Ply {
  std::vector<std::array<double, 5>> vertices;  // x y z [u v]
  std::vector<std::array<int, 3>> triangles;
  bool has_uv = false;
};

Ply read_ply(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot open " << path.string());
  Ply ply;
  std::string line;
  std::size_t nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string a, b, c;
    s >> a >> b >> c;
    if (a == "element" && b == "vertex") nv = std::stoul(c);
    if (a == "element" && b == "face") nf = std::stoul(c);
    if (a == "property" && c == "u") ply.has_uv = true;
  }
  ply.vertices.resize(nv);
  for (auto& v : ply.vertices) {
    std::getline(in, line);
    std::istringstream words(line);
    for (int k = 0; k < (ply.has_uv ? 5 : 3); ++k) words >> v[k];
  }
  ply.triangles.resize(nf);
  for (auto& t : ply.triangles) {
    int three = 0;
    in >> three >> t[0] >> t[1] >> t[2];
    REQUIRE(three == 3);
  }
  REQUIRE_MESSAGE(in, "truncated " << path.string());
  return ply;
}

// Boundary edges (directed edges without their twin) must form closed loops: at every vertex as many boundary
// edges leave as arrive, at most one each (the slices are manifold). Returns the number of loops, -1 if not closed.
int closed_boundary_loops(const Ply& ply) {
  std::set<std::pair<int, int>> directed;
  for (const auto& t : ply.triangles)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::map<int, int> next, in_degree;
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) {
      if (!next.emplace(a, b).second) return -1;
      if (++in_degree[b] > 1) return -1;
    }
  for (const auto& [a, b] : next)
    if (!next.count(b)) return -1;
  int loops = 0;
  std::set<int> seen;
  for (const auto& [start, b] : next) {
    if (seen.count(start)) continue;
    ++loops;
    for (int v = start; !seen.count(v); v = next.at(v)) seen.insert(v);
  }
  return loops;
}

// Boundary loops of the PLY (directed edges without their twin, followed vertex to vertex).
std::vector<std::vector<int>> boundary_loops(const Ply& ply) {
  std::set<std::pair<int, int>> directed;
  for (const auto& t : ply.triangles)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::map<int, int> next;
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) next[a] = b;
  std::vector<std::vector<int>> loops;
  std::set<int> seen;
  for (const auto& [start, b] : next) {
    if (seen.count(start)) continue;
    loops.emplace_back();
    for (int v = start; !seen.count(v); v = next.at(v)) seen.insert(v), loops.back().push_back(v);
  }
  return loops;
}

// Cox-de Boor on the periodically extended knots t_j = j: C(u) = sum_j P_(j mod n) N_(j,3)(u), written out
// independently of the fitter's span formulas.
gsm::Vec2 cox_de_boor(const std::vector<gsm::Vec2>& control, double u) {
  const int n = static_cast<int>(control.size());
  const int span = static_cast<int>(std::floor(u));
  gsm::Vec2 c{0, 0};
  for (int j = span - 3; j <= span; ++j) {
    // N_(j,0..3) at u by the recursion, on the knots j..j+4.
    double N[4];
    for (int i = 0; i < 4; ++i) N[i] = (u >= j + i && u < j + i + 1) ? 1 : 0;
    for (int d = 1; d <= 3; ++d)
      for (int i = 0; i + d < 4; ++i) N[i] = (u - (j + i)) / d * N[i] + ((j + i + d + 1) - u) / d * N[i + 1];
    const gsm::Vec2& p = control[((j % n) + n) % n];
    c[0] += N[0] * p[0], c[1] += N[0] * p[1];
  }
  return c;
}

double point_segment(const gsm::Vec2& p, const gsm::Vec2& a, const gsm::Vec2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0;
  return std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

// Both closed polygons are subdivided to pieces <= h and every sample's distance to the other polygon's segments
// is taken. Segments are sorted by their smallest x; a query starts from the segment nearest to the previous
// sample and scans only the segments whose x range can come within its current best.
double hausdorff(const std::vector<gsm::Vec2>& a, const std::vector<gsm::Vec2>& b, double h) {
  auto directed = [h](const std::vector<gsm::Vec2>& from, const std::vector<gsm::Vec2>& to) {
    std::vector<std::array<gsm::Vec2, 2>> segments;
    double widest = 0;
    for (std::size_t i = 0; i < to.size(); ++i) {
      gsm::Vec2 p = to[i], q = to[(i + 1) % to.size()];
      if (q[0] < p[0]) std::swap(p, q);
      segments.push_back({p, q});
      widest = std::max(widest, q[0] - p[0]);
    }
    std::sort(segments.begin(), segments.end(), [](const auto& x, const auto& y) { return x[0][0] < y[0][0]; });
    auto first_from = [&](double x) {
      return std::lower_bound(segments.begin(), segments.end(), x, [](const auto& s, double v) { return s[0][0] < v; });
    };
    double worst = 0;
    std::size_t previous = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
      const gsm::Vec2 &p = from[i], &q = from[(i + 1) % from.size()];
      const int pieces = std::max(1, static_cast<int>(std::ceil(std::hypot(q[0] - p[0], q[1] - p[1]) / h)));
      for (int k = 0; k < pieces; ++k) {
        const gsm::Vec2 x{p[0] + (q[0] - p[0]) * k / pieces, p[1] + (q[1] - p[1]) * k / pieces};
        double best = point_segment(x, segments[previous][0], segments[previous][1]);
        for (auto it = first_from(x[0] - best - widest); it != segments.end() && (*it)[0][0] <= x[0] + best; ++it) {
          const double d = point_segment(x, (*it)[0], (*it)[1]);
          if (d < best) best = d, previous = it - segments.begin();
        }
        worst = std::max(worst, best);
      }
    }
    return worst;
  };
  return std::max(directed(a, b), directed(b, a));
}

double signed_area(const std::vector<gsm::Vec2>& p) {
  double area = 0;
  for (std::size_t i = 0; i < p.size(); ++i) area += p[i][0] * p[(i + 1) % p.size()][1] - p[i][1] * p[(i + 1) % p.size()][0];
  return area / 2;
}

// The uv loops of a PLY, the outer boundary (loop of largest area) first.
std::vector<std::vector<gsm::Vec2>> uv_loops(const Ply& ply) {
  std::vector<std::vector<gsm::Vec2>> loops;
  for (const auto& loop : boundary_loops(ply)) {
    loops.emplace_back();
    for (int v : loop) loops.back().push_back({ply.vertices[v][3], ply.vertices[v][4]});
  }
  std::stable_sort(loops.begin(), loops.end(),
                   [](const auto& a, const auto& b) { return std::abs(signed_area(a)) > std::abs(signed_area(b)); });
  return loops;
}

// A written curve (degree 3, knots 0..n) sampled with chords <= h.
std::vector<gsm::Vec2> curve_samples(const nlohmann::json& curve, double h) {
  std::vector<gsm::Vec2> control;
  for (const auto& p : curve["control_points"]) control.push_back({p[0].get<double>(), p[1].get<double>()});
  REQUIRE(curve["degree"] == 3);
  REQUIRE(curve["knots"].size() == control.size() + 1);
  for (std::size_t i = 0; i < curve["knots"].size(); ++i) REQUIRE(curve["knots"][i].get<double>() == double(i));
  const int n = static_cast<int>(control.size());
  int per_span = 64;
  std::vector<gsm::Vec2> samples;
  for (bool fine = false; !fine;) {
    samples.clear();
    for (int i = 0; i < per_span * n; ++i) samples.push_back(cox_de_boor(control, double(i) / per_span));
    double longest = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const gsm::Vec2 &p = samples[i], &q = samples[(i + 1) % samples.size()];
      longest = std::max(longest, std::hypot(q[0] - p[0], q[1] - p[1]));
    }
    fine = longest <= h;
    per_span *= 2;
  }
  return samples;
}

// The written curve against the outer boundary (uv loop of largest area) of its PLY: the Hausdorff distance by
// the sampler above, curve sampled with chords <= h.
double curve_to_boundary(const nlohmann::json& curve, const Ply& ply, double h) {
  return hausdorff(curve_samples(curve, h), uv_loops(ply).front(), h);
}

int winding(const gsm::Vec2& p, const std::vector<gsm::Vec2>& loop) {
  double turn = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const gsm::Vec2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
    turn += std::atan2((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]),
                       (a[0] - p[0]) * (b[0] - p[0]) + (a[1] - p[1]) * (b[1] - p[1]));
  }
  return static_cast<int>(std::lround(turn / (2 * M_PI)));
}

// A component's gsm.region/1 file against its PLY: the outer curve is the component's curve file; every hole curve
// runs clockwise inside the outer curve and outside the other holes, and lies within the tolerance (as the
// sampler sees it) of a hole loop of its own. Returns the worst hole distance / tolerance.
double check_region(const fs::path& dir, const nlohmann::json& c, const nlohmann::json& curve, const Ply& ply) {
  REQUIRE(c["region"].is_string());
  std::ifstream in(dir / c["region"].get<std::string>());
  REQUIRE(in);
  const auto region = nlohmann::json::parse(in);
  CHECK(region["schema"] == "gsm.region/1");
  CHECK(region["outer"]["control_points"] == curve["control_points"]);
  REQUIRE(region["holes"].size() == c["holes"].get<std::size_t>());
  const double tolerance = c["fit_tolerance"].get<double>();
  CHECK(c["region_fit_error"].get<double>() <= tolerance);
  const auto loops = uv_loops(ply);
  const auto outer = curve_samples(curve, tolerance / 8);
  std::vector<std::vector<gsm::Vec2>> holes;
  for (const auto& hole : region["holes"]) holes.push_back(curve_samples(hole, tolerance / 8));
  std::set<std::size_t> matched;
  double worst = 0;
  for (std::size_t k = 0; k < holes.size(); ++k) {
    CAPTURE(k);
    CHECK(signed_area(holes[k]) < 0);
    CHECK(winding(holes[k][0], outer) == 1);
    for (std::size_t j = 0; j < holes.size(); ++j)
      if (j != k) CHECK(winding(holes[k][0], holes[j]) == 0);
    double best = INFINITY;
    std::size_t best_loop = 0;
    for (std::size_t l = 1; l < loops.size(); ++l) {
      const double d = hausdorff(holes[k], loops[l], tolerance / 8);
      if (d < best) best = d, best_loop = l;
    }
    CHECK(best <= tolerance * (1 + 1.0 / 16));
    CHECK(matched.insert(best_loop).second);
    worst = std::max(worst, best / tolerance);
  }
  return worst;
}

void run_mesh(const fs::path& file) {
  INFO("mesh " << file.string());
  REQUIRE_MESSAGE(fs::exists(GSM_CLI), "gsm binary missing at " GSM_CLI " (build target gsm first)");
  const fs::path dir = fs::temp_directory_path() / ("gsm_mesh_corpus_" + std::to_string(::getpid())) / file.filename();
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const std::string log = dir.string() + ".log", err = dir.string() + ".err";
  const std::string command = std::string(GSM_CLI) + " slices '" + file.string() + "' --auto --slices " +
                              std::to_string(slice_count) + " -o '" + dir.string() + "' > '" + log + "' 2> '" + err + "'";
  const int status = std::system(command.c_str());
  std::ifstream err_in(err);
  std::stringstream err_text;
  err_text << err_in.rdbuf();
  REQUIRE_MESSAGE(WIFEXITED(status), "gsm slices died: " << err_text.str());
  REQUIRE_MESSAGE(WEXITSTATUS(status) == 0, "gsm slices exit " << WEXITSTATUS(status) << ": " << err_text.str());
  std::ifstream manifest_in(dir / "manifest.json");
  const auto m = nlohmann::json::parse(manifest_in);

  const auto& h = m["harmonic"];
  CHECK(h["residual"].get<double>() < 1e-8);
  CHECK(h["min_free"].get<double>() >= 0);
  CHECK(h["max_free"].get<double>() <= 1);
  CHECK(h["outside_range"].get<long>() == 0);
  REQUIRE(h.contains("interior_extrema"));
  const auto& spacing = m["spacing"];
  // The uniform levels plus one just below and one just above each critical vertex where components or holes change.
  int critical_levels = 0;
  for (const auto& c : m["critical"]) {
    const std::string kind = c["kind"];
    critical_levels += kind != "genus";
    CHECK(c["value"].get<double>() > 0);
    CHECK(c["value"].get<double>() < 1);
  }
  CHECK(m["slices"].size() <= static_cast<std::size_t>(slice_count + 2 * critical_levels));
  CHECK(m["slices"].size() >= static_cast<std::size_t>(slice_count));
  // No level crosses only tets with a pinned corner (f exactly 0 or 1), recounted from the written tet mesh.
  {
    const auto tets = gsm::testing::read_tet_mesh_ply(dir / m["tet_mesh"]["file"].get<std::string>());
    int pinned_only = 0;
    for (const auto& s : m["slices"]) {
      const double level = s["value"].get<double>();
      bool free = false;
      for (const auto& t : tets.tets) {
        double lo = INFINITY, hi = -INFINITY;
        bool pinned = false;
        for (int v : t) lo = std::min(lo, tets.f[v]), hi = std::max(hi, tets.f[v]), pinned |= tets.f[v] == 0 || tets.f[v] == 1;
        if (lo < level && level <= hi && !pinned) {
          free = true;
          break;
        }
      }
      pinned_only += !free;
    }
    CHECK(pinned_only == 0);
    CHECK(m["spacing"]["pinned_levels"] == pinned_only);
  }
  // Links are symmetric: a component's next names components whose prev names it back.
  for (std::size_t i = 0; i + 1 < m["slices"].size(); ++i)
    for (const auto& c : m["slices"][i]["components"])
      for (const auto& id : c["next"]) {
        int found = 0;
        for (const auto& d : m["slices"][i + 1]["components"])
          if (d["id"] == id) {
            ++found;
            const auto& prev = d["prev"];
            CHECK(std::find(prev.begin(), prev.end(), c["id"]) != prev.end());
          }
        CHECK(found == 1);
      }

  int components = 0, notes = 0, fallbacks = 0, not_flattened = 0, curves = 0, regions = 0;
  double worst_fit = 0;  // largest Hausdorff distance curve <-> boundary found by the test's sampler, / tolerance
  double eps_max = 0;
  for (const auto& s : m["slices"]) {
    CAPTURE(s["index"].get<int>());
    const double eps = s["epsilon"].get<double>();
    CHECK(std::isfinite(eps));
    CHECK(eps > 0);
    eps_max = std::max(eps_max, eps);
    CHECK(!s["components"].empty());
    for (const auto& c : s["components"]) {
      ++components;
      CAPTURE(c["mesh"].get<std::string>());
      const Ply ply = read_ply(dir / c["mesh"].get<std::string>());
      REQUIRE(!ply.triangles.empty());
      const int loops = closed_boundary_loops(ply);
      CHECK(loops >= 1);  // closed, and every slice reaches the surface
      CHECK(loops == c["holes"].get<int>() + 1);
      const bool flattened = c["flattened"].get<bool>();
      CHECK(flattened == ply.has_uv);
      if (c["genus"].get<int>() == 0) CHECK_MESSAGE(flattened, "genus-0 component not flattened: " << c.value("note", ""));
      else ++not_flattened;
      if (flattened) {
        CHECK(c["flipped"].get<int>() == 0);
        std::size_t flipped = 0;
        for (const auto& t : ply.triangles) {
          const auto &a = ply.vertices[t[0]], &b = ply.vertices[t[1]], &q = ply.vertices[t[2]];
          flipped += !((b[3] - a[3]) * (q[4] - a[4]) - (b[4] - a[4]) * (q[3] - a[3]) > 0);
        }
        CHECK(flipped == 0);
        const std::string method = c["flatten_method"].get<std::string>();
        CHECK((method == "lscm" || method == "mean_value" || method == "tutte"));
        fallbacks += method != "lscm";
      }
      if (c["holes"].get<int>() == 0) CHECK_FALSE(c.contains("region"));
      if (c.contains("note")) {
        ++notes;
        CHECK(c["curve"].is_null());
        if (c["holes"].get<int>() > 0) CHECK(c["region"].is_null());
      } else {
        REQUIRE(!c["curve"].is_null());
        const double tolerance = c["fit_tolerance"].get<double>();
        CHECK(c["fit_error"].get<double>() <= tolerance);
        std::ifstream curve_in(dir / c["curve"].get<std::string>());
        REQUIRE(curve_in);
        const double measured = curve_to_boundary(nlohmann::json::parse(curve_in), ply, tolerance / 8);
        // The sampler sees the true distance to within h / 2 = tolerance / 16; so may the fitter.
        CHECK(measured <= tolerance * (1 + 1.0 / 16));
        worst_fit = std::max(worst_fit, measured / tolerance);
        ++curves;
        if (c["holes"].get<int>() > 0) {
          std::ifstream again(dir / c["curve"].get<std::string>());
          worst_fit = std::max(worst_fit, check_region(dir, c, nlohmann::json::parse(again), ply));
          ++regions;
        }
      }
    }
  }
  // --epsilon with E = a third of the largest eps_i of the uniform run (so at least two levels are needed): every
  // gap but the last at E, the last at most E.
  const double E = eps_max / 3;
  const fs::path edir = dir.string() + "_eps";
  fs::remove_all(edir);
  std::ostringstream eps_arg;
  eps_arg.precision(17);
  eps_arg << E;
  const std::string eps_command = std::string(GSM_CLI) + " slices '" + file.string() + "' --min " + std::to_string(m["constraints"]["min"][0]["vertex"].get<int>()) +
                                  " --max " + std::to_string(m["constraints"]["max"][0]["vertex"].get<int>()) + " --epsilon " + eps_arg.str() +
                                  " --fit-tol 0.05 -o '" + edir.string() + "' > '" + log + "' 2> '" + err + "'";
  const int eps_status = std::system(eps_command.c_str());
  REQUIRE_MESSAGE((WIFEXITED(eps_status) && WEXITSTATUS(eps_status) == 0), "gsm slices --epsilon failed");
  std::ifstream eps_in(edir / "manifest.json");
  const auto em = nlohmann::json::parse(eps_in);
  const auto& es = em["slices"];
  REQUIRE(!es.empty());
  if (es[0]["placed"] == "regular") CHECK(em["spacing"]["epsilon_first"].get<double>() == doctest::Approx(E).epsilon(0.02));
  for (std::size_t i = 0; i < es.size(); ++i) {
    CAPTURE(i);
    const double eps = es[i]["epsilon"].get<double>();
    // Gaps next to a level placed around a critical value are not bound by E (lines from it may run longer).
    if (i + 1 < es.size()) {
      CHECK(es[i]["value"].get<double>() < es[i + 1]["value"].get<double>());
      // The sweep makes these E; separate_level then moves each level by up to 2e-5 in f, which in the flat f of
      // kitten's body between its pin regions changes one gap's eps by 6%.
      if (es[i]["placed"] == "regular" && es[i + 1]["placed"] == "regular") {
        CHECK(eps <= E * 1.02);
        // Lines starting next to a saddle (where grad f vanishes) are arbitrarily long per unit of f, so the spacing's
        // reach and the written gap, seeded a hair apart, can disagree there: armadillo has a regular level 4e-6
        // above six saddles within 3e-9 of each other, gap 14.9 for E = 37.6.
        const double v = es[i]["value"].get<double>();
        const bool at_saddle = std::any_of(em["critical"].begin(), em["critical"].end(),
                                           [&](const nlohmann::json& c) { return std::abs(c["value"].get<double>() - v) < 1e-4; });
        if (!at_saddle) CHECK(eps >= E * 0.9);
      }
    } else if (es[i]["placed"] == "regular") {
      CHECK(eps <= E * 1.02);
    }
  }
  fs::remove_all(edir);

  MESSAGE(file.filename().string() << ": " << es.size() << " levels for --epsilon " << E << "; " << m["tet_mesh"]["tets"] << " tets; harmonic in [" << h["min_free"] << ", "
                                   << h["max_free"] << "], " << h["outside_range"] << " outside [0, 1], "
                                   << h["interior_extrema"] << " free vertices without a lower or higher neighbour; "
                                   << components << " components, " << fallbacks << " flattened by the convex fallback, "
                                   << not_flattened << " of genus > 0, " << notes << " with a note; " << curves
                                   << " curves, " << regions << " regions, worst Hausdorff / tolerance " << worst_fit << "; eps_i up to "
                                   << eps_max << ", " << spacing["stalled_lines"] << " stalled flow lines");
  fs::remove_all(dir);
  fs::remove(log);
  fs::remove(err);
}

// Case names (CMake lists them): "shared corpus present" reports whether ../shared/meshes is there; "bundled FILE"
// and "shared FILE" run fixtures/meshes/FILE and ../shared/meshes/FILE (those not bundled) through gsm slices.
void run_case(const std::string& name) {
  if (name == "shared corpus present") {
    if (!fs::is_directory(shared))
      MESSAGE(shared.string() << " is not present: only the bundled meshes of fixtures/meshes were run through gsm slices");
    else
      MESSAGE(shared.string() << " is present: its meshes are run too");
    CHECK(fs::is_directory(bundled));
    return;
  }
  const bool is_bundled = name.rfind("bundled ", 0) == 0;
  run_mesh((is_bundled ? bundled : shared) / name.substr(name.find(' ') + 1));
}

}  // namespace

#include "test_mesh_corpus.cases"
