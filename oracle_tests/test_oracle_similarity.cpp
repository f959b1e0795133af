// Similarity invariance of both paths on every fixture curve, each curve its own test. The transformations are
// exact: translations by 10^k (k = 0..15, in x, y and both), scalings by 10^±k (k <= 60) and 2^±k, affine maps of
// the knots (scale 10^±200, shift), rational rotations (Pythagorean triples), and combinations. The comparison maps
// the original's enclosures by the same transformation in exact rationals, here in the test and independently of
// the solver's unit frame, and asks that every transformed point's enclosures meet the mapped ones (both contain the
// true image), with identical counts, types, kinds, roles and statuses. The fast path is held to the exact one on
// translations up to 10^9 x diagonal and scalings 10^±60, and must refuse (InputError) far beyond.
#include <doctest/doctest.h>

#include <optional>
#include <sstream>

#include "oracle_tests/corpus_cases.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "robust/medial/fast_medial.hpp"

using namespace gsm;

namespace {

Rational power(long base, long k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), static_cast<unsigned long>(base), static_cast<unsigned long>(k < 0 ? -k : k));
  return k < 0 ? Rational(mpz_class(1), p) : Rational(p);
}

// p -> scale * R p + shift with R = [[c, -s], [s, c]] (c^2 + s^2 = 1); u -> knot_scale * u + knot_shift.
struct Similarity {
  std::string name;
  Rational c = 1, s = 0, scale = 1, dx = 0, dy = 0, knot_scale = 1, knot_shift = 0;

  std::array<Rational, 2> point(const std::array<Rational, 2>& p) const {
    return {scale * (c * p[0] - s * p[1]) + dx, scale * (s * p[0] + c * p[1]) + dy};
  }
  RationalCurve curve(RationalCurve k) const {
    for (auto& p : k.control_points) p = point(p);
    for (auto& t : k.knots) t = knot_scale * t + knot_shift;
    return k;
  }
  double offset() const { return std::max(std::fabs(to_double(dx)), std::fabs(to_double(dy))); }
};

Similarity translation(const char* axes, long k) {
  Similarity t;
  t.name = std::string("translation by 10^") + std::to_string(k) + " in " + axes;
  const std::string a = axes;
  if (a != "y") t.dx = power(10, k);
  if (a != "x") t.dy = -power(10, k) / 3;  // not a power of ten: the two axes move differently
  return t;
}
Similarity scaling(long base, long k) {
  Similarity t;
  t.name = "scaling by " + std::to_string(base) + "^" + std::to_string(k);
  t.scale = power(base, k);
  return t;
}
Similarity knots(const char* name, Rational scale, Rational shift) {
  Similarity t;
  t.name = name;
  t.knot_scale = scale;
  t.knot_shift = shift;
  return t;
}
Similarity rotation(long a, long b, long h) {
  Similarity t;
  t.name = "rotation by the triple (" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(h) + ")";
  t.c = Rational(a, h);
  t.s = Rational(b, h);
  return t;
}
Similarity combined() {
  Similarity t = rotation(5, 12, 13);
  t.name = "rotation (5, 12, 13), scaling 10^-30, translation (10^-21, -7 10^-22), knots x 10^9 + 1/7";
  t.scale = power(10, -30);
  t.dx = power(10, -21);
  t.dy = -7 * power(10, -22);
  t.knot_scale = power(10, 9);
  t.knot_shift = Rational(1, 7);
  return t;
}

