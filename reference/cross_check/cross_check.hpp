#pragma once
// A second, independent exact solver for the end points and distance-critical points, built on CGAL's algebraic
// kernels, and its comparison with the subdivision solver's certified points (`gsm medial --cross-check`).
//  - end points: Algebraic_kernel_d_1 isolates every real root of each span's dκ/ds numerator (derived here with
//    CGAL's polynomial arithmetic, not with the subdivision's tables) and decides the one-sided signs at knots;
//  - distance-critical points: Algebraic_kernel_d_2 solves the two chord equations of every span pair exactly
//    (all pairs: no pruning shared with the subdivision search), the inner side is an exact sign at the solution;
//  - both then pass the same maximality certificate as the subdivision solver's points (reference/maximality).
// CGAL stays in the two .cpp files of the kernels: this header is free of it.
#include <functional>
#include <string>
#include <vector>

#include "reference/input/curve_input.hpp"
#include "reference/certification/interval_solver.hpp"
#include "reference/core/medial_result.hpp"
#include "reference/numbers/qpoly.hpp"

namespace gsm {

// What the algebraic solver concluded about one exact solution of its equations.
enum class AlgebraicVerdict {
  maximal,       // a transition point: on the inner side, maximality certified
  rejected,      // an exact solution that is not a transition point (not a curvature maximum, κ <= 0, outer side,
                 // or a disk proven not maximal)
  undecided,     // maximality not certified, or a configuration the subdivision also calls degenerate
};

// One foot of an algebraic solution: span index and the local parameter s in [0, 1] as an isolating interval
// (lo == hi: an exact rational, e.g. a knot).
struct AlgebraicFoot {
  int span = 0;
  IsolatingInterval s;
};

struct AlgebraicSolution {
  PointType type = PointType::end;
  std::vector<AlgebraicFoot> feet;
  AlgebraicVerdict verdict = AlgebraicVerdict::rejected;
  std::string reason;
  // Narrows every foot's isolating interval to width <= 2^-bits (the kernel's own refinement of the exact root).
  std::function<void(std::vector<AlgebraicFoot>&, int bits)> refine;
};

struct AlgebraicSolutions {
  std::vector<AlgebraicSolution> solutions;
  // Parts the kernel could not decide (e.g. a span pair whose chord equations share a factor: non-isolated
  // solutions); the comparison reports them and does not call them agreement.
  std::vector<std::string> undecided_parts;
  // Distance-critical search: span pairs excluded by exact interval bounds, and pairs handed to Solve_2.
  int pairs_excluded = 0, pairs_solved = 0;
};

// The unit-frame curve (LoadedCurve::unit_view) and a solver context built from its spans.
AlgebraicSolutions algebraic_end_points(const LoadedCurve& unit, SolverContext& ctx);
AlgebraicSolutions algebraic_distance_critical(const LoadedCurve& unit, SolverContext& ctx);

struct CrossCheckDifference {
  std::string type;    // "end" or "distance_critical"
  std::string what;    // e.g. "certified point without an algebraic solution in its enclosure"
  std::string id;      // the subdivision point's id, empty for an algebraic solution alone
  std::vector<double> feet_u;  // foot parameters in the input's parametrization
};

struct CrossCheckReport {
  bool end_agree = true, dc_agree = true;
  int end_compared = 0, dc_compared = 0;        // certified subdivision points compared
  int end_solutions = 0, dc_solutions = 0;      // algebraic solutions found (all verdicts)
  int pairs_excluded = 0, pairs_solved = 0;     // span pairs excluded by exact bounds / solved by Solve_2
  std::vector<CrossCheckDifference> differences;  // contradictions: any one makes the type "disagree"
  std::vector<CrossCheckDifference> undecided;    // neither side contradicted (degenerate, undecided maximality)
  bool agree() const { return end_agree && dc_agree; }
};

// Compares the subdivision solver's result (in the input's coordinates, as solve_exact returns it) with the
// algebraic solutions of the same curve. A certified point must contain exactly one algebraic solution in its
// foot enclosures (exact containment, decided by refining the algebraic root), and that solution must be
// maximal; every maximal algebraic solution must lie in a certified point or in a degenerate one's enclosure.
CrossCheckReport compare_with_algebraic(const LoadedCurve& curve, const MedialResult& subdivision,
                                        const AlgebraicSolutions& end_points, const AlgebraicSolutions& dc);

// Runs both algebraic solvers on the curve's unit frame and compares them with `subdivision`.
CrossCheckReport cross_check(const LoadedCurve& curve, const MedialResult& subdivision, const ExactLimits& limits);

// The gsm.medial/1 text with a "cross_check" member added: {"end": "agree"|"disagree", "distance_critical": ...,
// counts, "differences": [...], "undecided": [...]}.
std::string with_cross_check(const std::string& medial_json_text, const CrossCheckReport& report);

}  // namespace gsm
