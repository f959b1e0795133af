// Modules of the exact solver: tangent-cone exclusion, maximality certificates, end-point zones, output mapping.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "reference/core/bspline_spans.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/distance_critical.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/solvers/junctions.hpp"
#include "reference/certification/maximality.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "robust/medial/fast_medial.hpp"

using namespace gsm;

namespace {
const char* ellipse_points = "[[4, 0], [2.8, 1.6], [0, 2], [-2.8, 1.6], [-4, 0], [-2.8, -1.6], [0, -2], [2.8, -1.6]]";
LoadedCurve curve_of(const std::string& points) {
  const std::string doc = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": )" + points + "}";
  return load_curve(parse_json_text(doc, "test"), "test");
}
// The input curve evaluated in doubles at its own parameter u (uniform knots 0..n).
Vec2 input_point(const std::string& points, double u) {
  const std::string doc = R"({"schema": "gsm.curve/1", "degree": 3, "control_points": )" + points + "}";
  const auto spans = power_spans(parse_curve(parse_json_text(doc, "test"), "test"));
  const double n = static_cast<double>(spans.size());
  u = std::fmod(std::fmod(u, n) + n, n);
  const std::size_t j = std::min(spans.size() - 1, static_cast<std::size_t>(u));
  const double s = u - static_cast<double>(j);
  Vec2 p{};
  for (int a = 0; a < 2; ++a) {
    double r = 0;
    for (std::size_t k = spans[j].coeff[a].size(); k-- > 0;) r = r * s + to_double(spans[j].coeff[a][k]);
    p[a] = r;
  }
  return p;
}
}  // namespace

TEST_CASE("tangent-cone exclusion clears the diagonal of same and adjacent spans") {
  const LoadedCurve c = curve_of(ellipse_points);
  SolverContext ctx(c.spans, c.diagonal);
  const SearchResult r = find_distance_critical(ctx, {{0, 0}, {0, 1}, {3, 4}});
  CHECK(r.roots.empty());
  CHECK(r.degenerate.empty());
  CHECK(ctx.stats.excluded_tangent_cone > 0);
}

TEST_CASE("the DC search proves the ellipse's two axis chords and nothing else") {
  const LoadedCurve c = curve_of(ellipse_points);
  SolverContext ctx(c.spans, c.diagonal);
  std::vector<std::pair<int, int>> all;
  for (int a = 0; a < 8; ++a)
    for (int b = a; b < 8; ++b) all.push_back({a, b});
  const SearchResult r = find_distance_critical(ctx, all);
  CHECK(r.degenerate.empty());
  // Minor-axis chord (feet at knots 0 and 4); the major-axis chord (knots 2, 6) is non-maximal and is already
  // excluded by the sample test (a point of the curve is certainly inside its disk).
  REQUIRE(r.roots.size() == 1);
  CHECK(ctx.stats.krawczyk_proofs >= 1);
  CHECK(ctx.stats.excluded_inside > 0);
}

TEST_CASE("maximality certifies the minor-axis disk and rejects the major-axis one") {
  const LoadedCurve c = curve_of(ellipse_points);
  SolverContext ctx(c.spans, c.diagonal);
  // C(0) = (0, -28/15), C(4) = (0, 28/15): the disk of radius 28/15 about the origin. The squares as intervals
  // under upward rounding; the certificates open their own scopes.
  const auto squared = [](const Rational& q) {
    const UpwardRounding upward;
    return sqr(ivl_of(q));
  };
  const Ivl r2 = squared(Rational(28, 15));
  CHECK(certify_contact_disk(ctx, Ivl(0.0), Ivl(0.0), r2, {Ivl(0.0), Ivl(4.0)}).status == Maximality::certified);
  // C(2) = (3.6, 0), C(6) = (-3.6, 0): also distance-critical, but the disk of radius 3.6 holds most of the curve.
  const Ivl big = squared(Rational(18, 5));
  CHECK(certify_contact_disk(ctx, Ivl(0.0), Ivl(0.0), big, {Ivl(2.0), Ivl(6.0)}).status == Maximality::not_maximal);
  // (certify_contact_disk presumes the true disk passes through the true feet.) A disk slightly too big around the
  // true center: outside small zones at the feet, the curve is found strictly inside.
  const Ivl bigger = squared(Rational(28, 15) + Rational(1, 1000));
  CHECK(certify_outside(ctx, Ivl(0.0), Ivl(0.0), bigger, {Ivl(-1e-3, 1e-3), Ivl(4 - 1e-3, 4 + 1e-3)}).status ==
        Maximality::not_maximal);
  CHECK(certify_outside(ctx, Ivl(0.0), Ivl(0.0), r2, {Ivl(-1e-3, 1e-3), Ivl(4 - 1e-3, 4 + 1e-3)}).status ==
        Maximality::certified);
}

