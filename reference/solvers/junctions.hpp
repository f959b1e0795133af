#pragma once
// Junctions (paper Eqs. 4-5): three feet w1 < w2 < w3 and a radius r with C(wi) + r N̂(wi) equal for all three.
// Square system in (w1, w2, w3, r): F = (f1 - f2, f1 - f3), f = C + r N̂ (N̂ the unit inward normal).
// Exhaustive 3D subdivision over span triples whose three span pairs each admit a maximal bitangent disk
// (a 2D pre-pass over span pairs), with certified exclusion and Krawczyk proofs in 4D.
#include <utility>
#include <vector>

#include "reference/solvers/distance_critical.hpp"

namespace gsm {

struct PairPass {
  static constexpr int depth = 4;
  static constexpr int cells = 1 << depth;  // each span cut into this many cells
  int n = 0;
  std::vector<char> admit;                      // n x n, symmetric
  std::vector<std::pair<int, int>> admitted;    // a <= b
  // For a <= b: surviving cell pairs, bit (ca * cells + cb) of live[a * n + b] (ca a cell of span a).
  std::vector<std::vector<char>> live;
  bool admits(int a, int b) const { return admit[static_cast<std::size_t>(a * n + b)] != 0; }
  bool cell_live(int a, int ca, int b, int cb) const {
    if (a > b) return cell_live(b, cb, a, ca);
    const auto& v = live[static_cast<std::size_t>(a * n + b)];
    if (v.empty()) return false;
    if (a == b && ca > cb) std::swap(ca, cb);
    return v[static_cast<std::size_t>(ca * cells + cb)] != 0;
  }
};

// Span pairs that may carry the two feet of a maximal inscribed bitangent disk (certified exclusion of the rest:
// no candidate disk, disk on the wrong side, radii seen from the two feet disjoint, or a sample point certainly
// inside every candidate disk), down to cells of 1/PairPass::cells span.
PairPass bitangent_pairs(SolverContext& ctx);

template <class I>
void junction_system(const CurveTable<I>& tab, const Box<I, 4>& X, Box<I, 4>& F, IMat<I, 4>* J);

SearchResult find_junctions(SolverContext& ctx, const PairPass& pairs);

// Second-order Taylor enclosures over the foot box Wi x Wj of the pair radii ρ_ij = |d|^2 / (2 <d, N̂_i>) (the
// circle tangent at foot i through foot j), ρ_ji and their difference, as the junction search uses them on nearly
// circular stretches. False for degree < 3 (radii not C1 across knots) or when a foot may lie behind the other's
// tangent line somewhere in the box.
template <class I>
struct PairRadiiForms {
  I rij, rji, difference;
};
template <class I>
bool pair_radii_second_order(const CurveTable<I>& tab, const I& Wi, const I& Wj, PairRadiiForms<I>& out);

}  // namespace gsm
