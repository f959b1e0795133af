#pragma once
// Converts a periodic B-spline into per-span power forms by Cox-de Boor on polynomials in s.
// Generic in T so the exact path (mpq_class: exact coefficients) and the fast path (double) share one derivation.
#include <vector>

#include "reference/core/curve.hpp"

namespace gsm {

namespace detail {
template <class T>
std::vector<T> poly_add(const std::vector<T>& a, const std::vector<T>& b) {
  std::vector<T> r(std::max(a.size(), b.size()), T(0));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  return r;
}
// (c0 + c1 s) * a
template <class T>
std::vector<T> poly_mul_linear(const std::vector<T>& a, const T& c0, const T& c1) {
  std::vector<T> r(a.size() + 1, T(0));
  for (std::size_t i = 0; i < a.size(); ++i) {
    r[i] += c0 * a[i];
    r[i + 1] += c1 * a[i];
  }
  return r;
}

// Span j's power form from its basis polynomials: the sum of control points times basis.
template <class T>
PowerSpan<T> combine(const BSplineCurve<T>& curve, long j, const T& t0, const std::vector<std::vector<T>>& basis) {
  const int p = curve.degree;
  PowerSpan<T> span{t0, curve.knot(j + 1), {std::vector<T>(p + 1, T(0)), std::vector<T>(p + 1, T(0))}};
  for (int m = 0; m <= p; ++m) {
    const auto& P = curve.control(j - p + m);
    for (std::size_t c = 0; c < basis[m].size() && c <= static_cast<std::size_t>(p); ++c)
      for (int axis = 0; axis < 2; ++axis) span.coeff[axis][c] += P[axis] * basis[m][c];
  }
  return span;
}
}  // namespace detail

template <class T>
std::vector<PowerSpan<T>> power_spans(const BSplineCurve<T>& curve) {
  const int p = curve.degree;
  const long n = static_cast<long>(curve.span_count());
  std::vector<PowerSpan<T>> spans;
  spans.reserve(static_cast<std::size_t>(n));
  // The basis on a span depends only on its knots j-p+1..j+p in the local parameter: spans with the same local knots
  // (all of them, with uniform knots) share one derivation, which was most of the exact loading time on long curves.
  std::vector<T> local_knots, previous_local_knots;
  std::vector<std::vector<T>> basis;
  for (long j = 0; j < n; ++j) {
    const T t0 = curve.knot(j), h = curve.knot(j + 1) - t0;
    auto tau = [&](long k) -> T { return (curve.knot(k) - t0) / h; };  // knots in the local parameter s
    local_knots.clear();
    for (long k = j - p + 1; k <= j + p; ++k) local_knots.push_back(tau(k));
    if (j > 0 && local_knots == previous_local_knots) {
      spans.push_back(detail::combine(curve, j, t0, basis));
      continue;
    }
    std::swap(local_knots, previous_local_knots);
    // basis[k - (j - d)] = N_{k,d}(s) on this span for k = j-d..j.
    basis = {{T(1)}};
    for (int d = 1; d <= p; ++d) {
      std::vector<std::vector<T>> next(static_cast<std::size_t>(d + 1), std::vector<T>{T(0)});
      for (int m = 0; m <= d; ++m) {
        const long k = j - d + m;
        // (s - tau_k)/(tau_{k+d} - tau_k) N_{k,d-1}: N_{k,d-1} is basis[m-1] (zero outside k = j-d+1..j).
        if (m >= 1) {
          const T den = tau(k + d) - tau(k);
          next[m] = detail::poly_add(next[m], detail::poly_mul_linear(basis[m - 1], T(-tau(k) / den), T(T(1) / den)));
        }
        // (tau_{k+d+1} - s)/(tau_{k+d+1} - tau_{k+1}) N_{k+1,d-1}: basis[m] for k+1 <= j.
        if (m < d) {
          const T den = tau(k + d + 1) - tau(k + 1);
          next[m] = detail::poly_add(next[m], detail::poly_mul_linear(basis[m], T(tau(k + d + 1) / den), T(T(-1) / den)));
        }
      }
      basis = std::move(next);
    }
    spans.push_back(detail::combine(curve, j, t0, basis));
  }
  return spans;
}

}  // namespace gsm
