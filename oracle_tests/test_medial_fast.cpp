// Fast (double) medial transition points: outside oracle examples, an ellipse, metamorphic invariances and the
// tree property on random curves; the seeding's sample-tree queries against scans of all samples. Inputs are
// literals (no dependency on ../shared).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "reference/input/curve_input.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/medial/medial_seeding.hpp"

using namespace gsm;

namespace {

using Pts = std::vector<Vec2>;

BSplineCurve<double> make_curve(int degree, const Pts& pts, std::vector<double> knots = {}) {
  BSplineCurve<double> c;
  c.degree = degree;
  c.control_points = pts;
  if (knots.empty())
    for (std::size_t i = 0; i <= pts.size(); ++i) knots.push_back(static_cast<double>(i));
  c.knots = knots;
  return c;
}

struct Expected {
  PointType type;
  Vec2 center;
  double radius;
  std::vector<double> feet;
};

std::string describe(const MedialResult& r) {
  std::string s;
  char buf[256];
  for (const auto& p : r.points) {
    std::snprintf(buf, sizeof buf, "%s %s c=(%.15g, %.15g) r=%.15g %s feet:", p.id.c_str(), to_string(p.type),
                  p.center[0], p.center[1], p.radius, to_string(p.status));
    s += buf;
    for (const auto& f : p.feet) {
      std::snprintf(buf, sizeof buf, " %.12g", f.u);
      s += buf;
    }
    s += "\n";
  }
  return s;
}

int count(const MedialResult& r, PointType t) {
  int n = 0;
  for (const auto& p : r.points) n += p.type == t;
  return n;
}

double cyclic(double a, double b, double period) {
  double d = std::fmod(std::fabs(a - b), period);
  return std::min(d, period - d);
}

// Every expected point has one fast point of the same type within tol * diagonal; nothing extra.
void check_against(const MedialResult& r, const std::vector<Expected>& expected, double period, double tol = 1e-9) {
  INFO(describe(r));
  CHECK(r.points.size() == expected.size());
  for (const auto& e : expected) {
    int matches = 0;
    for (const auto& p : r.points) {
      if (p.type != e.type) continue;
      if (std::hypot(p.center[0] - e.center[0], p.center[1] - e.center[1]) > tol * r.diagonal) continue;
      if (std::fabs(p.radius - e.radius) > tol * r.diagonal) continue;
      ++matches;
      CHECK(p.status == Status::converged);
      REQUIRE(p.feet.size() == e.feet.size());
      std::vector<double> fu;
      for (const auto& f : p.feet) fu.push_back(f.u);
      for (double u : e.feet) {
        double best = 1e300;
        for (double v : fu) best = std::min(best, cyclic(u, v, period));
        CHECK(best < 1e-7);
      }
    }
    CHECK_MESSAGE(matches == 1, "expected point at (" << e.center[0] << ", " << e.center[1] << ") r=" << e.radius);
  }
}

// Same points (type, center, radius) up to the similarity `map` of centers and scale of radii.
template <class Map>
void check_same(const MedialResult& a, const MedialResult& b, Map map, double scale, double tol = 1e-9) {
  INFO("original:\n" << describe(a) << "transformed:\n" << describe(b));
  REQUIRE(a.points.size() == b.points.size());
  for (const auto& p : a.points) {
    const auto c = map(p.center);
    int matches = 0;
    for (const auto& q : b.points)
      if (q.type == p.type && std::hypot(q.center[0] - c[0], q.center[1] - c[1]) <= tol * b.diagonal &&
          std::fabs(q.radius - scale * p.radius) <= tol * b.diagonal && q.status == p.status &&
          q.role == p.role && q.kind == p.kind)
        ++matches;
    CHECK(matches == 1);
  }
}

void check_tree(const MedialResult& r) {
  INFO(describe(r));
  CHECK(count(r, PointType::end) - count(r, PointType::junction) == 2);
}

BSplineCurve<double> transformed(const BSplineCurve<double>& c, double angle, double scale, double tx, double ty) {
  BSplineCurve<double> t = c;
  const double cs = std::cos(angle), sn = std::sin(angle);
  for (auto& p : t.control_points) {
    const double x = p[0], y = p[1];
    p = {scale * (cs * x - sn * y) + tx, scale * (sn * x + cs * y) + ty};
  }
  return t;
}

// Start the parametrization `s` spans later: control points and knots shifted cyclically.
BSplineCurve<double> shifted_curve(const BSplineCurve<double>& c, long s) {
  const long n = static_cast<long>(c.span_count());
  BSplineCurve<double> r;
  r.degree = c.degree;
  for (long k = 0; k <= n; ++k) r.knots.push_back(c.knot(k + s));
  for (long m = 0; m < n; ++m) r.control_points.push_back(c.control(m + s));
  return r;
}

BSplineCurve<double> random_star(std::mt19937& rng, int degree, int n) {
  std::uniform_real_distribution<double> rad(0.55, 1.0), gap(0.5, 1.5), jitter(-0.3, 0.3);
  Pts pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + jitter(rng)) / n, r = rad(rng);
    pts.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<double> knots{0.0};
  for (int i = 0; i < n; ++i) knots.push_back(knots.back() + gap(rng));
  return make_curve(degree, pts, knots);
}

