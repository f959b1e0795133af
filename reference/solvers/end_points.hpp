#pragma once
// End points of the medial axis: local maxima of curvature κ > 0, found exactly on each span's polynomial
// dκ/ds numerator and at knots from exact one-sided signs (paper Eq. 2 and the knot kinks it misses).
#include <string>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/numbers/qpoly.hpp"

namespace gsm {

struct EndPointCandidate {
  std::size_t span = 0;     // index into the spans; the foot is at local parameter s of that span
  IsolatingInterval s;      // exact rational [lo, hi] isolating the foot (lo == hi: exact, e.g. s = 0 or 1 on a knot)
  QPoly dkappa;             // square-free polynomial whose root s isolates (for refinement); zero when s is exact
  EndKind kind = EndKind::smooth;
  bool degenerate = false;  // e.g. degree 2: κ jumps at the knot
  std::string reason;
};

// Every local maximum of κ with κ > 0 on the closed curve, sorted by (span, s). Maximality of the osculating
// disk is not decided here.
std::vector<EndPointCandidate> end_point_candidates(const std::vector<RationalSpan>& spans);

// Narrows the candidate's isolating interval to width <= width (no-op when exact).
void refine(EndPointCandidate& candidate, const Rational& width);

}  // namespace gsm