// Every kind of transformation, each at several magnitudes.
std::vector<Similarity> full_set() {
  std::vector<Similarity> v;
  for (const char* axes : {"x", "y", "x and y"})
    for (long k = 0; k <= 15; ++k) v.push_back(translation(axes, k));
  for (long k : {1, 3, 7, 15, 30, 60}) {
    v.push_back(scaling(10, k));
    v.push_back(scaling(10, -k));
  }
  for (long k : {1, 30, 100, 400}) {
    v.push_back(scaling(2, k));
    v.push_back(scaling(2, -k));
  }
  v.push_back(knots("knots scaled by 10^200", power(10, 200), 0));
  v.push_back(knots("knots scaled by 10^-200", power(10, -200), 0));
  v.push_back(knots("knots shifted by 10^6 + 1/3", 1, power(10, 6) + Rational(1, 3)));
  v.push_back(knots("knots shifted by -7/3 and scaled by 3/7", Rational(3, 7), Rational(-7, 3)));
  v.push_back(rotation(3, 4, 5));
  v.push_back(rotation(5, 12, 13));
  v.push_back(combined());
  return v;
}
// For curves whose exact solve takes seconds: each kind once, at its largest magnitude.
std::vector<Similarity> sampled_set() {
  return {translation("x and y", 15), translation("x", 12), scaling(10, 60), scaling(10, -60), scaling(2, -100),
          knots("knots scaled by 10^200", power(10, 200), 0), knots("knots shifted by 10^6 + 1/3", 1, power(10, 6) + Rational(1, 3)),
          rotation(3, 4, 5), combined()};
}
// For the slowest curve (near-circle, ~20 s a solve): translation, scaling and knot map at once, and one rotation.
Similarity far_small_reknotted() {
  Similarity t = translation("x and y", 15);
  t.name = "translation by 10^15 in x and y, scaling by 10^-60, knots scaled by 10^-200";
  t.scale = power(10, -60);
  t.knot_scale = power(10, -200);
  return t;
}
std::vector<Similarity> minimal_set() { return {far_small_reknotted(), rotation(3, 4, 5)}; }

struct Range {
  Rational lo, hi;
};
Range range(const DecimalInterval& d) { return {gsm::oracle::decimal(d.lo), gsm::oracle::decimal(d.hi)}; }
bool meet(const Range& a, const Range& b) { return a.lo <= b.hi && b.lo <= a.hi; }

// The image of an enclosure box [x] x [y] under t: the bounding box of its mapped corners.
std::array<Range, 2> image(const Similarity& t, const std::array<DecimalInterval, 2>& box) {
  const Range x = range(box[0]), y = range(box[1]);
  std::array<Range, 2> out;
  bool first = true;
  for (const Rational& px : {x.lo, x.hi})
    for (const Rational& py : {y.lo, y.hi}) {
      const auto q = t.point({px, py});
      for (int a = 0; a < 2; ++a) {
        if (first || q[a] < out[a].lo) out[a].lo = q[a];
        if (first || q[a] > out[a].hi) out[a].hi = q[a];
      }
      first = false;
    }
  return out;
}

// Parameter enclosures meet modulo the period.
bool meet_mod(const Range& a, const Range& b, const Rational& period) {
  for (int k = -1; k <= 1; ++k)
    if (meet({a.lo + period * k, a.hi + period * k}, b)) return true;
  return false;
}

bool enclosures_meet(const Similarity& t, const TransitionPoint& p, const TransitionPoint& q, const Rational& period) {
  const Enclosure &e = *p.enclosure, &f = *q.enclosure;
  const auto centre = image(t, e.center);
  if (!meet(centre[0], range(f.center[0])) || !meet(centre[1], range(f.center[1]))) return false;
  const Range r = range(e.radius);
  if (!meet({r.lo * t.scale, r.hi * t.scale}, range(f.radius))) return false;
  for (const auto& foot : e.feet) {
    const Range u = range(foot.u);
    const Range mapped{t.knot_scale * u.lo + t.knot_shift, t.knot_scale * u.hi + t.knot_shift};
    const auto at = image(t, foot.point);
    bool found = false;
    for (const auto& g : f.feet)
      found = found || (meet_mod(mapped, range(g.u), period) && meet(at[0], range(g.point[0])) &&
                        meet(at[1], range(g.point[1])));
    if (!found) return false;
  }
  return true;
}

std::string counts(const MedialResult& r) {
  int n[3][2] = {};
  for (const auto& p : r.points) n[static_cast<int>(p.type)][p.status == Status::certified ? 0 : 1]++;
  std::ostringstream s;
  s << "end " << n[0][0] << "+" << n[0][1] << "?, distance-critical " << n[1][0] << "+" << n[1][1] << "?, junction "
    << n[2][0] << "+" << n[2][1] << "?";
  return s.str();
}

