#pragma once
// Medial curves traced between transition points (paper Eqs. 6-8), in double precision: along the bitangent
// locus F(u1, u2, r) = C_a(u1) + r N_a(u1) - C_b(u2) - r N_b(u2) = 0 (feet on curves a and b, the same curve or two
// of a region's) by a pseudo-arclength predictor-corrector, from every branch of every transition point until it
// arrives at another one. The topology so found is independent of the exact path's boundary-walk construction,
// which is what lets the checker compare the two.
#include <string>
#include <vector>

#include "reference/core/fast_curve.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct TraceOptions {
  double step = 1.0 / 300;      // target center displacement per step, relative to the diagonal
  double min_step = 1e-9;       // relative; below it the branch is given up as lost
  int max_steps = 200000;
};

struct TraceReport {
  int branches = 0;              // branches started (1 per end point foot, 2 per distance-critical point, 3 per junction)
  int arrived = 0;               // of them, those that reached another transition point
  int covered = 0;                // of the others, those whose medial curve was traced from its other end instead
  std::vector<std::string> lost;  // one line per branch that did not arrive
  bool complete() const { return arrived + covered == branches; }
};

// Replaces result.edges by the traced medial curves; samples [x, y, r, u1, u2] with feet in the input's
// parametrization. `result` holds the transition points (either path's) of `curve`.
TraceReport trace_medial_edges(const FastCurve& curve, MedialResult& result, const TraceOptions& options = {});

// The same for a region with holes (`result` its points in the input frame, every foot on its `curve`): traced in
// the shared unit frame, where N points into the region on every curve (the holes run clockwise), samples mapped
// back per curve; each edge's `curves` names the curves of u1 and u2. Branches leave a point between feet
// consecutive around its disk, so a region's medial curves between the same two points (around a hole) are told
// apart by the feet they leave from. With one curve this is the overload above on the outer curve's unit view.
TraceReport trace_medial_edges(const FastRegion& region, MedialResult& result, const TraceOptions& options = {});

}  // namespace gsm
