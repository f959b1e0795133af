#pragma once
// The exact path's medial-axis transition points: every answer is `certified` (proven by interval arithmetic
// under rigorous rounding, Krawczyk uniqueness and a maximality certificate) or `degenerate` with a reason.
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/core/explain_log.hpp"
#include "reference/certification/interval_solver.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct ExactOptions {
  int digits = 0;  // 0: enclosure width <= 1e-30 x diagonal; else width <= 10^-digits x diagonal
  ExplainLog* explain = nullptr;  // when set, candidates near explain->at are recorded with their outcome
  ExactLimits limits;             // budgets and precision caps; echoed in the result's "limits"
};

// All transition points of the medial axis of the region bounded by `curve` (validated, counter-clockwise).
// `stats`, when given, receives the solver's counters.
// Replaces every NaN/inf double of a point (center, radius, feet) by a finite representative: center the centroid of
// its finite foot points (else 0), radius their mean distance (else 0); a degenerate point's reason says so.
// solve_exact applies it to every point it returns.
void make_finite(TransitionPoint& p);

MedialResult solve_exact(const LoadedCurve& curve, const ExactOptions& options = {}, ExactStats* stats = nullptr);

// The same for a region (validated: outer curve counter-clockwise, holes clockwise, disjoint, nested once): end
// points on every curve, distance-critical points and junctions with feet on any curves, maximality against all of
// them; every foot names its `curve` (0 the outer curve, 1 + i holes[i]) and is given in that curve's input
// parameters. A region without holes is solve_exact of its outer curve, byte for byte.
MedialResult solve_exact(const LoadedRegion& region, const ExactOptions& options = {}, ExactStats* stats = nullptr);

}  // namespace gsm
