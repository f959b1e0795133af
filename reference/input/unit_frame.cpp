#include "reference/input/unit_frame.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "reference/core/input_error.hpp"

namespace gsm {

namespace {

// An estimate of floor(log10 |q|) for q != 0, within one.
long decimal_exponent(const Rational& q) {
  return static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 10)) - static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 10));
}

std::optional<Rational> exact_value(const std::string& text) {
  Rational q;
  if (parse_rational(text, false, q)) return q;
  return std::nullopt;
}

// [lo, hi] -> offset + scale [lo, hi] (scale > 0) exactly, then outward to decimals with enough digits that the
// rounding adds at most about 1% of the mapped width.
DecimalInterval map_interval(const DecimalInterval& d, const Rational& offset, const Rational& scale) {
  const auto lo = exact_value(d.lo), hi = exact_value(d.hi);
  if (!lo || !hi) return d;  // "inf": unchanged by any such map
  const Rational a = offset + scale * *lo, b = offset + scale * *hi;
  const Rational magnitude = std::max(abs(a), abs(b));
  if (magnitude == 0) return {"0", "0"};
  const Rational w = b - a;
  const long digits = w > 0 ? decimal_exponent(magnitude) - decimal_exponent(w) + 4
                            : 45 + std::max(0L, decimal_exponent(magnitude) - decimal_exponent(scale));
  const int d10 = static_cast<int>(std::clamp(digits, 17L, 2000L));
  return {to_decimal_down(a, d10), to_decimal_up(b, d10)};
}

struct AffineMaps {  // x -> offset + scale x per quantity
  std::array<Rational, 2> point_offset;
  Rational point_scale, parameter_offset, parameter_scale;
};

ResultMap rounded(const AffineMaps& m) {
  return {{to_double(m.point_offset[0]), to_double(m.point_offset[1])}, to_double(m.point_scale),
          to_double(m.parameter_offset), to_double(m.parameter_scale)};
}

AffineMaps input_maps(const UnitFrame& f) { return {f.centre, f.scale, f.t0, f.step}; }
AffineMaps unit_maps(const UnitFrame& f) {
  const Rational s = 1 / f.scale;
  return {{-f.centre[0] * s, -f.centre[1] * s}, s, -f.t0 / f.step, 1 / f.step};
}

// The doubles through the rounded map (as the fast path maps them), the enclosures exactly.
MedialResult apply(const MedialResult& in, const AffineMaps& m) {
  MedialResult out = rounded(m).apply(in);
  for (auto& p : out.points) {
    if (!p.enclosure) continue;
    Enclosure& e = *p.enclosure;
    for (int a = 0; a < 2; ++a) e.center[a] = map_interval(e.center[a], m.point_offset[a], m.point_scale);
    e.radius = map_interval(e.radius, Rational(0), m.point_scale);
    for (auto& f : e.feet) {
      f.u = map_interval(f.u, m.parameter_offset, m.parameter_scale);
      for (int a = 0; a < 2; ++a) f.point[a] = map_interval(f.point[a], m.point_offset[a], m.point_scale);
    }
  }
  return out;
}

struct RationalBox {
  Rational lo, hi;
};
std::optional<RationalBox> box(const DecimalInterval& d) {
  const auto lo = exact_value(d.lo), hi = exact_value(d.hi);
  if (!lo || !hi) return std::nullopt;
  return RationalBox{*lo, *hi};
}
bool meet(const std::optional<RationalBox>& a, const std::optional<RationalBox>& b) {
  return !a || !b || (a->lo <= b->hi && b->lo <= a->hi);  // an unbounded side meets everything
}

}  // namespace

UnitFrame UnitFrame::of(const RationalCurve& input) {
  UnitFrame f;
  std::array<Rational, 2> lo = input.control_points.front(), hi = lo;
  for (const auto& p : input.control_points)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  for (int a = 0; a < 2; ++a) f.centre[a] = (lo[a] + hi[a]) / 2;
  const Rational extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  f.scale = extent > 0 ? extent : Rational(1);  // a degenerate polygon is refused later, by its zero area
  f.t0 = input.knots.front();
  f.step = input.period() / Rational(static_cast<long>(input.span_count()));
  return f;
}

