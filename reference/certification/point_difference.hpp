#pragma once
// The system whose roots are the points two curves share (or one curve at two parameters): the search of a
// curve's own simplicity and of two curves' disjointness solve the same equations.
#include "reference/certification/interval_curve.hpp"
#include "reference/certification/krawczyk.hpp"

namespace gsm {

// F(w_a, w_b) = C_a(w_a) - C_b(w_b) over the box X, and its Jacobian when J is given.
template <class I>
void eval_point_difference(const CurveTable<I>& ta, const CurveTable<I>& tb, const Box<I, 2>& X, Box<I, 2>& F,
                           IMat<I, 2>* J) {
  if (!J) {
    I x1, y1, x2, y2;
    eval_position(ta, X[0], x1, y1);
    eval_position(tb, X[1], x2, y2);
    F = {x1 - x2, y1 - y2};
    return;
  }
  using D = Dual<2, I>;
  D x1, y1, x2, y2;
  eval_position(ta, D::variable(X[0], 0), x1, y1);
  eval_position(tb, D::variable(X[1], 1), x2, y2);
  const D fx = x1 - x2, fy = y1 - y2;
  F = {fx.v, fy.v};
  (*J)[0] = {fx.d[0], fx.d[1]};
  (*J)[1] = {fy.d[0], fy.d[1]};
}

}  // namespace gsm
