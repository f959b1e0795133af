#include "reference/input/curve_input.hpp"

#include <array>
#include <cmath>

#include "reference/core/bspline_spans.hpp"
#include "reference/core/input_error.hpp"
#include "reference/numbers/interval.hpp"
#include "reference/numbers/qpoly.hpp"
#include "reference/input/simplicity.hpp"

namespace gsm {

namespace {

[[noreturn]] void refuse(const std::string& origin, const std::string& what) { throw InputError(origin + ": " + what); }

// A JSON number (exact decimal) or a string "p/q"; it must also be finite once rounded to double.
Rational coordinate(const JsonValue& v, const std::string& origin, const std::string& field) {
  Rational q;
  const bool ok = (v.is_number() && parse_rational(v.text, false, q)) || (v.is_string() && parse_rational(v.text, true, q));
  if (!ok) {
    const std::string shown = v.is_string() ? "\"" + v.text + "\"" : v.is_number() ? v.text : "a non-number";
    refuse(origin, field + ": " + shown + " is not a finite number (a JSON number or a string \"p/q\")");
  }
  if (!std::isfinite(to_double(q))) refuse(origin, field + ": " + v.text + " is beyond double range");
  return q;
}

QPoly poly(const std::vector<Rational>& c) { return QPoly(c); }

// A span's coefficients as mpq_get_d gives them (truncated: each value lies within an ulp of it on either side, see
// within_an_ulp); false when one is not finite.
bool near_coefficients(const RationalSpan& span, std::array<std::vector<double>, 2>& near) {
  for (int a = 0; a < 2; ++a)
    for (const Rational& q : span.coeff[a]) {
      near[a].push_back(q.get_d());
      if (!std::isfinite(near[a].back())) return false;
    }
  return true;
}
// Under upward rounding.
Ivl within_an_ulp(double d) { return Ivl(std::nextafter(d, -INFINITY), std::nextafter(d, INFINITY)); }

// Whether the span provably moves on all of [0, 1]: on each of 8 parts, the interval enclosure of x' or of y'
// (Horner under upward rounding) excludes zero. Else the exact test decides.
bool moves_throughout(const RationalSpan& span) {
  std::array<std::vector<double>, 2> near;
  if (!near_coefficients(span, near)) return false;
  const UpwardRounding upward;
  constexpr int parts = 8;
  for (int k = 0; k < parts; ++k) {
    const Ivl s(static_cast<double>(k) / parts, static_cast<double>(k + 1) / parts);
    bool moving = false;
    for (int a = 0; a < 2 && !moving; ++a) {
      Ivl derivative(0);
      for (std::size_t i = near[a].size(); i-- > 1;)
        derivative = derivative * s + Ivl(static_cast<double>(i)) * within_an_ulp(near[a][i]);
      moving = derivative.inf() > 0 || derivative.sup() < 0;
    }
    if (!moving) return false;
  }
  return true;
}

}  // namespace

RationalCurve parse_curve(const JsonValue& doc, const std::string& origin) {
  if (!doc.is_object()) refuse(origin, "not a JSON object (expected a gsm.curve/1 document)");
  const JsonValue* schema = doc.find("schema");
  if (!schema) refuse(origin, "schema: missing (expected \"gsm.curve/1\")");
  if (!schema->is_string() || schema->text != "gsm.curve/1")
    refuse(origin, "schema: expected \"gsm.curve/1\", found " + (schema->is_string() ? "\"" + schema->text + "\"" : "a non-string"));
  return parse_curve_fields(doc, origin);
}

RationalCurve parse_curve_fields(const JsonValue& doc, const std::string& origin) {
  if (!doc.is_object()) refuse(origin, "not a JSON object (expected a curve: degree, control_points, knots)");
  RationalCurve curve;
  const JsonValue* degree = doc.find("degree");
  if (!degree) refuse(origin, "degree: missing");
  Rational d;
  if (!degree->is_number() || !parse_rational(degree->text, false, d) || d.get_den() != 1)
    refuse(origin, "degree: " + degree->text + " is not an integer");
  if (d < 2) refuse(origin, "degree: " + degree->text + " is below 2");
  if (d > 12) refuse(origin, "degree: " + degree->text + " is above the supported maximum 12");
  curve.degree = static_cast<int>(d.get_num().get_si());

  const JsonValue* points = doc.find("control_points");
  if (!points) refuse(origin, "control_points: missing");
  if (!points->is_array()) refuse(origin, "control_points: not an array");
  for (std::size_t i = 0; i < points->items.size(); ++i) {
    const JsonValue& pt = points->items[i];
    const std::string field = "control_points[" + std::to_string(i) + "]";
    if (!pt.is_array() || pt.items.size() != 2) refuse(origin, field + ": not a pair [x, y]");
    curve.control_points.push_back(
        {coordinate(pt.items[0], origin, field + "[0]"), coordinate(pt.items[1], origin, field + "[1]")});
  }
  const std::size_t n = curve.control_points.size();
  if (n < static_cast<std::size_t>(curve.degree) + 1)
    refuse(origin, "control_points: " + std::to_string(n) + " points; degree " + std::to_string(curve.degree) +
                       " needs at least " + std::to_string(curve.degree + 1));

  if (const JsonValue* knots = doc.find("knots")) {
    if (!knots->is_array()) refuse(origin, "knots: not an array");
    if (knots->items.size() != n + 1)
      refuse(origin, "knots: " + std::to_string(knots->items.size()) + " values; " + std::to_string(n) +
                         " control points need " + std::to_string(n + 1));
    for (std::size_t i = 0; i < knots->items.size(); ++i) {
      const std::string field = "knots[" + std::to_string(i) + "]";
      curve.knots.push_back(coordinate(knots->items[i], origin, field));
      if (i > 0 && !(curve.knots[i] > curve.knots[i - 1]))
        refuse(origin, field + ": " + knots->items[i].text + " is not greater than knots[" + std::to_string(i - 1) +
                           "] (knots must be strictly increasing)");
    }
  } else {
    for (std::size_t i = 0; i <= n; ++i) curve.knots.push_back(Rational(static_cast<long>(i)));
  }
  return curve;
}

Rational signed_area(const std::vector<RationalSpan>& spans) {
  // Green: A = 1/2 ∮ (x y' - y x') ds, integrated exactly per span over s in [0, 1].
  Rational twice_area = 0;
  for (const auto& span : spans) {
    const QPoly x = poly(span.coeff[0]), y = poly(span.coeff[1]);
    const QPoly integrand = x * y.derivative() - y * x.derivative();
    for (std::size_t k = 0; k < integrand.c.size(); ++k) twice_area += integrand.c[k] / Rational(static_cast<long>(k + 1));
  }
  return twice_area / 2;
}

int signed_area_sign(const std::vector<RationalSpan>& spans) {
  std::vector<std::array<std::vector<double>, 2>> near(spans.size());
  bool finite = true;
  for (std::size_t k = 0; k < spans.size() && finite; ++k) finite = near_coefficients(spans[k], near[k]);
  if (finite) {
    const UpwardRounding upward;
    Ivl twice(0);
    // The integral over s in [0, 1] of x y' - y x', term by term: j (x_i y_j - y_i x_j) / (i + j).
    for (const auto& c : near)
      for (int a = 0; a < 2; ++a)
        for (std::size_t i = 0; i < c[a].size(); ++i)
          for (std::size_t j = 1; j < c[1 - a].size(); ++j) {
            const Ivl term = Ivl(static_cast<double>(j)) * within_an_ulp(c[a][i]) * within_an_ulp(c[1 - a][j]) /
                             Ivl(static_cast<double>(i + j));
            twice += a == 0 ? term : -term;
          }
    if (twice.inf() > 0) return 1;
    if (twice.sup() < 0) return -1;
  }
  return sign(signed_area(spans));
}

LoadedCurve load_curve(const JsonValue& doc, const std::string& origin) { return load_curve(parse_curve(doc, origin), origin); }

namespace {
BSplineCurve<double> rounded(const RationalCurve& c) {
  BSplineCurve<double> d;
  d.degree = c.degree;
  for (const auto& p : c.control_points) d.control_points.push_back({to_double(p[0]), to_double(p[1])});
  for (const auto& t : c.knots) d.knots.push_back(to_double(t));
  return d;
}
}  // namespace

LoadedCurve load_curve(RationalCurve input, const std::string& origin) {
  const UnitFrame own = UnitFrame::of(input);
  return load_curve(std::move(input), origin, CurvePlacement{own.centre, own.scale, false});
}

LoadedCurve load_curve(RationalCurve input, const std::string& origin, const CurvePlacement& placement) {
  LoadedCurve loaded;
  loaded.origin = origin;
  loaded.frame = UnitFrame::of(input);
  loaded.frame.centre = placement.centre;
  loaded.frame.scale = placement.scale;
  RationalCurve unit = loaded.frame.to_unit(input);
  std::vector<RationalSpan> spans = power_spans(input);
  // Zero area first: a curve along a line also stops where it turns, but "zero area" says more.
  loaded.area_sign = signed_area_sign(spans);
  if (loaded.area_sign == 0) refuse(origin, "the curve encloses zero area");

  for (std::size_t j = 0; j < spans.size(); ++j) {
    if (moves_throughout(spans[j])) continue;
    const QPoly dx = poly(spans[j].coeff[0]).derivative(), dy = poly(spans[j].coeff[1]).derivative();
    const QPoly common = monic_gcd(dx, dy);
    if (common.is_zero() || (common.degree() >= 1 && count_roots(common, 0, 1) > 0))
      refuse(origin, "zero speed on span " + std::to_string(j) + " (u in [" + spans[j].t0.get_str() + ", " +
                         spans[j].t1.get_str() + "]): the curve stops there (repeated control points do this)");
  }

  // Interval arithmetic in the unit frame: the verdict does not depend on where the curve lies or how large it is.
  std::vector<RationalSpan> unit_spans = loaded.frame.to_unit(spans);
  require_simple(unit_spans, origin, loaded.frame);

  loaded.reversed = placement.clockwise ? loaded.area_sign > 0 : loaded.area_sign < 0;
  loaded.reversal_sum = input.knots.front() + input.knots.back();
  if (loaded.reversed) {
    input = reversed_curve(input);
    unit = reversed_curve(unit);
    spans = power_spans(input);
    unit_spans = loaded.frame.to_unit(spans);
  }
  loaded.fast = rounded(input);
  for (std::size_t i = 1; i < loaded.fast.knots.size(); ++i)
    if (!(loaded.fast.knots[i] > loaded.fast.knots[i - 1]))
      refuse(origin, "knots: values " + std::to_string(i - 1) + " and " + std::to_string(i) +
                         " coincide once rounded to double (double-precision consumers could not use them)");
  loaded.diagonal = control_diagonal(loaded.fast);
  loaded.exact = std::move(input);
  loaded.spans = std::move(spans);
  loaded.unit_fast = rounded(unit);
  loaded.unit_diagonal = control_diagonal(loaded.unit_fast);
  loaded.unit_spans = std::move(unit_spans);
  loaded.unit_exact = std::move(unit);
  return loaded;
}

LoadedCurve LoadedCurve::unit_view() const {
  LoadedCurve u;
  u.origin = origin;
  u.exact = u.unit_exact = unit_exact;
  u.fast = u.unit_fast = unit_fast;
  u.spans = u.unit_spans = unit_spans;
  u.reversed = reversed;
  u.reversal_sum = unit_exact.knots.front() + unit_exact.knots.back();
  u.area_sign = area_sign;  // the input's orientation
  u.diagonal = u.unit_diagonal = unit_diagonal;
  return u;
}

FastCurve LoadedCurve::fast_view() const {
  FastCurve f;
  f.origin = origin;
  f.oriented = fast;
  f.reversed = reversed;
  f.reversal_sum = to_double(reversal_sum);
  f.diagonal = diagonal;
  f.unit_oriented = unit_fast;
  f.unit_reversal_sum = to_double(unit_exact.knots.front() + unit_exact.knots.back());
  f.unit_diagonal = unit_diagonal;
  f.to_input = frame.input_map();
  f.to_unit = frame.unit_map();
  f.offset_ratio = frame.offset_ratio();
  f.scale = to_double(frame.scale);
  return f;
}

LoadedCurve load_curve_file(const std::string& path) { return load_curve(parse_json_file(path), path); }

}  // namespace gsm
