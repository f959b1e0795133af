// Regions with holes from shapes (gsm fit -> gsm.region/1): which holes are kept, that every written curve stays
// within the fit tolerance of its contour, and that the curves are laid out as a region. Measured here by an
// independent evaluator, brute-force distances and crossings, and the .ctx files' own area attributes.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "oracle_tests/cli_run.hpp"
#include "robust/fit/region_fit.hpp"
#include "robust/fit/shape_fit.hpp"

namespace {

using gsm::Vec2;
using Poly = std::vector<Vec2>;
using namespace gsm::testing;
namespace fs = std::filesystem;

std::string region_fixture(const std::string& name) { return fixture("shapes/regions/" + name + ".ctx"); }

// The contours of a .ctx as the file states them: id -> (parent id or "", the file's own `area` attribute).
struct StatedContour {
  std::string parent;
  double area;
};
std::map<std::string, StatedContour> stated_contours(const std::string& path) {
  const std::string xml = slurp(path);
  const std::regex contour("<contour ([^>]*)>\\s*<shape area=\"([0-9.]+)\"");
  const std::regex id("\\bid=\"([^\"]*)\""), parent("\\bparent=\"([^\"]*)\"");
  std::map<std::string, StatedContour> out;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), contour); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1];
    std::smatch m;
    REQUIRE(std::regex_search(attributes, m, id));
    const std::string key = m[1];
    const std::string up = std::regex_search(attributes, m, parent) ? std::string(m[1]) : "";
    out[key] = {up, std::stod((*it)[2])};
  }
  return out;
}

// A uniform periodic cubic B-spline (knots 0, 1, ..., n), evaluated from the textbook blending functions.
Vec2 uniform_cubic_point(const Poly& control, double u) {
  const int n = static_cast<int>(control.size());
  const int k = static_cast<int>(std::floor(u));
  const double s = u - k, t = 1 - s;
  const double w[4] = {t * t * t / 6, (3 * s * s * s - 6 * s * s + 4) / 6, (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6,
                       s * s * s / 6};
  Vec2 p{0, 0};
  for (int a = 0; a < 4; ++a) {
    const Vec2& q = control[static_cast<std::size_t>(((k - 3 + a) % n + n) % n)];
    p[0] += w[a] * q[0];
    p[1] += w[a] * q[1];
  }
  return p;
}

Poly samples(const Poly& control, int per_span) {
  Poly out;
  const int n = static_cast<int>(control.size());
  for (int i = 0; i < n * per_span; ++i) out.push_back(uniform_cubic_point(control, double(i) / per_span));
  return out;
}

double signed_area(const Poly& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &q = p[i], &r = p[(i + 1) % p.size()];
    a += q[0] * r[1] - q[1] * r[0];
  }
  return a / 2;
}

double point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

// Distance from a point to a closed polygon's segments, brute force over the segments bucketed into square cells
// of side `reach`; a segment within `reach` of p lies in p's cell or a neighbour, so any answer <= reach is exact
// and INFINITY means farther than reach.
class NearSegments {
 public:
  NearSegments(const Poly& loop, double reach) : loop_(loop), reach_(reach) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
      for (long x = cell(std::min(a[0], b[0])); x <= cell(std::max(a[0], b[0])); ++x)
        for (long y = cell(std::min(a[1], b[1])); y <= cell(std::max(a[1], b[1])); ++y) cells_[{x, y}].push_back(i);
    }
  }
  double distance(const Vec2& p) const {
    double best = INFINITY;
    for (long x = cell(p[0]) - 1; x <= cell(p[0]) + 1; ++x)
      for (long y = cell(p[1]) - 1; y <= cell(p[1]) + 1; ++y) {
        const auto it = cells_.find({x, y});
        if (it == cells_.end()) continue;
        for (std::size_t i : it->second) best = std::min(best, point_segment(p, loop_[i], loop_[(i + 1) % loop_.size()]));
      }
    return best <= reach_ ? best : INFINITY;
  }

 private:
  long cell(double v) const { return static_cast<long>(std::floor(v / reach_)); }
  Poly loop_;
  double reach_;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells_;
};

