#pragma once
// Medial curves traced between transition points (paper Eqs. 6-8), in double precision: along the bitangent
// locus F(u1, u2, r) = C(u1) + r N(u1) - C(u2) - r N(u2) = 0 by a pseudo-arclength predictor-corrector, from every
// branch of every transition point until it arrives at another one. The topology so found is independent of the
// exact path's boundary-walk construction, which is what lets the checker compare the two.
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

}  // namespace gsm