const Pts kEllipse{{4, 0}, {2.8, 1.6}, {0, 2}, {-2.8, 1.6}, {-4, 0}, {-2.8, -1.6}, {0, -2}, {2.8, -1.6}};
const Pts kStar{{2.389, 0.0},     {1.965, 0.946},   {1.734, 2.174},   {0.464, 2.035},  {-0.588, 2.577},
                {-1.521, 1.907},  {-1.865, 0.898},  {-2.609, 0.0},    {-1.842, -0.887}, {-1.571, -1.971},
                {-0.464, -2.032}, {0.469, -2.056},  {1.565, -1.962},  {2.696, -1.298}};
const Pts kDumbbell{{4, 0},   {3.5, 2},   {1.5, 2},   {0, 0.6},  {-1.5, 2},  {-3.5, 2},
                    {-4, 0},  {-3.5, -2}, {-1.5, -2}, {0, -0.6}, {1.5, -2},  {3.5, -2}};

}  // namespace

TEST_CASE("oracle example: ellipse") {
  const auto r = solve_fast(make_curve(3, kEllipse));
  CHECK(r.mode == "fast");
  CHECK(!r.reversed);
  CHECK(r.diagonal == doctest::Approx(std::hypot(8.0, 4.0)).epsilon(1e-14));  // control polygon's box
  check_against(r,
                {{PointType::end, {-2.533333333333333, 0}, 1.0666666666666667, {6.0}},
                 {PointType::end, {2.533333333333333, 0}, 1.0666666666666667, {2.0}},
                 {PointType::distance_critical, {0, 0}, 1.8666666666666667, {0.0, 4.0}}},
                8);
  for (const auto& p : r.points) {
    if (p.type == PointType::end) CHECK(p.kind == EndKind::knot);
    if (p.type == PointType::distance_critical) CHECK(p.role == Role::sink);
  }
}

TEST_CASE("oracle example: star") {
  const auto r = solve_fast(make_curve(3, kStar));
  CHECK(r.diagonal == doctest::Approx(std::hypot(2.696 + 2.609, 2.577 + 2.056)).epsilon(1e-14));
  check_against(r,
                {{PointType::end, {1.2667249117645272, 1.5407885759643911}, 0.500830470378068, {4.0}},
                 {PointType::end, {-0.515870603632911, 1.5640024599843372}, 0.8126819107869246, {6.0}},
                 {PointType::end, {-1.8299570207054627, 0.00862651084431801}, 0.5272534097141846, {9.0}},
                 {PointType::end, {-1.0434664822704445, -1.3333036208751141}, 0.6074305226383221, {11.0}},
                 {PointType::end, {1.7920565794159016, -0.9133506395372254}, 0.7204824420017557, {1.0}},
                 {PointType::junction, {0.07016247953852205, 0.0753276742800101}, 2.1167785944268047,
                  {2.789097266633224, 5.028843713165052, 12.54705824035611}},
                 {PointType::junction, {-0.10359143794948077, 0.0033342953586062533}, 2.0415708371374617,
                  {7.9367727322789605, 10.015393468241012, 12.337546426348919}},
                 {PointType::junction, {0.026424076901728846, 0.079855992279474}, 2.1207540476219755,
                  {5.047669285336786, 7.8590231558145, 12.492545375287365}}},
                14);
  for (const auto& p : r.points)
    if (p.type == PointType::end) CHECK(p.kind == EndKind::knot);
  check_tree(r);
}