TEST_CASE("end-point zone: curvature strictly monotone on both sides of the ellipse vertex") {
  const LoadedCurve c = curve_of(ellipse_points);
  const ExactTable ex = make_exact_table(c.spans);
  Rational lo, hi;
  std::string why;
  REQUIRE(end_point_zone(ex, 2, {Rational(0), Rational(0)}, lo, hi, why));
  CHECK(lo < 2);
  CHECK(hi > 2);
  // The minor-axis vertex is a curvature minimum: no zone.
  CHECK_FALSE(end_point_zone(ex, 0, {Rational(0), Rational(0)}, lo, hi, why));
}

TEST_CASE("solve_exact output: clockwise input, feet in the input's parameters, enclosures") {
  const std::string cw = "[[4, 0], [2.8, -1.6], [0, -2], [-2.8, -1.6], [-4, 0], [-2.8, 1.6], [0, 2], [2.8, 1.6]]";
  const LoadedCurve c = curve_of(cw);
  REQUIRE(c.reversed);
  ExactStats st;
  const MedialResult r = solve_exact(c, {}, &st);
  CHECK(r.mode == "exact");
  CHECK(r.reversed);
  CHECK(r.diagonal == c.diagonal);
  REQUIRE(r.points.size() == 3);
  CHECK(st.krawczyk_proofs >= 1);
  CHECK(st.maximality_certified == 3);
  for (const auto& p : r.points) {
    CHECK(p.status == Status::certified);
    REQUIRE(p.enclosure);
    for (std::size_t i = 0; i + 1 < p.feet.size(); ++i) CHECK(p.feet[i].u <= p.feet[i + 1].u);
    for (const auto& f : p.feet) {
      const auto q = input_point(cw, f.u);
      CHECK(std::hypot(q[0] - f.point[0], q[1] - f.point[1]) < 1e-12);
    }
    // Enclosures: outward decimals around the reported doubles, width <= 1e-30 x diagonal.
    for (int a = 0; a < 2; ++a) {
      Rational lo, hi;
      REQUIRE(parse_rational(p.enclosure->center[a].lo, false, lo));
      REQUIRE(parse_rational(p.enclosure->center[a].hi, false, hi));
      CHECK(lo <= hi);
      CHECK(to_double(hi - lo) <= 1e-30 * r.diagonal);
      CHECK(std::fabs(p.center[a] - to_double((lo + hi) / 2)) <= 1e-15);
    }
    Rational rlo, rhi;
    REQUIRE(parse_rational(p.enclosure->radius.lo, false, rlo));
    REQUIRE(parse_rational(p.enclosure->radius.hi, false, rhi));
    CHECK(to_double(rhi - rlo) <= 1e-30 * r.diagonal);
  }
  // The sink: the disk about the origin of radius 28/15, with rational endpoints around it.
  const auto& d = r.points[2];
  CHECK(d.type == PointType::distance_critical);
  REQUIRE(d.role);
  CHECK(*d.role == Role::sink);
  Rational rlo, rhi;
  REQUIRE(parse_rational(d.enclosure->radius.lo, false, rlo));
  REQUIRE(parse_rational(d.enclosure->radius.hi, false, rhi));
  CHECK(rlo <= Rational(28, 15));
  CHECK(Rational(28, 15) <= rhi);
}