// Points along a closed polygon at most `spacing` apart (its vertices included).
Poly along(const Poly& p, double spacing) {
  Poly out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / spacing)));
    for (int k = 0; k < pieces; ++k) out.push_back({a[0] + (b[0] - a[0]) * k / pieces, a[1] + (b[1] - a[1]) * k / pieces});
  }
  return out;
}

// Two-sided distance between a curve's dense samples (a polygon whose chords are far below `spacing`) and a
// contour, from points every `spacing` along both; INFINITY when some point is farther than `reach`.
double dense_hausdorff(const Poly& curve, const Poly& contour, double spacing, double reach) {
  double worst = 0;
  const NearSegments to_contour(contour, reach), to_curve(curve, reach);
  for (const Vec2& p : along(curve, spacing)) worst = std::max(worst, to_contour.distance(p));
  for (const Vec2& p : along(contour, spacing)) worst = std::max(worst, to_curve.distance(p));
  return worst;
}

// Closed segments meet (touching counts).
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const double v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    return (v > 0) - (v < 0);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment pq, given collinear
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) || (o4 == 0 && on(c, d, b));
}

// Number of meeting pairs of edges: between two loops, or (same loop) between non-adjacent edges.
int meetings(const Poly& p, const Poly& q, bool same) {
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = same ? i + 1 : 0; j < q.size(); ++j) {
      if (same && (j == i + 1 || (i == 0 && j == q.size() - 1))) continue;
      count += segments_meet(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]);
    }
  return count;
}

int winding(const Vec2& p, const Poly& loop) {
  double turn = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
    turn += std::atan2((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]),
                       (a[0] - p[0]) * (b[0] - p[0]) + (a[1] - p[1]) * (b[1] - p[1]));
  }
  return static_cast<int>(std::lround(turn / (2 * M_PI)));
}

struct WrittenCurve {
  Poly control;
  double fit_error;
};

WrittenCurve read_curve(const nlohmann::json& j) {
  REQUIRE(j.at("degree") == 3);
  WrittenCurve c{j.at("control_points").get<Poly>(), j.at("fit_error").get<double>()};
  const auto knots = j.at("knots").get<std::vector<double>>();
  REQUIRE(knots.size() == c.control.size() + 1);
  for (std::size_t i = 0; i < knots.size(); ++i) REQUIRE(knots[i] == double(i));
  return c;
}

// Fits a fixture shape, writes it, reads the file back, and holds every curve to the claims of gsm fit.
void check_written_region(const std::string& name) {
  INFO("shape " << name);
  const gsm::ShapeFit fit = gsm::fit_shape(region_fixture(name));
  REQUIRE(fit.fit.outer.converged);
  REQUIRE(fit.fit.problem.empty());
  REQUIRE_FALSE(fit.fit.holes.empty());
  const fs::path file = fresh_scratch("fit-region", name) / "region.json";
  gsm::fit::write_region_json(file.string(), fit.fit);
  const auto doc = nlohmann::json::parse(slurp(file));
  REQUIRE(doc.at("schema") == "gsm.region/1");
  std::vector<WrittenCurve> curves{read_curve(doc.at("outer"))};
  for (const auto& hole : doc.at("holes")) curves.push_back(read_curve(hole));
  REQUIRE(curves.size() == fit.hole_names.size() + 1);

  // The contours the curves were fitted to: the outer one and each kept hole, smoothed as the fit smoothed them.
  std::vector<Poly> contours{fit.shape.polygon};
  for (const auto& hole_name : fit.hole_names)
    for (const auto& hole : fit.shape.holes)
      if (hole.name == hole_name) contours.push_back(hole.polygon);
  REQUIRE(contours.size() == curves.size());
  const double tolerance = fit.fit.outer.tolerance;
  // The fit measures its error on points tolerance / 4 apart, so it may miss up to tolerance / 8 between them.
  const double resolution = tolerance / 8;
  std::vector<Poly> dense;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    INFO("curve " << k << " (0 = outer)");
    dense.push_back(samples(curves[k].control, 64));
    const double error =
        dense_hausdorff(dense.back(), gsm::smooth_closed_polygon(contours[k], fit.sigma), tolerance / 100, 3 * tolerance);
    MESSAGE(name << " curve " << k << ": dense error " << error << ", written fit_error " << curves[k].fit_error);
    CHECK(error <= tolerance + resolution);
    CHECK(std::abs(error - curves[k].fit_error) <= resolution);
    CHECK((k == 0 ? signed_area(dense.back()) > 0 : signed_area(dense.back()) < 0));
  }
  // Layout, on 16 samples per span: nothing meets, every hole is inside the outer curve and outside the others.
  std::vector<Poly> coarse;
  for (const auto& c : curves) coarse.push_back(samples(c.control, 16));
  for (std::size_t a = 0; a < coarse.size(); ++a) {
    CHECK(meetings(coarse[a], coarse[a], true) == 0);
    for (std::size_t b = a + 1; b < coarse.size(); ++b) CHECK(meetings(coarse[a], coarse[b], false) == 0);
    if (a == 0) continue;
    CHECK(winding(coarse[a][0], coarse[0]) == 1);
    for (std::size_t b = 1; b < coarse.size(); ++b)
      if (b != a) CHECK(winding(coarse[a][0], coarse[b]) == 0);
  }
}

