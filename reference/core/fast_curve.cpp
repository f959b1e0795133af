#include "reference/core/fast_curve.hpp"

namespace gsm {

MedialResult ResultMap::apply(const MedialResult& in) const {
  MedialResult out = in;
  out.diagonal = scale * in.diagonal;
  for (auto& p : out.points) {
    p.center = point(p.center);
    p.radius = scale * p.radius;
    for (auto& f : p.feet) {
      f.u = parameter(f.u);
      f.point = point(f.point);
    }
  }
  for (auto& edge : out.edges)
    for (auto& s : edge.samples) {
      const Vec2 c = point({s[0], s[1]});
      s = {c[0], c[1], scale * s[2], parameter(s[3]), parameter(s[4])};
    }
  return out;
}

FastCurve FastCurve::unit_view() const {
  FastCurve u;
  u.origin = origin;
  u.oriented = u.unit_oriented = unit_oriented;
  u.reversed = reversed;
  u.reversal_sum = u.unit_reversal_sum = unit_reversal_sum;
  u.diagonal = u.unit_diagonal = unit_diagonal;
  return u;
}

}  // namespace gsm
