#pragma once
// The exact similarity between a curve as given and the unit frame both solvers work in: control points moved by
// the exact centre of their bounding box and divided by its largest extent (an exact rational), knots mapped
// affinely to 0, 1, ..., n on average spacing. Translated, scaled or re-knotted copies of a curve therefore have
// the very same unit curve, and only rotations change the numbers the solvers see. Interval and double arithmetic then see the same numbers whatever
// the input's position, size and knot scale, so every verdict is invariant under exact similarities; results are
// mapped back exactly (enclosures as rationals, rounded outward once, after the map).
#include <array>
#include <string>

#include "reference/core/fast_curve.hpp"
#include "reference/core/medial_result.hpp"
#include "reference/numbers/rational.hpp"

namespace gsm {

struct UnitFrame {
  // input point = centre + scale * unit point;  input parameter = t0 + step * unit parameter.
  std::array<Rational, 2> centre{Rational(0), Rational(0)};
  Rational scale = 1;
  Rational t0 = 0, step = 1;

  static UnitFrame of(const RationalCurve& input);

  std::array<Rational, 2> to_unit(const std::array<Rational, 2>& p) const;
  Rational parameter_to_unit(const Rational& u) const { return (u - t0) / step; }
  RationalCurve to_unit(const RationalCurve& input) const;
  // The power forms of to_unit(curve) from those of the curve: the local parameter s is unchanged, so only the
  // coefficients (translated and scaled) and the span ends (knot map) move. Equal to power_spans(to_unit(curve)).
  std::vector<RationalSpan> to_unit(const std::vector<RationalSpan>& spans) const;

  Vec2 point_to_input(const Vec2& p) const;
  Vec2 point_to_unit(const Vec2& p) const;
  double length_to_input(double r) const;
  double length_to_unit(double r) const;
  double parameter_to_input(double u) const;
  double parameter_to_unit(double u) const;

  // The maps of a result's doubles, coefficients rounded once from the exact ones (what the fast path is handed).
  ResultMap input_map() const;
  ResultMap unit_map() const;
  // Every double, enclosure (exactly, then outward to decimals) and edge sample of a result, unit -> input and back.
  MedialResult to_input(const MedialResult& unit) const;
  MedialResult to_unit(const MedialResult& input) const;

  // How far the curve lies from the origin relative to its size: max |centre coordinate| / scale (>= 0).
  double offset_ratio() const;
};

// Two certified points of one type with intersecting disk enclosures (centre and radius), or a point with two feet
// whose point enclosures intersect: a broken proof. Throws InternalError naming both; exact mode runs it on every
// result before output.
void require_distinct_certified(const MedialResult& result);

}  // namespace gsm