TEST_CASE("digits option: coarser enclosures") {
  const LoadedCurve c = curve_of(ellipse_points);
  ExactOptions options;
  options.digits = 10;
  const MedialResult r = solve_exact(c, options);
  REQUIRE(r.points.size() == 3);
  Rational lo, hi;
  REQUIRE(parse_rational(r.points[0].enclosure->radius.lo, false, lo));
  REQUIRE(parse_rational(r.points[0].enclosure->radius.hi, false, hi));
  CHECK(to_double(hi - lo) <= 1e-10 * r.diagonal);
}

namespace {
bool all_finite(const MedialResult& r) {
  for (const auto& p : r.points) {
    if (!std::isfinite(p.center[0]) || !std::isfinite(p.center[1]) || !std::isfinite(p.radius)) return false;
    for (const auto& f : p.feet)
      if (!std::isfinite(f.u) || !std::isfinite(f.point[0]) || !std::isfinite(f.point[1])) return false;
  }
  return true;
}
LoadedCurve fixture_curve(const std::string& name) {
  return load_curve_file(std::string(GSM_FIXTURES) + "/curves/" + name);
}
}  // namespace

TEST_CASE("make_finite: a point with NaN/inf doubles gets a finite representative and is never certified") {
  TransitionPoint p;
  p.type = PointType::junction;
  p.status = Status::certified;
  p.center = {NAN, INFINITY};
  p.radius = -INFINITY;
  p.feet = {{0.5, {1.0, 0.0}}, {NAN, {-1.0, 0.0}}, {2.5, {NAN, 3.0}}};
  make_finite(p);
  MedialResult r;
  r.points.push_back(p);
  CHECK(all_finite(r));
  CHECK(p.status == Status::degenerate);
  CHECK(p.reason.find("finite representative") != std::string::npos);
  CHECK(p.center[0] == doctest::Approx(0.0));
  CHECK(p.radius == doctest::Approx(1.0));
}

TEST_CASE("rounded square: the degenerate clusters of the one central disk merge into one point with its 4 feet") {
  const LoadedCurve c = fixture_curve("rounded-square-center-four-contacts.curve.json");
  const MedialResult r = solve_exact(c);
  CHECK(all_finite(r));
  int degenerate = 0;
  for (const auto& p : r.points) {
    if (p.status != Status::degenerate) continue;
    ++degenerate;
    CHECK(p.type == PointType::junction);
    CHECK(p.feet.size() == 4);
    CHECK(p.reason.find("4 contact points") != std::string::npos);
    CHECK(std::hypot(p.center[0], p.center[1]) < 1e-6);
  }
  CHECK(degenerate == 1);
}

// The junction search once ran for minutes on this curve (hundreds of non-maximal roots on its nearly circular rest).
TEST_CASE("near-circle with a thin spike: the junction search stops at its work budget and names the triples left") {
  const LoadedCurve c =
      load_curve_file(std::string(GSM_FIXTURES) + "/bad-curves/near-circle-thin-spike-junctions-undecided.curve.json");
  ExactStats st;
  const MedialResult exact = solve_exact(c, {}, &st);
  CHECK(all_finite(exact));
  // The work budget (2^25 box tests) bounds the boxes of the junction search, and the pair pass and the
  // distance-critical search take far fewer.
  CHECK(st.boxes < (1L << 25));
  int stopped = 0;
  for (const auto& p : exact.points) {
    if (p.status != Status::degenerate) continue;
    CHECK(!p.reason.empty());
    if (p.reason.find("junction search work budget spent") == std::string::npos) continue;
    ++stopped;
    INFO(p.reason);
    CHECK(p.type == PointType::junction);
    CHECK(p.reason.find("junctions with feet on the span triple w in [") != std::string::npos);
    CHECK(p.reason.find(" span triples searched after it are not decided") != std::string::npos);
  }
  CHECK(stopped == 1);
  // What it certifies, the fast path finds too (and the fast path finds nothing it neither certifies nor leaves
  // degenerate nearby).
  oracle::check_fast_against_exact(solve_fast(c.fast_view()), exact);
}