std::array<Rational, 2> UnitFrame::to_unit(const std::array<Rational, 2>& p) const {
  return {(p[0] - centre[0]) / scale, (p[1] - centre[1]) / scale};
}

RationalCurve UnitFrame::to_unit(const RationalCurve& input) const {
  RationalCurve unit;
  unit.degree = input.degree;
  for (const auto& p : input.control_points) unit.control_points.push_back(to_unit(p));
  for (const auto& t : input.knots) unit.knots.push_back(parameter_to_unit(t));
  return unit;
}

std::vector<RationalSpan> UnitFrame::to_unit(const std::vector<RationalSpan>& spans) const {
  std::vector<RationalSpan> unit = spans;
  for (auto& s : unit) {
    s.t0 = parameter_to_unit(s.t0);
    s.t1 = parameter_to_unit(s.t1);
    for (int a = 0; a < 2; ++a) {
      for (auto& c : s.coeff[a]) c /= scale;
      if (!s.coeff[a].empty()) s.coeff[a][0] -= centre[a] / scale;
    }
  }
  return unit;
}

Vec2 UnitFrame::point_to_input(const Vec2& p) const {
  const double s = to_double(scale);
  return {to_double(centre[0]) + s * p[0], to_double(centre[1]) + s * p[1]};
}
Vec2 UnitFrame::point_to_unit(const Vec2& p) const {
  const double s = to_double(scale);
  return {(p[0] - to_double(centre[0])) / s, (p[1] - to_double(centre[1])) / s};
}
double UnitFrame::length_to_input(double r) const { return r * to_double(scale); }
double UnitFrame::length_to_unit(double r) const { return r / to_double(scale); }
double UnitFrame::parameter_to_input(double u) const { return to_double(t0) + to_double(step) * u; }
double UnitFrame::parameter_to_unit(double u) const { return (u - to_double(t0)) / to_double(step); }

ResultMap UnitFrame::input_map() const { return rounded(input_maps(*this)); }
ResultMap UnitFrame::unit_map() const { return rounded(unit_maps(*this)); }
MedialResult UnitFrame::to_input(const MedialResult& unit) const { return apply(unit, input_maps(*this)); }
MedialResult UnitFrame::to_unit(const MedialResult& input) const { return apply(input, unit_maps(*this)); }

double UnitFrame::offset_ratio() const {
  return to_double(std::max(Rational(abs(centre[0])), Rational(abs(centre[1]))) / scale);
}

void require_distinct_certified(const MedialResult& result) {
  struct Disk {
    const TransitionPoint* point;
    std::optional<RationalBox> x, y, r;
  };
  std::vector<Disk> disks;
  for (const auto& p : result.points) {
    if (p.status != Status::certified || !p.enclosure) continue;
    const Enclosure& e = *p.enclosure;
    disks.push_back({&p, box(e.center[0]), box(e.center[1]), box(e.radius)});
    for (std::size_t i = 0; i < e.feet.size(); ++i)
      for (std::size_t j = i + 1; j < e.feet.size(); ++j)
        if (meet(box(e.feet[i].point[0]), box(e.feet[j].point[0])) &&
            meet(box(e.feet[i].point[1]), box(e.feet[j].point[1])))
          throw InternalError("certified point " + p.id + ": feet " + std::to_string(i) + " and " +
                              std::to_string(j) + " have intersecting enclosures (a broken proof, not a result)");
  }
  for (std::size_t i = 0; i < disks.size(); ++i)
    for (std::size_t j = i + 1; j < disks.size(); ++j) {
      const Disk &a = disks[i], &b = disks[j];
      if (a.point->type == b.point->type && meet(a.x, b.x) && meet(a.y, b.y) && meet(a.r, b.r))
        throw InternalError("certified points " + a.point->id + " and " + b.point->id +
                            " have intersecting enclosures: one transition point certified twice (a broken proof, "
                            "not a result)");
    }
}

}  // namespace gsm
