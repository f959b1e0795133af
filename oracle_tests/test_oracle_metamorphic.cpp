// Metamorphic tests: turning, moving, scaling by a power of two, reversing and re-starting the curve leave the
// transition points where they were (mapped by the same transformation), on both paths.
#include <doctest/doctest.h>

#include <functional>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/medial/fast_medial.hpp"

using namespace gsm;

namespace {

struct Transform {
  const char* name;
  std::function<RationalCurve(const RationalCurve&)> curve;
  std::function<Vec2(const Vec2&)> point;
  double scale = 1;
  std::function<double(double, const RationalCurve&)> parameter;  // foot u of the original -> of the transformed
};

RationalCurve map_points(RationalCurve c, const std::function<std::array<Rational, 2>(const std::array<Rational, 2>&)>& f) {
  for (auto& p : c.control_points) p = f(p);
  return c;
}

double wrap(double u, const RationalCurve& c) {
  const double t0 = to_double(c.knots.front()), period = to_double(c.period());
  return u - period * std::floor((u - t0) / period);
}

std::vector<Transform> transforms() {
  const Rational c(3, 5), s(4, 5);  // an exact rotation by atan2(4, 3)
  const Rational dx(7, 3), dy(-5, 2);
  constexpr long shift = 3;  // spans
  auto same_u = [](double u, const RationalCurve&) { return u; };
  return {
      {"rotation", [=](const RationalCurve& k) { return map_points(k, [=](const auto& p) {
         return std::array<Rational, 2>{c * p[0] - s * p[1], s * p[0] + c * p[1]}; }); },
       [](const Vec2& p) { return Vec2{0.6 * p[0] - 0.8 * p[1], 0.8 * p[0] + 0.6 * p[1]}; }, 1, same_u},
      {"translation", [=](const RationalCurve& k) { return map_points(k, [=](const auto& p) {
         return std::array<Rational, 2>{p[0] + dx, p[1] + dy}; }); },
       [](const Vec2& p) { return Vec2{p[0] + 7.0 / 3.0, p[1] - 2.5}; }, 1, same_u},
      {"scale by 8", [](const RationalCurve& k) { return map_points(k, [](const auto& p) {
         return std::array<Rational, 2>{p[0] * 8, p[1] * 8}; }); },
       [](const Vec2& p) { return Vec2{8 * p[0], 8 * p[1]}; }, 8, same_u},
      {"scale by 1/4", [](const RationalCurve& k) { return map_points(k, [](const auto& p) {
         return std::array<Rational, 2>{p[0] / 4, p[1] / 4}; }); },
       [](const Vec2& p) { return Vec2{p[0] / 4, p[1] / 4}; }, 0.25, same_u},
      {"reversed orientation", [](const RationalCurve& k) { return reversed_curve(k); },
       [](const Vec2& p) { return p; }, 1,
       [](double u, const RationalCurve& k) { return wrap(to_double(k.knots.front() + k.knots.back()) - u, k); }},
      {"shifted start", [](const RationalCurve& k) {
         RationalCurve r = k;
         const Rational delta = k.knot(shift) - k.knot(0);
         r.control_points.clear();
         r.knots.clear();
         for (long i = 0; i < static_cast<long>(k.span_count()); ++i) r.control_points.push_back(k.control(i + shift));
         for (long i = 0; i <= static_cast<long>(k.span_count()); ++i) r.knots.push_back(k.knot(i + shift) - delta);
         return r; },
       [](const Vec2& p) { return p; }, 1,
       [](double u, const RationalCurve& k) { return wrap(u - to_double(k.knot(shift) - k.knot(0)), k); }},
  };
}

double cyclic_distance(double a, double b, const RationalCurve& c) {
  const double period = to_double(c.period());
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

void check_invariance(const std::string& curve_name, const std::function<MedialResult(const LoadedCurve&)>& solve,
                      double relative_tolerance) {
  const std::string path = std::string(GSM_FIXTURES) + "/curves/" + curve_name + ".curve.json";
  const RationalCurve input = parse_curve(parse_json_file(path), path);
  const MedialResult base = solve(load_curve(input, path));
  REQUIRE_FALSE(base.points.empty());
  for (const auto& t : transforms()) {
    const RationalCurve moved_curve = t.curve(input);
    const MedialResult moved = solve(load_curve(moved_curve, path));
    INFO(curve_name << " under " << t.name << " (" << base.mode << ")");
    CHECK(moved.points.size() == base.points.size());
    const double tolerance = relative_tolerance * moved.diagonal;
    for (const auto& p : base.points) {
      const Vec2 expected = t.point(p.center);
      const TransitionPoint* match = nullptr;
      for (const auto& q : moved.points)
        if (q.type == p.type && gsm::oracle::distance(q.center, expected) <= tolerance &&
            std::abs(q.radius - t.scale * p.radius) <= tolerance)
          match = &q;
      INFO("point " << gsm::oracle::describe(p));
      REQUIRE_MESSAGE(match != nullptr, "no transformed point within " << tolerance);
      CHECK(match->kind == p.kind);
      CHECK(match->role == p.role);
      CHECK(match->status == p.status);
      REQUIRE(match->feet.size() == p.feet.size());
      for (const auto& foot : p.feet) {
        const double u = t.parameter(foot.u, input);
        double nearest = INFINITY;
        for (const auto& g : match->feet) nearest = std::min(nearest, cyclic_distance(g.u, u, moved_curve));
        CHECK_MESSAGE(nearest <= 1e-9 * to_double(input.period()), "foot u " << foot.u << " maps to " << u);
      }
    }
  }
}

const char* const invariance_curves[] = {"ellipse-two-ends-one-sink", "dumbbell-neck-source", "star-five-arms-junctions",
                                         "nonuniform-knots-dumbbell", "knot-kink-ends-irregular-hexagon"};

}  // namespace

TEST_CASE("exact path: transition points are invariant under rigid motions, scaling, reversal and re-starting") {
  for (const char* name : invariance_curves)
    check_invariance(name, [](const LoadedCurve& c) { return solve_exact(c); }, 1e-14);
}

TEST_CASE("fast path: transition points are invariant under rigid motions, scaling, reversal and re-starting") {
  for (const char* name : invariance_curves)
    check_invariance(name, [](const LoadedCurve& c) { return solve_fast(c.fast_view()); }, 1e-9);
}
