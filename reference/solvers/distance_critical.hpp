#pragma once
// Distance-critical points (paper Eq. 3): u1 != u2 with <C(u1) - C(u2), C'(ui)> = 0, i = 1, 2, disk on the inside.
// Exhaustive interval subdivision over span pairs (the subdivision driver) with certified exclusion and Krawczyk
// proofs.
#include <utility>
#include <vector>

#include "reference/certification/subdivision.hpp"

namespace gsm {

// The DC system F(w1, w2) = (<C1 - C2, C_u(w1)>, <C1 - C2, C_u(w2)>) and its Jacobian, over a box.
template <class I>
void dc_system(const CurveTable<I>& tab, const Box<I, 2>& X, Box<I, 2>& F, IMat<I, 2>* J);

// Searches the given span pairs (a <= b) for distance-critical points whose disk is on the inside and not
// certainly non-maximal (maximality itself is certified later).
SearchResult find_distance_critical(SolverContext& ctx, const std::vector<std::pair<int, int>>& span_pairs);

}  // namespace gsm