TEST_CASE("oracle example: dumbbell") {
  const auto r = solve_fast(make_curve(3, kDumbbell));
  CHECK(r.diagonal == doctest::Approx(std::hypot(8.0, 4.0)).epsilon(1e-14));
  check_against(r,
                {{PointType::end, {2.609375, 0.8658854166666666}, 1.0255003661513546, {3.0}},
                 {PointType::end, {-2.609375, 0.8658854166666666}, 1.0255003661513546, {7.0}},
                 {PointType::end, {-2.609375, -0.8658854166666666}, 1.0255003661513546, {9.0}},
                 {PointType::end, {2.609375, -0.8658854166666666}, 1.0255003661513546, {1.0}},
                 {PointType::junction, {2.042240361410937, 0}, 1.7910929719223965, {2.0, 4.244333102160286, 11.755666897839715}},
                 {PointType::junction, {-2.042240361410937, 0}, 1.7910929719223965, {5.755666897839714, 8.0, 10.244333102160287}},
                 {PointType::distance_critical, {0, 0}, 1.0666666666666667, {5.0, 11.0}}},
                12);
  for (const auto& p : r.points)
    if (p.type == PointType::distance_critical) CHECK(p.role == Role::source);
  check_tree(r);
}

TEST_CASE("a result that breaks #end - #junction = 2 says it is incomplete") {
  // An ellipse 1e-8 of its size thin: its tips' osculating radii (~1e-16 of its size) are below the fast path's
  // sampling, and it finds no point at all. The complete ellipse result carries no such note.
  const char* thin = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": [[4, 0], [2.8, 1.6e-8], [0, 2e-8],
      [-2.8, 1.6e-8], [-4, 0], [-2.8, -1.6e-8], [0, -2e-8], [2.8, -1.6e-8]]})";
  const MedialResult broken = solve_fast(load_curve(parse_json_text(thin, "thin"), "thin").fast_view());
  REQUIRE(broken.notes.size() == 1);
  CHECK(broken.notes[0].rfind("incomplete: ", 0) == 0);
  const char* ellipse = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": [[4, 0], [2.8, 1.6], [0, 2],
      [-2.8, 1.6], [-4, 0], [-2.8, -1.6], [0, -2], [2.8, -1.6]]})";
  CHECK(solve_fast(load_curve(parse_json_text(ellipse, "ellipse"), "ellipse").fast_view()).notes.empty());
}

TEST_CASE("ellipse-like curve: two smooth-or-knot ends and one sink") {
  // Eight control points on an ellipse with semi-axes 5 and 2, uniform knots, degrees 3..5.
  Pts pts;
  for (int i = 0; i < 8; ++i) pts.push_back({5 * std::cos(M_PI * i / 4), 2 * std::sin(M_PI * i / 4)});
  for (int degree : {3, 4, 5}) {
    CAPTURE(degree);
    const auto r = solve_fast(make_curve(degree, pts));
    INFO(describe(r));
    CHECK(count(r, PointType::end) == 2);
    CHECK(count(r, PointType::junction) == 0);
    REQUIRE(count(r, PointType::distance_critical) == 1);
    for (const auto& p : r.points) {
      CHECK(p.status == Status::converged);
      if (p.type == PointType::distance_critical) {
        CHECK(p.role == Role::sink);
        CHECK(std::hypot(p.center[0], p.center[1]) < 1e-12 * r.diagonal);
      }
      if (p.type == PointType::end) {
        CHECK(std::fabs(p.center[1]) < 1e-12 * r.diagonal);
        CHECK(p.kind == (degree == 3 ? EndKind::knot : EndKind::smooth));
      }
    }
  }
}