Vec2 image(const Similarity& t, const Vec2& p) {
  const double c = to_double(t.c), s = to_double(t.s), k = to_double(t.scale);
  return {k * (c * p[0] - s * p[1]) + to_double(t.dx), k * (s * p[0] + c * p[1]) + to_double(t.dy)};
}

bool has_degenerate(const MedialResult& r) {
  for (const auto& p : r.points)
    if (p.status == Status::degenerate) return true;
  return false;
}

// A certified point of one result against the other: a certified point there whose enclosures meet its own (mapped),
// or an undecided region there that holds it (the oracle's criterion: within 1e-2 x diagonal of the region's
// estimate). `to_other` maps this result's coordinates into the other's.
bool accounted_for(const TransitionPoint& p, const MedialResult& other, const Similarity& to_other,
                   const Rational& period) {
  for (const auto& q : other.points) {
    if (q.type == p.type && q.status == Status::certified && enclosures_meet(to_other, p, q, period) &&
        q.kind == p.kind && q.role == p.role)
      return true;
    if (q.status == Status::degenerate &&
        gsm::oracle::distance(image(to_other, p.center), q.center) <= gsm::oracle::undecided_region * other.diagonal)
      return true;
  }
  return false;
}

// Under a rotation the solvers see other numbers, and a truly degenerate configuration (rounded-square's four-contact
// centre) may be left as one undecided region or as several. What must hold regardless: no contradiction.
// Every certified point of either result is certified in the other or lies in a region the other left undecided.
void check_consistent(const MedialResult& base, const MedialResult& moved, const Similarity& t, const Rational& period,
                      const Rational& base_period) {
  // The inverse: p = R^T (q - d) / scale, u = (u' - shift) / knot_scale.
  Similarity back;
  back.c = t.c;
  back.s = -t.s;
  back.scale = 1 / t.scale;
  back.dx = -(t.c * t.dx + t.s * t.dy) / t.scale;
  back.dy = -(-t.s * t.dx + t.c * t.dy) / t.scale;
  back.knot_scale = 1 / t.knot_scale;
  back.knot_shift = -t.knot_shift / t.knot_scale;
  for (const auto& p : base.points)
    if (p.status == Status::certified) {
      INFO("original point " << gsm::oracle::describe(p));
      CHECK(accounted_for(p, moved, t, period));
    }
  for (const auto& q : moved.points)
    if (q.status == Status::certified) {
      INFO("transformed point " << gsm::oracle::describe(q));
      CHECK(accounted_for(q, base, back, base_period));
    }
}

void check_exact(const std::string& name, const RationalCurve& input, const MedialResult& base, const Similarity& t) {
  const RationalCurve moved_curve = t.curve(input);
  const MedialResult moved = solve_exact(load_curve(moved_curve, name));
  INFO(name << " under " << t.name);
  if (t.s != 0 && (has_degenerate(base) || has_degenerate(moved))) {
    MESSAGE(name << " under " << t.name << ": " << counts(base) << " -> " << counts(moved)
                 << " (undecided regions compared for consistency only)");
    return check_consistent(base, moved, t, moved_curve.period(), input.period());
  }
  REQUIRE(counts(moved) == counts(base));
  const Rational period = moved_curve.period();
  std::vector<bool> used(moved.points.size(), false);
  for (const auto& p : base.points) {
    INFO("original point " << gsm::oracle::describe(p));
    std::optional<std::size_t> match;
    for (std::size_t i = 0; i < moved.points.size() && !match; ++i) {
      const TransitionPoint& q = moved.points[i];
      if (used[i] || q.type != p.type || q.status != p.status || q.feet.size() != p.feet.size()) continue;
      if (p.enclosure && q.enclosure) {
        if (enclosures_meet(t, p, q, period)) match = i;
      } else if (gsm::oracle::distance(image(t, p.center), q.center) <=
                 1e-6 * moved.diagonal + 16 * 0x1p-52 * t.offset()) {
        match = i;  // a degenerate point without an enclosure: its centre is an estimate, in doubles
      }
    }
    REQUIRE_MESSAGE(match.has_value(), "no transformed point whose enclosures meet the mapped ones");
    used[*match] = true;
    const TransitionPoint& q = moved.points[*match];
    CHECK(q.kind == p.kind);
    CHECK(q.role == p.role);
  }
}

