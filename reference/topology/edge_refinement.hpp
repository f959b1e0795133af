#pragma once
// High-precision refinement of traced medial-curve samples on the exact curve: for each sample, u1 is kept and
// (u2, r) solve C(u1) + r N(u1) = C(u2) + r N(u2) by Newton in MPFR (Boost.Multiprecision's mpfr_float_backend<48>) on
// the exact rational spans, so the written doubles are the correctly rounded values of a point of the true medial axis
// (to the precision below).
#include <cstddef>

#include "reference/input/curve_input.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct RefinementReport {
  std::size_t refined = 0;  // samples whose Newton iteration converged to the residual bound
  std::size_t kept = 0;     // samples left as traced (next to end points the system is singular)
};

// Refines every sample of every edge of `result` (feet in the input's parametrization) at 48 significant decimal
// digits (161 bits); the end samples, which are transition points, are left alone.
RefinementReport refine_edge_samples(const LoadedCurve& curve, MedialResult& result);

}  // namespace gsm
