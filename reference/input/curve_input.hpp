#pragma once
// Reading and validating gsm.curve/1: every refusal is an InputError naming the file and the field or value.
#include <array>
#include <string>
#include <vector>

#include "reference/core/fast_curve.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/numbers/rational.hpp"
#include "reference/input/unit_frame.hpp"

namespace gsm {

struct LoadedCurve {
  std::string origin;         // file name, for messages
  RationalCurve exact;        // counter-clockwise (a region's hole: clockwise), reversed when the input was not
  BSplineCurve<double> fast;  // `exact` rounded to double: the fast path's input
  std::vector<RationalSpan> spans;  // power forms of `exact`
  bool reversed = false;
  Rational reversal_sum;  // t_0 + t_n: a parameter u of `exact` is (reversal_sum - u) in the input when reversed
  int area_sign = 0;      // sign of the input's signed area (-1: clockwise)
  double diagonal = 0;    // bounding-box diagonal of the control polygon

  // The same curve in the unit frame (see unit_frame.hpp), where both solvers work: `exact`, `spans` and `fast`
  // mapped by `frame` (input = frame applied to unit).
  UnitFrame frame;
  RationalCurve unit_exact;
  std::vector<RationalSpan> unit_spans;
  BSplineCurve<double> unit_fast;
  double unit_diagonal = 0;

  // The input curve's parameter for a parameter u of `exact`.
  Rational input_parameter(const Rational& u) const { return reversed ? reversal_sum - u : u; }
  // The curve in its unit frame as a curve of its own (identity frame): what the solvers are handed.
  LoadedCurve unit_view() const;
  // Its doubles: what the fast path (which knows no exact arithmetic) is handed.
  FastCurve fast_view() const;
};

// Parses the fields of a gsm.curve/1 document and checks everything that needs no geometry solver.
RationalCurve parse_curve(const JsonValue& document, const std::string& origin);
// The same without the schema field (a curve inside a gsm.region/1 document, where "schema" is optional).
RationalCurve parse_curve_fields(const JsonValue& document, const std::string& origin);
// parse_curve, then the exact geometric checks: zero speed, zero area, orientation, simplicity.
LoadedCurve load_curve(const JsonValue& document, const std::string& origin);
LoadedCurve load_curve(RationalCurve input, const std::string& origin);

// Where a curve of a region is solved: in the region's common unit frame (the outer curve's centre and scale; the
// knots map is each curve's own), oriented so that the region lies on its left (holes clockwise).
struct CurvePlacement {
  std::array<Rational, 2> centre;
  Rational scale;
  bool clockwise = false;
};
// load_curve with the frame's centre and scale and the orientation from `placement`.
LoadedCurve load_curve(RationalCurve input, const std::string& origin, const CurvePlacement& placement);
LoadedCurve load_curve_file(const std::string& path);

Rational signed_area(const std::vector<RationalSpan>& spans);
// Its sign, certified: by interval arithmetic when the enclosure excludes zero (every curve of real area), else exact.
int signed_area_sign(const std::vector<RationalSpan>& spans);

}  // namespace gsm
