#pragma once
// The one 2D vector of the double-precision code (results, fast path, tracing, mid-structure, fit, render): a plain
// array, so results and JSON hold it as it is, with the few operations all of them use.
#include <array>
#include <cmath>

namespace gsm {

using Vec2 = std::array<double, 2>;

inline Vec2 operator+(const Vec2& a, const Vec2& b) { return {a[0] + b[0], a[1] + b[1]}; }
inline Vec2 operator-(const Vec2& a, const Vec2& b) { return {a[0] - b[0], a[1] - b[1]}; }
inline Vec2 operator*(double s, const Vec2& a) { return {s * a[0], s * a[1]}; }
inline double dot(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }
inline double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
inline double norm(const Vec2& a) { return std::hypot(a[0], a[1]); }
inline Vec2 rot90(const Vec2& a) { return {-a[1], a[0]}; }  // counter-clockwise: the inward normal of a ccw curve

}  // namespace gsm