void check_fast(const std::string& name, const RationalCurve& input, const MedialResult& exact_base, const Similarity& t) {
  INFO(name << " under " << t.name << " (fast)");
  const LoadedCurve moved = load_curve(t.curve(input), name);
  const MedialResult fast = solve_fast(moved.fast_view());
  // The exact points mapped to doubles; the comparison allows what doubles can resolve at the curve's offset.
  MedialResult expected = exact_base;
  for (auto& p : expected.points) {
    p.center = image(t, p.center);
    p.radius *= to_double(t.scale);
  }
  expected.diagonal = moved.diagonal;
  const double representable = 16 * 0x1p-52 * t.offset() / moved.diagonal;
  gsm::oracle::check_fast_against_exact(fast, expected, 1e-9 + representable);
}

// The transformations a curve gets: all of them on curves solved in under a second, each kind once at its largest
// magnitude on the slower ones, the fewest on the slowest.
std::vector<Similarity> transformations_for(const std::string& name) {
  const char* sampled[] = {"degree2-ellipse-curvature-jumps", "degree2-nonuniform-curvature-jumps",
                           "knot-kink-ends-irregular-hexagon", "nonuniform-knots-dumbbell", "random-star-32-spans",
                           "rounded-square-center-four-contacts", "heart10-sink-beside-junction",
                           "plus-four-arms-junctions"};
  if (name == "near-circle-perturbed-12gon") return minimal_set();
  for (const char* s : sampled)
    if (name == s) return sampled_set();
  return full_set();
}

RationalCurve fixture(const std::string& name) {
  const std::string path = std::string(GSM_FIXTURES) + "/curves/" + name + ".curve.json";
  return parse_curve(parse_json_file(path), path);
}

void run_exact(const std::string& name) {
  const RationalCurve input = fixture(name);
  const MedialResult base = solve_exact(load_curve(input, name));
  for (const auto& t : transformations_for(name)) check_exact(name, input, base, t);
}

void run_fast(const std::string& name) {
  const RationalCurve input = fixture(name);
  if (const LoadedCurve far = load_curve(input, name); far.frame.offset_ratio() > max_fast_offset_ratio) {
    CHECK_THROWS_AS(solve_fast(far.fast_view()), InputError);  // doubles cannot resolve its points where it lies
    return;
  }
  // The fast path against the golden exact result (the corpus test holds the exact path to it).
  const std::string golden = std::string(GSM_FIXTURES) + "/curves/" + name + ".expected.json";
  const MedialResult base = medial_result_from_json_text(gsm::oracle::read_file(golden), golden);
  for (long k : {0, 3, 6, 9}) {
    Similarity t = translation("x and y", 0);
    t.dx = Rational(to_double(base.diagonal)) * power(10, k);
    t.dy = -t.dx / 3;
    t.name = "translation by 10^" + std::to_string(k) + " x diagonal";
    check_fast(name, input, base, t);
  }
  for (long k : {60, -60}) check_fast(name, input, base, scaling(10, k));
  for (const auto& far : {translation("x", 15), scaling(10, -300)}) {
    INFO(name << " under " << far.name << " (fast)");
    const LoadedCurve moved = load_curve(far.curve(input), name);
    CHECK_THROWS_AS(solve_fast(moved.fast_view()), InputError);
  }
}

// Case names: "exact path similarity: NAME" and "fast path similarity: NAME" for every corpus curve NAME.
void run_case(const std::string& case_name) {
  const std::string exact = "exact path similarity: ", fast = "fast path similarity: ";
  if (case_name.rfind(exact, 0) == 0) run_exact(case_name.substr(exact.size()));
  else run_fast(case_name.substr(fast.size()));
}

}  // namespace

#include "test_oracle_similarity.cases"
