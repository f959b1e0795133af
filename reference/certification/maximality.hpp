#pragma once
// Maximality of a candidate disk: no point of the curve strictly inside, and the feet are the only contacts.
//  - Away from zones around the feet: |C(w) - c|^2 - r^2 > 0 certainly (interval subdivision, mean-value form).
//  - DC / junction feet: the zone is where d(u) = |C(u) - c|^2 is certainly strictly convex
//    (d'' = 2(|C_u|^2 + <C - c, C_uu>) > 0 for every c in the center enclosure); d'(foot) = 0 exactly, so the foot
//    is the only point of the zone at distance r.
//  - End points (osculating disk, contact of order >= 3): the zone is where the curvature is certainly strictly
//    increasing before the foot and strictly decreasing after it, with κ > 0 (exact Sturm counts on the κ'
//    numerator); by the Tait–Kneser theorem the osculating circles there are nested, so the arc lies outside the
//    osculating disk at the foot except at the foot.
#include <string>
#include <vector>

#include "reference/certification/interval_solver.hpp"
#include "reference/numbers/qpoly.hpp"

namespace gsm {

enum class Maximality { certified, not_maximal, undecided };

struct MaximalityResult {
  Maximality status = Maximality::undecided;
  std::string reason;  // for undecided
};

// Proves |C(w) - c|^2 > R2 for every w outside the zones (intervals of the global parameter, any shift).
MaximalityResult certify_outside(SolverContext& ctx, const Ivl& cx, const Ivl& cy, const Ivl& R2,
                                 const std::vector<Ivl>& zones);

// A convexity zone around a foot (global parameter interval `foot`) for centers in (cx, cy); false if none.
bool convex_zone(SolverContext& ctx, const Ivl& foot, const Ivl& cx, const Ivl& cy, Ivl& zone);

// Full check for a disk with the given feet (DC: 2, junction: 3).
MaximalityResult certify_contact_disk(SolverContext& ctx, const Ivl& cx, const Ivl& cy, const Ivl& R2,
                                      const std::vector<Ivl>& feet);

// The Tait–Kneser zone of an end point at local parameter s (isolating interval) of `span`, as exact global
// parameters [w_lo, w_hi]; false with a reason when the curvature monotonicity cannot be proven.
bool end_point_zone(const ExactTable& ex, int span, const IsolatingInterval& s, Rational& w_lo, Rational& w_hi,
                    std::string& reason);

}  // namespace gsm
