#pragma once
// The exact checks a region needs beyond each curve's own: certified disjointness of two curves and the exact
// winding number of a curve around a rational point (which side of a curve another one lies on, once the two are
// known to be disjoint).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reference/numbers/rational.hpp"

namespace gsm {

// Why two curves are not disjoint: a proven crossing, or two pieces not separated at the precision cap; u_a, u_b
// are unit-frame parameters of the two curves there.
struct Contact {
  enum Kind { none, crossing, touching } kind = none;
  double u_a = 0, u_b = 0;
};

// Certified: kind none only when no point of curve `a` is a point of curve `b` (spans in one common unit frame).
Contact find_contact(const std::vector<RationalSpan>& a, const std::vector<RationalSpan>& b);

// The exact winding number of the closed curve around p (a ray to +x, signed crossings counted by exact Sturm
// root isolation), or nothing when p lies on the curve or the ray runs along a horizontal span.
std::optional<int> winding_number(const std::vector<RationalSpan>& spans, const std::array<Rational, 2>& p);

// An exact point of a curve: C at local parameter s of span j.
std::array<Rational, 2> point_on(const std::vector<RationalSpan>& spans, std::size_t j, const Rational& s);

}  // namespace gsm