Poly square(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string polygon_json(const Poly& outer, const std::vector<Poly>& holes) {
  nlohmann::json j{{"schema", "gsm.polygon/1"}, {"points", outer}};
  if (!holes.empty()) j["holes"] = holes;
  return j.dump();
}

void failed_cleanly(const CliRun& r, const std::string& what) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(what) != std::string::npos);
}

}  // namespace

TEST_CASE("kept holes are the outer contour's children enclosing at least --min-hole-area, as the file states them") {
  for (const std::string name : {"cup-7", "deer-1", "butterfly-3", "horseshoe-11"})
    for (const double threshold : {-1.0, 600.0, 30.0}) {
      INFO(name << " at threshold " << threshold);
      const auto stated = stated_contours(region_fixture(name));
      const double used = threshold < 0 ? 200 : threshold;
      std::vector<std::string> kept;
      std::set<std::string> holes;
      int dropped = 0, islands = 0;
      for (const auto& [id, contour] : stated)
        if (contour.parent == "1") holes.insert(id);
      for (const auto& [id, contour] : stated) {
        if (contour.parent == "1" && contour.area >= used) kept.push_back("contour " + id);
        dropped += contour.parent == "1" && contour.area < used;
        islands += holes.count(contour.parent) > 0;
      }
      gsm::ShapeFitOptions options;
      options.min_hole_area = threshold;
      const gsm::ShapeFit fit = gsm::fit_shape(region_fixture(name), options);
      auto names = fit.hole_names;
      std::sort(names.begin(), names.end());
      std::sort(kept.begin(), kept.end());
      CHECK(names == kept);
      CHECK(fit.holes_dropped == dropped);
      CHECK(fit.shape.islands == islands);
      CHECK(fit.min_hole_area == used);
      CHECK(fit.fit.holes.size() == kept.size());
      CHECK(fit.fit.problem.empty());
    }
}

TEST_CASE("the default keeps the real holes of cup-7, deer-1 and butterfly-3 and drops their specks") {
  CHECK(gsm::fit_shape(region_fixture("cup-7")).hole_names == std::vector<std::string>{"contour 2"});
  CHECK(gsm::fit_shape(region_fixture("deer-1")).hole_names == std::vector<std::string>{"contour 77", "contour 94"});
  CHECK(gsm::fit_shape(region_fixture("butterfly-3")).hole_names == std::vector<std::string>{"contour 15", "contour 31"});
}

TEST_CASE("every written curve of a fitted shape stays within the fit tolerance of its contour, laid out as a region") {
  for (const std::string name : {"cup-7", "deer-1", "butterfly-3", "horseshoe-11"}) check_written_region(name);
}