TEST_CASE("radius caps: every cell's cap bounds the inscribed radius and the ellipse's ends are capped tightly") {
  const LoadedCurve c = curve_of(ellipse_points);
  SolverContext ctx(c.spans, c.diagonal);
  (void)bitangent_pairs(ctx);
  REQUIRE(ctx.cell_rcap.size() == static_cast<std::size_t>(ctx.ex.n * SolverContext::rcap_cells));
  double lo = INFINITY;
  for (double cap : ctx.cell_rcap) {
    CHECK(cap <= ctx.rmax);
    CHECK(cap > 0);
    lo = std::min(lo, cap);
  }
  // The largest inscribed disk of this ellipse-like curve has radius < 2; near the ends of the major axis the
  // tangent disks reach the opposite flank early.
  CHECK(lo < 1.5);
  // All results finite and decided as before.
  const MedialResult r = solve_exact(c);
  CHECK(all_finite(r));
  for (const auto& p : r.points) CHECK(p.status == Status::certified);
}

namespace {
// ρ(p -> q) = |q - p|^2 / (2 <q - p, N̂(p)>), N̂ = rot90(T) / |T|: the circle tangent at p through q, at one point
// (point intervals, 256 bits), written out here independently of the junction search's Taylor arithmetic.
Mp point_radius(const CurvePoint<Mp>& p, const CurvePoint<Mp>& q) {
  const Mp dx = q.x - p.x, dy = q.y - p.y, len = sqrt(sqr(p.tx) + sqr(p.ty));
  return (sqr(dx) + sqr(dy)) / (Mp(2.0) * (dy * p.tx - dx * p.ty) / len);
}
bool encloses(const Ivl& form, const Mp& value) { return form.inf() <= lower(value) && upper(value) <= form.sup(); }
}  // namespace

TEST_CASE("second-order pair-radius forms enclose both radii and their difference at points of every box") {
  // The near-circle (where the junction search needs these forms) and the ellipse; boxes of widths 0.2 to 0.001
  // spans, some across knots, each tested at its corners and random points.
  const MpPrecision scope(256);
  const UpwardRounding upward;  // pair_radii_second_order is the search's building block: it runs inside its scope
  const std::string near_circle = "[[2.0101, 0], [1.7235, 0.9951], [1.0061, 1.7426], [0, 1.9831], [-0.9981, 1.7288],"
                                  " [-1.7412, 1.0053], [-1.9905, 0], [-1.7301, -0.9989], [-0.9953, -1.7239],"
                                  " [0, -2.0074], [1.0033, -1.7378], [1.7364, -1.0025]]";
  for (const std::string& points : {near_circle, std::string(ellipse_points)}) {
    const LoadedCurve c = curve_of(points);
    const ExactTable ex = make_exact_table(c.unit_spans);
    const CurveTable<Ivl> tab = make_ivl_table(ex);
    const CurveTable<Mp> fine = make_mp_table(ex);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> where(0, tab.n), unit(0, 1);
    int boxes = 0;
    for (const double w : {0.2, 0.1, 0.03, 0.01, 0.001})
      for (int trial = 0; trial < 60; ++trial) {
        const double a = where(rng), b = where(rng);
        const Ivl Wi(a, a + w), Wj(b, b + w);
        PairRadiiForms<Ivl> forms;
        if (!pair_radii_second_order(tab, Wi, Wj, forms)) continue;
        ++boxes;
        for (int k = 0; k < 12; ++k) {
          const double si = k < 4 ? (k & 1) : unit(rng), sj = k < 4 ? (k >> 1) : unit(rng);
          const CurvePoint<Mp> p = eval_point(fine, Mp(a + si * w)), q = eval_point(fine, Mp(b + sj * w));
          const Mp rij = point_radius(p, q), rji = point_radius(q, p);
          CAPTURE(a);
          CAPTURE(b);
          CAPTURE(w);
          CHECK(encloses(forms.rij, rij));
          CHECK(encloses(forms.rji, rji));
          CHECK(encloses(forms.difference, rij - rji));
        }
      }
    CHECK(boxes > 100);
  }
}

