#pragma once
// The shared curve vocabulary of both paths: a closed (periodic) B-spline of schema gsm.curve/1.
// Templated on the number type: mpq_class on the exact path, double on the fast path.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gsm {

template <class T>
struct BSplineCurve {
  int degree = 3;
  std::vector<std::array<T, 2>> control_points;  // n points P_0..P_{n-1}, used periodically
  std::vector<T> knots;                          // n+1 strictly increasing knots t_0..t_n: n spans

  std::size_t span_count() const { return control_points.size(); }
  T period() const { return knots.back() - knots.front(); }
  // Periodic extension t_{i+n} = t_i + (t_n - t_0), for any integer i.
  T knot(long i) const {
    const long n = static_cast<long>(span_count());
    long q = i / n, r = i % n;
    if (r < 0) { r += n; --q; }
    return knots[static_cast<std::size_t>(r)] + T(q) * period();
  }
  const std::array<T, 2>& control(long i) const {
    const long n = static_cast<long>(span_count());
    return control_points[static_cast<std::size_t>(((i % n) + n) % n)];
  }
};

// Diagonal of the control polygon's bounding box: the size every relative tolerance of the project refers to.
inline double control_diagonal(const BSplineCurve<double>& c) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& p : c.control_points)
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
}

// The same curve traversed backwards over the same [t_0, t_n]: C'(t_0 + t_n - u) = C(u). Under u -> a - u the
// support [t_i, t_{i+p+1}) of N_i becomes that of N'_m, m = n-p-1-i.
template <class T>
BSplineCurve<T> reversed_curve(const BSplineCurve<T>& curve) {
  const long n = static_cast<long>(curve.span_count());
  const T a = curve.knots.front() + curve.knots.back();
  BSplineCurve<T> r;
  r.degree = curve.degree;
  for (long k = 0; k <= n; ++k) r.knots.push_back(a - curve.knots[static_cast<std::size_t>(n - k)]);
  for (long m = 0; m < n; ++m) r.control_points.push_back(curve.control(n - curve.degree - 1 - m));
  return r;
}

// One span [t0, t1) in power form over the local parameter s in [0, 1], u = t0 + s (t1 - t0):
// x(s) = sum_k x[k] s^k, y likewise; degree p coefficients each.
template <class T>
struct PowerSpan {
  T t0, t1;
  std::array<std::vector<T>, 2> coeff;
};

}  // namespace gsm