TEST_CASE("region_layout_problem names the loops that cross, lie outside or lie inside another") {
  using gsm::fit::region_layout_problem;
  const std::vector<std::string> names{"outer", "h0", "h1"};
  const Poly outer = square(0, 0, 10, 10);
  CHECK(region_layout_problem({outer, square(1, 1, 4, 9), square(5, 1, 9, 9)}, names) == "");
  CHECK(region_layout_problem({outer, square(1, 1, 6, 9), square(5, 2, 9, 8)}, names) == "h0 and h1 cross");
  CHECK(region_layout_problem({outer, square(-1, 1, 4, 9), square(5, 1, 9, 9)}, names) == "outer and h0 cross");
  CHECK(region_layout_problem({outer, square(1, 1, 4, 9), square(11, 1, 19, 9)}, names) == "h1 lies outside outer");
  CHECK(region_layout_problem({outer, square(1, 1, 8, 9), square(2, 2, 3, 3)}, names) == "h1 lies inside h0");
  CHECK(region_layout_problem({outer, {{1, 1}, {4, 4}, {4, 1}, {1, 4}}, square(5, 1, 9, 9)}, names) == "h0 crosses itself");
}

TEST_CASE("gsm fit writes gsm.region/1 for a polygon with holes and gsm.curve/1 without") {
  const fs::path dir = fresh_scratch("fit-region", "cli");
  write(dir / "plate.json", polygon_json(square(0, 0, 10, 10), {square(1, 1, 4, 9), square(6, 1, 9, 5)}));
  write(dir / "plain.json", polygon_json(square(0, 0, 10, 10), {}));
  const CliRun region = run_cli("fit " + (dir / "plate.json").string() + " -o " + (dir / "plate.out.json").string());
  INFO(region.err);
  REQUIRE(region.exit_code == 0);
  CHECK(region.err.find("2 holes (holes[0], holes[1])") != std::string::npos);
  const auto doc = nlohmann::json::parse(slurp(dir / "plate.out.json"));
  CHECK(doc.at("schema") == "gsm.region/1");
  REQUIRE(doc.at("holes").size() == 2);
  CHECK(signed_area(samples(doc["outer"]["control_points"].get<Poly>(), 16)) > 0);
  for (const auto& hole : doc["holes"]) CHECK(signed_area(samples(hole["control_points"].get<Poly>(), 16)) < 0);
  REQUIRE(run_cli("fit " + (dir / "plain.json").string() + " -o " + (dir / "plain.out.json").string()).exit_code == 0);
  const auto plain = nlohmann::json::parse(slurp(dir / "plain.out.json"));
  CHECK(plain.at("schema") == "gsm.curve/1");
  CHECK_FALSE(plain.contains("holes"));

  // --min-hole-area drops the smaller hole (area 12 against 24) and says so; dropping every hole leaves a plain curve.
  const CliRun dropped = run_cli("fit " + (dir / "plate.json").string() + " -o " + (dir / "one.json").string() +
                                 " --min-hole-area 20");
  REQUIRE(dropped.exit_code == 0);
  CHECK(dropped.err.find("dropped 1 of 2 holes enclosing less than 20 (--min-hole-area)") != std::string::npos);
  CHECK(nlohmann::json::parse(slurp(dir / "one.json")).at("holes").size() == 1);
  REQUIRE(run_cli("fit " + (dir / "plate.json").string() + " -o " + (dir / "none.json").string() +
                  " --min-hole-area 1000")
              .exit_code == 0);
  CHECK(nlohmann::json::parse(slurp(dir / "none.json")).at("schema") == "gsm.curve/1");
}

TEST_CASE("gsm fit on .ctx shapes reports the holes kept, dropped and the islands") {
  const fs::path dir = fresh_scratch("fit-region", "ctx");
  const CliRun deer = run_cli("fit " + region_fixture("deer-1") + " -o " + (dir / "deer.json").string());
  REQUIRE(deer.exit_code == 0);
  CHECK(deer.err.find("2 holes (contour 77, contour 94)") != std::string::npos);
  CHECK(deer.err.find("dropped 95 of 97 holes enclosing less than 200 (--min-hole-area)") != std::string::npos);
  const CliRun horseshoe = run_cli("fit " + region_fixture("horseshoe-11") + " -o " + (dir / "horseshoe.json").string());
  REQUIRE(horseshoe.exit_code == 0);
  CHECK(horseshoe.err.find("dropped 6 islands inside holes") != std::string::npos);
  // A region that cannot be written: exit 4, one error line, no partial file left.
  fs::create_directories(dir / "taken" / "inside");
  const CliRun taken = run_cli("fit " + region_fixture("cup-7") + " -o " + (dir / "taken").string());
  CHECK(taken.exit_code == 4);
  CHECK(taken.err.rfind("error: ", 0) == 0);
  CHECK(std::count(taken.err.begin(), taken.err.end(), '\n') == 1);
  CHECK(taken.err.find("cannot write") != std::string::npos);
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    CHECK(entry.path().filename().string().find(".gsm-partial") == std::string::npos);
}