TEST_CASE("radius caps: each cell keeps the cap and the three samples a scan of all samples selects") {
  // The caps search only the samples near each foot (bucketed); a scan written here must select the same ones.
  const std::string dumbbell = "[[4, 0], [3.5, 2], [1.5, 2], [0, 0.6], [-1.5, 2], [-3.5, 2], [-4, 0], [-3.5, -2],"
                               " [-1.5, -2], [0, -0.6], [1.5, -2], [3.5, -2]]";
  const std::string star32 = "[[2.6, 0], [1.76, 0.35], [2.31, 0.96], [1.5, 1.0], [1.63, 1.63], [0.9, 1.35],"
                             " [0.84, 2.03], [0.3, 1.5], [0, 2.4], [-0.33, 1.68], [-0.92, 2.22], [-0.95, 1.42],"
                             " [-1.77, 1.77],"
                             " [-1.33, 0.89], [-2.2, 0.91], [-1.62, 0.32], [-2.1, 0], [-1.55, -0.31], [-2.4, -1.0],"
                             " [-1.4, -0.94], [-1.49, -1.49], [-1.0, -1.5], [-0.7, -1.7], [-0.33, -1.66], [0, -2.5],"
                             " [0.3, -1.5], [0.8, -1.94], [0.97, -1.45], [1.7, -1.7], [1.45, -0.97], [2.2, -0.9],"
                             " [1.6, -0.32]]";
  for (const std::string& points : {std::string(ellipse_points), dumbbell, star32}) {
    const LoadedCurve c = curve_of(points);
    SolverContext ctx(c.spans, c.diagonal);
    (void)bitangent_pairs(ctx);
    const int cells = SolverContext::rcap_cells, keep = SolverContext::rcap_keep;
    REQUIRE(ctx.rcap_samples.size() > 16);
    const UpwardRounding upward;  // the scan's own interval arithmetic
    for (int cell = 0; cell < ctx.ex.n * cells; ++cell) {
      const Ivl W(static_cast<double>(cell) / cells, static_cast<double>(cell + 1) / cells);
      const CurvePoint<Ivl> p = eval_point(ctx.ivl, W);
      const Ivl len = sqrt(sqr(p.tx) + sqr(p.ty)), nx = -p.ty / len, ny = p.tx / len;
      std::vector<std::pair<double, int>> caps;
      for (std::size_t q = 0; q < ctx.rcap_samples.size(); ++q) {
        const Ivl ex = ctx.rcap_samples[q][0] - p.x, ey = ctx.rcap_samples[q][1] - p.y;
        const Ivl s = ex * nx + ey * ny;
        if (!(lower(s) > 0)) continue;
        const double b = upper((sqr(ex) + sqr(ey)) / (Ivl(2.0) * s));
        if (std::isfinite(b) && b < ctx.rmax) caps.push_back({b, static_cast<int>(q)});
      }
      std::sort(caps.begin(), caps.end());
      CAPTURE(cell);
      CHECK(ctx.cell_rcap[static_cast<std::size_t>(cell)] == (caps.empty() ? ctx.rmax : caps[0].first));
      for (int t = 0; t < keep; ++t)
        CHECK(ctx.cell_rcap_sample[static_cast<std::size_t>(cell * keep + t)] ==
              (t < static_cast<int>(caps.size()) ? caps[static_cast<std::size_t>(t)].second : -1));
    }
  }
}