TEST_CASE("metamorphic: rotation, translation, scaling, reversal, shifted start") {
  std::vector<std::pair<std::string, BSplineCurve<double>>> curves{
      {"star", make_curve(3, kStar)}, {"dumbbell", make_curve(3, kDumbbell)}, {"ellipse", make_curve(3, kEllipse)}};
  std::mt19937 rng(7);
  for (int degree = 2; degree <= 5; ++degree) curves.push_back({std::string("random p") += std::to_string(degree), random_star(rng, degree, 11)});
  for (const auto& [name, c] : curves) {
    CAPTURE(name);
    const auto base = solve_fast(c);
    REQUIRE(!base.reversed);
    SUBCASE("rotation and translation") {
      const double angle = 0.7312, cs = std::cos(angle), sn = std::sin(angle);
      const auto t = solve_fast(transformed(c, angle, 1.0, 3.25, -1.5));
      check_same(base, t, [&](Vec2 p) {
        return Vec2{cs * p[0] - sn * p[1] + 3.25, sn * p[0] + cs * p[1] - 1.5};
      }, 1.0);
    }
    SUBCASE("scaling by powers of two") {
      for (double s : {0.125, 4.0}) {
        const auto t = solve_fast(transformed(c, 0, s, 0, 0));
        check_same(base, t, [&](Vec2 p) { return Vec2{s * p[0], s * p[1]}; }, s);
        // Exact scaling by 2^k: identical feet.
        REQUIRE(t.points.size() == base.points.size());
        for (std::size_t i = 0; i < t.points.size(); ++i)
          for (std::size_t k = 0; k < t.points[i].feet.size() && k < base.points[i].feet.size(); ++k)
            CHECK(std::fabs(t.points[i].feet[k].u - base.points[i].feet[k].u) < 1e-9);
      }
    }
    SUBCASE("reversed orientation") {
      const auto rc = reversed_curve(c);
      const auto t = solve_fast(rc);
      CHECK(t.reversed);
      check_same(base, t, [](Vec2 p) { return p; }, 1.0);
      // Feet map by u -> t0 + tn - u.
      const double a = c.knots.front() + c.knots.back(), period = c.period();
      for (const auto& p : base.points)
        for (const auto& q : t.points)
          if (q.type == p.type && std::hypot(q.center[0] - p.center[0], q.center[1] - p.center[1]) < 1e-9 * t.diagonal)
            for (const auto& f : p.feet) {
              double best = 1e300;
              for (const auto& g : q.feet) best = std::min(best, cyclic(a - f.u, g.u, period));
              CHECK(best < 1e-7);
            }
    }
    SUBCASE("shifted start of the parametrization") {
      for (long s : {1L, 3L}) {
        const auto t = solve_fast(shifted_curve(c, s));
        check_same(base, t, [](Vec2 p) { return p; }, 1.0);
      }
    }
  }
}

TEST_CASE("tree property on random star-shaped curves, degrees 2..5, non-uniform knots") {
  std::mt19937 rng(20240601);
  for (int degree = 2; degree <= 5; ++degree)
    for (int trial = 0; trial < 12; ++trial) {
      const int n = 6 + static_cast<int>(rng() % 20);
      const auto c = random_star(rng, degree, n);
      CAPTURE(degree);
      CAPTURE(trial);
      CAPTURE(n);
      const auto r = solve_fast(c);
      CHECK(count(r, PointType::end) >= 2);
      check_tree(r);
      for (const auto& p : r.points) {
        CHECK(p.radius > 0);
        if (degree > 2) CHECK_MESSAGE(p.status == Status::converged, p.reason);
      }
    }
}

TEST_CASE("LoadedCurve overload: clockwise input, feet in the input's parametrization") {
  // The dumbbell traversed clockwise, with non-uniform knots starting at 2.
  const std::vector<double> knots{2, 3, 4.5, 5, 6, 7.25, 8, 9, 10, 11.5, 12, 13, 14};
  const auto ccw = make_curve(3, kDumbbell, knots);
  const auto cw = reversed_curve(ccw);
  const LoadedCurve loaded = load_curve(exact_copy(cw), "cw-dumbbell");
  REQUIRE(loaded.reversed);
  const auto r = solve_fast(loaded.fast_view());
  CHECK(r.reversed);
  CHECK(r.diagonal == loaded.diagonal);
  const auto base = solve_fast(ccw);
  check_same(base, r, [](Vec2 p) { return p; }, 1.0);
  // Each foot's u evaluates (on the clockwise input) to the foot's point.
  const auto direct = solve_fast(cw);  // reversed internally: same parametrization as the loaded input
  REQUIRE(direct.points.size() == r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    REQUIRE(r.points[i].feet.size() == direct.points[i].feet.size());
    for (std::size_t k = 0; k < r.points[i].feet.size(); ++k) {
      CHECK(std::fabs(r.points[i].feet[k].u - direct.points[i].feet[k].u) < 1e-9);
      CHECK(r.points[i].feet[k].u >= 2.0);
      CHECK(r.points[i].feet[k].u < 14.0);
    }
  }
}

TEST_CASE("sampling density does not change the result") {
  std::mt19937 rng(99);
  FastOptions dense;
  dense.samples_per_span = 64;
  dense.junction_bisections = 16;
  for (int trial = 0; trial < 16; ++trial) {
    const int degree = 2 + trial % 4;
    const auto c = random_star(rng, degree, 8 + trial * 2);
    CAPTURE(trial);
    check_same(solve_fast(c), solve_fast(c, dense), [](Vec2 p) { return p; }, 1.0);
  }
}