TEST_CASE("bad holes in gsm.polygon/1 and fits that break the layout are refused, naming the hole") {
  const fs::path dir = fresh_scratch("fit-region", "bad");
  const Poly outer = square(0, 0, 10, 10);
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":{}})", "holes: not an array"},
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":[3]})", "holes[0]: not an array"},
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":[[[1,1],[2,1],[2,2]],[[3,3],[4,3],[4,"x"]]]})",
       "holes[1][2]: not numeric"},
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":[[[1,1],[2,2]]]})",
       "holes[0]: fewer than 3 points"},
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":[[[1,1],[2,2],[3,3]]]})",
       "holes[0]: the outline encloses zero area"},
      {R"({"schema":"gsm.polygon/1","points":[[0,0],[10,0],[10,10],[0,10]],"holes":[[[1,1],[2,1],[2]]]})",
       "holes[0][2]: not a pair [x, y]"},
      {polygon_json(outer, {square(1, 1, 6, 9), square(5, 2, 9, 8)}), "holes[0] and holes[1] cross"},
      {polygon_json(outer, {square(11, 1, 14, 9)}), "holes[0] lies outside points"},
      {polygon_json(outer, {square(1, 1, 8, 9), square(2, 2, 3, 3)}), "holes[1] lies inside holes[0]"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    INFO(cases[k].first);
    write(dir / ("bad" + std::to_string(k) + ".json"), cases[k].first);
    const fs::path out = dir / ("out" + std::to_string(k) + ".json");
    failed_cleanly(run_cli("fit " + (dir / ("bad" + std::to_string(k) + ".json")).string() + " -o " + out.string()),
                   cases[k].second);
    CHECK_FALSE(fs::exists(out));
  }
  // Holes 0.02 from the outer boundary and 0.2 from each other: disjoint as polygons, but curves allowed to stray
  // 0.5 from them cross, which must fail rather than write a region that is none.
  write(dir / "tight.json", polygon_json(outer, {square(0.02, 1, 4.9, 9), square(5.1, 1, 9.98, 9)}));
  failed_cleanly(run_cli("fit " + (dir / "tight.json").string() + " -o " + (dir / "tight.out.json").string() +
                         " --tolerance 0.5"),
                 "cross");
  CHECK_FALSE(fs::exists(dir / "tight.out.json"));
}

TEST_CASE("scaling a polygon region by a power of two scales its fitted curves exactly") {
  const Poly outer{{0, 0}, {12, 0}, {12, 3}, {7, 5}, {12, 7}, {12, 10}, {0, 10}};
  const std::vector<Poly> holes{square(1, 1, 4, 9), square(5, 1, 9, 2.5)};
  auto scaled = [](Poly p, double s) {
    for (auto& q : p) q = {q[0] * s, q[1] * s};
    return p;
  };
  std::vector<Poly> loops{outer}, big{scaled(outer, 8)};
  for (const auto& h : holes) loops.push_back(h), big.push_back(scaled(h, 8));
  const std::vector<std::string> names{"points", "holes[0]", "holes[1]"};
  const auto a = gsm::fit::fit_region(loops, names, {});
  const auto b = gsm::fit::fit_region(big, names, {});
  REQUIRE(a.problem.empty());
  REQUIRE(b.problem.empty());
  REQUIRE(a.holes.size() == b.holes.size());
  for (std::size_t k = 0; k <= a.holes.size(); ++k) {
    const auto& ca = k == 0 ? a.outer.curve : a.holes[k - 1].curve;
    const auto& cb = k == 0 ? b.outer.curve : b.holes[k - 1].curve;
    CHECK(cb.control_points == scaled(ca.control_points, 8));
  }
}
