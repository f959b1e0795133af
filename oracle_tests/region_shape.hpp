#pragma once
// A region with holes as the region tests build and transform it: exact control polygons per curve, written back to
// gsm.region/1 text, and evaluated in doubles here (not through the solvers' frames) for checks independent of them.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "reference/core/curve_eval.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm::testing {

using Point = std::array<Rational, 2>;
// A region as control polygons (degree 3): [0] the outer curve, then the holes; knots per curve (empty: 0, 1, ..., n).
struct Shape {
  std::vector<std::vector<Point>> curves;
  std::vector<std::vector<Rational>> knots;
};

// A gsm.region/1 file of degree-3 curves on uniform knots.
inline Shape read_shape_file(const std::string& path) {
  const JsonValue doc = parse_json_file(path);
  Shape s;
  auto read = [&](const JsonValue& curve) {
    REQUIRE(curve.find("degree")->text == "3");
    REQUIRE(curve.find("knots") == nullptr);
    std::vector<Point> pts;
    for (const auto& p : curve.find("control_points")->items) {
      Point q;
      for (std::size_t a = 0; a < 2; ++a) REQUIRE(parse_rational(p.items[a].text, false, q[a]));
      pts.push_back(q);
    }
    s.curves.push_back(pts);
  };
  read(*doc.find("outer"));
  for (const auto& h : doc.find("holes")->items) read(h);
  s.knots.resize(s.curves.size());
  return s;
}

inline std::string text(const Shape& s) {
  auto curve = [&](std::size_t k) {
    const std::vector<Point>& pts = s.curves[k];
    std::string t = R"({"degree": 3, "control_points": [)";
    for (std::size_t i = 0; i < pts.size(); ++i)
      t += (i ? ", " : "") + std::string("[\"") + pts[i][0].get_str() + "\", \"" + pts[i][1].get_str() + "\"]";
    t += "]";
    if (!s.knots[k].empty()) {
      t += R"(, "knots": [)";
      for (std::size_t i = 0; i < s.knots[k].size(); ++i) t += (i ? ", \"" : "\"") + s.knots[k][i].get_str() + "\"";
      t += "]";
    }
    return t + "}";
  };
  std::string t = R"({"schema": "gsm.region/1", "outer": )" + curve(0) + R"(, "holes": [)";
  for (std::size_t k = 1; k < s.curves.size(); ++k) t += (k > 1 ? ", " : "") + curve(k);
  return t + "]}";
}

// The input curves as doubles.
inline std::vector<CurveEvaluator> evaluators(const Shape& s) {
  std::vector<CurveEvaluator> out;
  for (std::size_t k = 0; k < s.curves.size(); ++k) {
    BSplineCurve<double> c;
    c.degree = 3;
    for (const auto& p : s.curves[k]) c.control_points.push_back({to_double(p[0]), to_double(p[1])});
    for (std::size_t i = 0; i <= s.curves[k].size(); ++i)
      c.knots.push_back(s.knots[k].empty() ? static_cast<double>(i) : to_double(s.knots[k][i]));
    out.emplace_back(c);
  }
  return out;
}

// Diagonal of the outer control polygon's bounding box.
inline double shape_size(const Shape& s) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& p : s.curves[0])
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], to_double(p[a])), hi[a] = std::max(hi[a], to_double(p[a]));
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
}

}  // namespace gsm::testing