namespace {

// Samples of the closed curve t -> (a cos t + w cos(k t), b sin t + w sin(m t)) at n parameters, CCW, with the
// tangent, inward normal and curvature of the analytic curve (the queries need no spline).
std::vector<MedialSample> analytic_samples(int n, double a, double b, double w, int k, int m, double jitter,
                                           std::mt19937& rng) {
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  std::vector<MedialSample> out;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double x = a * std::cos(t) + w * std::cos(k * t) + noise(rng);
    const double y = b * std::sin(t) + w * std::sin(m * t) + noise(rng);
    const double dx = -a * std::sin(t) - w * k * std::sin(k * t), dy = b * std::cos(t) + w * m * std::cos(m * t);
    const double ddx = -a * std::cos(t) - w * k * k * std::cos(k * t);
    const double ddy = -b * std::sin(t) - w * m * m * std::sin(m * t);
    const double speed = std::hypot(dx, dy);
    out.push_back({t, {x, y}, {dx / speed, dy / speed}, {-dy / speed, dx / speed},
                   (dx * ddy - dy * ddx) / (speed * speed * speed), 0});
  }
  return out;
}

// The seeding's definition, scanned over all samples: rho(f, q) = |q - f|^2 / (2 <q - f, n>) when positive, the
// osculating radius for f's own sample and for samples within sqrt(tiny2) of f, "no disk" (1e300) otherwise; the
// partner is the first sample of least rho.
double scanned_rho(const DiskFoot& f, const MedialSample& q, long index, double tiny2) {
  const double osculating = f.kappa > 0 ? 1.0 / f.kappa : 1e300;
  if (index == f.self) return osculating;
  const double dx = q.c[0] - f.c[0], dy = q.c[1] - f.c[1];
  if (dx * dx + dy * dy < tiny2) return osculating;
  const double den = 2 * (dx * f.n[0] + dy * f.n[1]);
  return den > 0 ? (dx * dx + dy * dy) / den : 1e300;
}
std::size_t scanned_partner(const std::vector<MedialSample>& s, const DiskFoot& f, double tiny2) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < s.size(); ++j)
    if (scanned_rho(f, s[j], static_cast<long>(j), tiny2) < scanned_rho(f, s[best], static_cast<long>(best), tiny2))
      best = j;
  return best;
}

void check_queries_against_scans(const std::vector<MedialSample>& samples, double tiny2, std::mt19937& rng,
                                 const std::vector<double>& periods = {2 * M_PI}) {
  const MedialSamples tree(samples, periods, tiny2);
  const std::size_t n = samples.size();
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  // Feet on samples (with hints near and far from the answer) and between them.
  for (std::size_t i = 0; i < n; i += 1 + n / 300) {
    const DiskFoot f = tree.foot(i);
    const std::size_t expected = scanned_partner(samples, f, tiny2);
    CAPTURE(i);
    CHECK(tree.partner(f, pick(rng)) == expected);
    CHECK(tree.partner(f, expected) == expected);
    CHECK(tree.rho(f, expected) == scanned_rho(f, samples[expected], static_cast<long>(expected), tiny2));
    const MedialSample& a = samples[i];
    const MedialSample& b = samples[i + 1 < n && samples[i + 1].curve == a.curve ? i + 1 : i];
    const Vec2 mid{0.5 * (a.c[0] + b.c[0]), 0.5 * (a.c[1] + b.c[1])};
    const double nl = std::hypot(a.n[0] + b.n[0], a.n[1] + b.n[1]);
    const DiskFoot off{a.u, mid, {(a.n[0] + b.n[0]) / nl, (a.n[1] + b.n[1]) / nl}, 0.5 * (a.kappa + b.kappa), -1,
                       a.curve};
    CHECK(tree.partner(off, pick(rng)) == scanned_partner(samples, off, tiny2));
  }
  // Disks around random centres, with radii exactly at a sample's distance (the boundary case of < and <=).
  std::uniform_real_distribution<double> coord(-5, 5);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 c{coord(rng), coord(rng)};
    const MedialSample& q = samples[pick(rng)];
    const double exact2 = (q.c[0] - c[0]) * (q.c[0] - c[0]) + (q.c[1] - c[1]) * (q.c[1] - c[1]);
    for (const double r2 : {exact2, exact2 * (1 + 1e-12), exact2 * 0.5, 0.0}) {
      std::vector<std::size_t> inside;
      bool strictly = false;
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = samples[j].c[0] - c[0], dy = samples[j].c[1] - c[1];
        if (dx * dx + dy * dy <= r2) inside.push_back(j);
        strictly = strictly || dx * dx + dy * dy < r2;
      }
      CAPTURE(trial);
      CHECK(tree.within(c, r2) == inside);
      CHECK(tree.any_inside(c, r2) == strictly);
    }
  }
}

}  // namespace