TEST_CASE("nearest_samples: the tree finds the same k nearest samples as a scan of all of them") {
  // The scan the tree must agree with: the k least (distance, index), i.e. samples in index order, a later one kept
  // only when strictly nearer.
  auto scan = [](const SolverContext& ctx, double x, double y, int k) {
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < static_cast<int>(ctx.sample_approx.size()); ++i) {
      const double dx = ctx.sample_approx[i][0] - x, dy = ctx.sample_approx[i][1] - y;
      all.push_back({dx * dx + dy * dy, i});
    }
    std::sort(all.begin(), all.end());
    std::vector<int> out;
    for (int j = 0; j < k && j < static_cast<int>(all.size()); ++j) out.push_back(all[j].second);
    std::sort(out.begin(), out.end());
    return out;
  };
  // A star (32 spans) and a longer curve whose tree is several levels deep (62 spans); both rounding modes the
  // solvers call it under; k = 1, the solvers' 3, and the largest k.
  for (const char* name : {"random-star-32-spans", "heart10-sink-beside-junction"}) {
    CAPTURE(name);
    const LoadedCurve c = load_curve_file(std::string(GSM_FIXTURES) + "/curves/" + name + ".curve.json");
    SolverContext ctx(c.spans, c.diagonal);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> near(-1.5 * c.diagonal, 1.5 * c.diagonal), far(-1e6, 1e6);
    std::vector<std::array<double, 2>> queries{{0, 0}, {1e300, -1e300}, {NAN, 0}, {INFINITY, 1}};
    for (int q = 0; q < 2000; ++q) queries.push_back({near(rng), near(rng)});
    for (int q = 0; q < 50; ++q) queries.push_back({far(rng), far(rng)});
    for (const auto& s : ctx.sample_approx) queries.push_back(s);  // ties: the query on a sample
    CHECK_THROWS_AS(nearest_samples(ctx, 0, 0, 9), std::invalid_argument);
    for (bool upward : {false, true}) {
      CAPTURE(upward);
      std::optional<UpwardRounding> mode;
      if (upward) mode.emplace();
      for (int k : {1, 3, 8}) {
        CAPTURE(k);
        for (const auto& [x, y] : queries) {
          std::vector<int> got = nearest_samples(ctx, x, y, k);
          std::sort(got.begin(), got.end());
          if (std::isfinite(x) && std::isfinite(y) && std::fabs(x) < 1e100) {
            INFO("query (" << x << ", " << y << ")");
            CHECK(got == scan(ctx, x, y, k));
          } else {  // every distance infinite or NaN: a scan keeps the first k
            std::vector<int> first(static_cast<std::size_t>(k));
            std::iota(first.begin(), first.end(), 0);
            CHECK(got == first);
          }
        }
      }
    }
  }
}

// A junction the search does not certify must lie in a box it reports undecided: with a per-triple budget far below
// the default, the triples the budget stops hold junctions the default search certifies (the seeds after the stopped
// one were once neither searched nor reported).
TEST_CASE("junction search under a starved per-triple budget: every junction it does not certify lies in a reported box") {
  const LoadedCurve c = load_curve_file(std::string(GSM_FIXTURES) + "/curves/heart10-sink-beside-junction.curve.json");
  auto search = [&](long per_triple) {
    SolverContext ctx(c.spans, c.diagonal);
    ctx.limits.junction_boxes_per_triple = per_triple;
    const PairPass pairs = bitangent_pairs(ctx);
    return find_junctions(ctx, pairs);
  };
  const SearchResult truth = search(ExactLimits{}.junction_boxes_per_triple), starved = search(100);
  REQUIRE(truth.degenerate.empty());
  REQUIRE(truth.roots.size() >= 3);
  const double period = static_cast<double>(c.spans.size());
  // Feet w of the junction (its three first unknowns) inside three intervals, in some order, up to the period.
  auto inside = [&](const std::array<double, 3>& w, const std::array<Ivl, 3>& box) {
    std::array<int, 3> order{0, 1, 2};
    do {
      bool all = true;
      for (int k = 0; k < 3 && all; ++k) {
        bool in = false;
        for (double shift : {-period, 0.0, period})
          in = in || (box[order[k]].inf() <= w[k] + shift && w[k] + shift <= box[order[k]].sup());
        all = in;
      }
      if (all) return true;
    } while (std::next_permutation(order.begin(), order.end()));
    return false;
  };
  int certified_again = 0, in_undecided = 0;
  for (const RootRecord& r : truth.roots) {
    auto mid = [](const Ivl& x) { return (x.inf() + x.sup()) / 2; };
    const std::array<double, 3> w{mid(r.K_out[0]), mid(r.K_out[1]), mid(r.K_out[2])};
    bool found = false;
    for (const RootRecord& s : starved.roots)
      if (inside(w, {s.K_out[0], s.K_out[1], s.K_out[2]})) found = true, ++certified_again;
    for (const DegenerateBox& d : starved.degenerate)
      if (!found && inside(w, {d.w[0], d.w[1], d.w[2]})) found = true, ++in_undecided;
    INFO("junction with feet w = " << w[0] << ", " << w[1] << ", " << w[2]);
    CHECK(found);
  }
  CHECK(in_undecided > 0);  // the budget does bind on this curve
  MESSAGE(truth.roots.size() << " junctions: " << certified_again << " certified under the starved budget, "
                             << in_undecided << " in its undecided boxes");
}
