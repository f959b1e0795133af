#pragma once
// The Krawczyk operator for square systems F: R^N -> R^N over interval boxes:
//   K(X) = m - Y F(m) + (I - Y J(X)) (X - m),   m a point of X, Y ~ inverse of mid J(X) (any real matrix).
// If K(X) is inside the interior of X, F has exactly one zero in X (and it lies in K(X)); if K(X) misses X,
// F has no zero in X. J(X) must enclose the Jacobians of F over X (for continuous piecewise-C1 F: of every
// piece), F(m) must enclose F at the point m. Rigour rests on the interval type I only; Y may be inaccurate.
#include <array>
#include <cmath>

#include "reference/numbers/interval.hpp"

namespace gsm {

template <class I, int N>
using Box = std::array<I, N>;
template <class I, int N>
using IMat = std::array<std::array<I, N>, N>;

// Plain double inverse by Gauss-Jordan with partial pivoting; false when (numerically) singular.
template <int N>
bool invert(std::array<std::array<double, N>, N> a, std::array<std::array<double, N>, N>& inv) {
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) inv[i][j] = i == j ? 1.0 : 0.0;
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    if (!(std::fabs(a[piv][c]) > 0) || !std::isfinite(a[piv][c])) return false;
    std::swap(a[c], a[piv]);
    std::swap(inv[c], inv[piv]);
    const double d = a[c][c];
    for (int j = 0; j < N; ++j) {
      a[c][j] /= d;
      inv[c][j] /= d;
    }
    for (int r = 0; r < N; ++r)
      if (r != c) {
        const double f = a[r][c];
        if (f == 0) continue;
        for (int j = 0; j < N; ++j) {
          a[r][j] -= f * a[c][j];
          inv[r][j] -= f * inv[c][j];
        }
      }
  }
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      if (!std::isfinite(inv[i][j])) return false;
  return true;
}

enum class KStatus { proven, excluded, unknown };

template <class I, int N>
struct KResult {
  KStatus status = KStatus::unknown;
  Box<I, N> K;  // proven: encloses the unique zero; unknown: K(X) ∩ X (a valid contraction of X)
};

// eval(X, F, J): F = interval F over X (J == nullptr) or F and J over X.
template <class I, int N, class Eval>
KResult<I, N> krawczyk_step(const Box<I, N>& X, Eval&& eval) {
  KResult<I, N> res;
  res.K = X;
  Box<I, N> m, Fm;
  for (int i = 0; i < N; ++i) m[i] = mid_point(X[i]);
  IMat<I, N> J;
  Box<I, N> FX;
  eval(X, FX, &J);
  eval(m, Fm, static_cast<IMat<I, N>*>(nullptr));
  std::array<std::array<double, N>, N> Jm, Y;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) Jm[i][j] = mid(J[i][j]);
  if (!invert<N>(Jm, Y)) return res;
  Box<I, N> K;
  for (int i = 0; i < N; ++i) {
    I acc = m[i];
    for (int j = 0; j < N; ++j) acc = acc - I(Y[i][j]) * Fm[j];
    for (int j = 0; j < N; ++j) {
      I c(i == j ? 1.0 : 0.0);
      for (int k = 0; k < N; ++k) c = c - I(Y[i][k]) * J[k][j];
      acc = acc + c * (X[j] - m[j]);
    }
    K[i] = acc;
  }
  bool inside = true;
  for (int i = 0; i < N; ++i) {
    if (disjoint(K[i], X[i])) {
      res.status = KStatus::excluded;
      return res;
    }
    if (!strictly_inside(K[i], X[i])) inside = false;
  }
  if (inside) {
    res.status = KStatus::proven;
    res.K = K;
    return res;
  }
  for (int i = 0; i < N; ++i) {
    I c = X[i];
    intersect(K[i], X[i], c);
    res.K[i] = c;
  }
  return res;
}

}  // namespace gsm