TEST_CASE("sample tree: partner, disk emptiness and disk contents equal scans of all samples") {
  std::mt19937 rng(7001);
  SUBCASE("ellipse") { check_queries_against_scans(analytic_samples(1500, 4, 2, 0, 1, 1, 0, rng), 0, rng); }
  SUBCASE("wavy ellipse, uneven spacing by noise") {
    check_queries_against_scans(analytic_samples(4000, 4, 2, 0.05, 7, 5, 1e-4, rng), 1e-20, rng);
  }
  SUBCASE("circle: every sample nearly ties, rounding decides") {
    check_queries_against_scans(analytic_samples(2000, 1, 1, 0, 1, 1, 0, rng), 0, rng);
  }
  SUBCASE("near-circle with 1e-9 noise") {
    check_queries_against_scans(analytic_samples(2000, 1, 1, 0, 1, 1, 1e-9, rng), 0, rng);
  }
  SUBCASE("samples within sqrt(tiny2) of a foot count as the foot") {
    check_queries_against_scans(analytic_samples(3000, 3, 1, 0.2, 3, 2, 0, rng), 1e-6, rng);
  }
  SUBCASE("a region: an ellipse and two clockwise holes, answers over the samples of all curves") {
    // The holes are circles traversed clockwise (inward normal towards the region, curvature -1/radius); each curve
    // carries its own parameter range and period.
    auto outer = analytic_samples(1500, 4, 2, 0.05, 7, 5, 0, rng);
    std::vector<MedialSample> all = outer;
    const std::vector<std::array<double, 3>> holes{{-2, 0.3, 0.6}, {1.8, -0.2, 0.9}};
    std::vector<double> periods{2 * M_PI};
    for (std::size_t h = 0; h < holes.size(); ++h) {
      const auto [cx, cy, radius] = holes[h];
      const int m = 300 + 200 * static_cast<int>(h);
      for (int i = 0; i < m; ++i) {
        const double u = 10 + 3.0 * i / m, t = -2 * M_PI * i / m;  // parameter period 3, clockwise
        const Vec2 c{cx + radius * std::cos(t), cy + radius * std::sin(t)}, tangent{std::sin(t), -std::cos(t)};
        all.push_back({u, c, tangent, {-tangent[1], tangent[0]}, -1 / radius, h + 1});
      }
      periods.push_back(3);
    }
    check_queries_against_scans(all, 1e-20, rng, periods);
    const MedialSamples tree(all, periods, 1e-20);
    REQUIRE(tree.curve_count() == 3);
    CHECK(tree.curve_begin(1) == 1500);
    CHECK(tree.curve_size(1) == 300);
    CHECK(tree.curve_size(2) == 500);
    // Neighbours along a sample's own curve, cyclically, with its period.
    CHECK(tree.step(1500, -1) == 1799);
    CHECK(tree.step(1799, 1) == 1500);
    CHECK(tree.step(1499, 1) == 0);
    CHECK(tree.step(1800, 500) == 1800);
    CHECK(tree.u_around(1500, -1) == all[1799].u - 3);
    CHECK(tree.u_around(2299, 2) == all[1801].u + 3);
    CHECK(tree.u_around(0, -1) == all[1499].u - 2 * M_PI);
    // A downhill walk never leaves the curve it starts on.
    for (std::size_t i = 0; i < all.size(); i += 37) {
      const DiskFoot f = tree.foot(i);
      for (const std::size_t j : {std::size_t{5}, std::size_t{1600}, std::size_t{2100}})
        CHECK(all[tree.walk(f, j)].curve == all[j].curve);
    }
  }
  SUBCASE("repeated points: exact ties go to the lowest index") {
    auto s = analytic_samples(600, 2, 1, 0, 1, 1, 0, rng);
    std::vector<MedialSample> doubled;
    for (const auto& p : s) doubled.push_back(p), doubled.push_back(p);
    check_queries_against_scans(doubled, 0, rng);
  }
}
