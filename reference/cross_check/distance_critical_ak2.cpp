// Distance-critical points by CGAL's Algebraic_kernel_d_2: for every span pair (a, b), a <= b, the two chord
// equations <C_a(s) - C_b(t), C_a'(s)> = 0 and <C_a(s) - C_b(t), C_b'(t)> = 0 in (s, t), solved exactly over the
// whole plane and restricted to the half-open unit square afterwards. Every pair is solved: nothing of the
// subdivision solver's pair pruning is shared. Which side of the curve the disk lies on is an exact sign at the
// solution; maximality is the subdivision solver's certificate (reference/maximality).
#include <CGAL/Algebraic_kernel_d_2.h>
#include <CGAL/Gmpz.h>

#include <algorithm>

#include "reference/cross_check/cross_check.hpp"
#include "reference/cross_check/integer_polynomials.hpp"
#include "reference/certification/maximality.hpp"

namespace gsm {

namespace {

using Kernel = CGAL::Algebraic_kernel_d_2<CGAL::Gmpz>;
using Poly1 = Kernel::Polynomial_1;
using Poly2 = Kernel::Polynomial_2;
using Point = Kernel::Algebraic_real_2;
using Bound = Kernel::Bound;

// Quadtree depth of the exclusion before Solve_2 (cells of 1/32 span).
constexpr int exclusion_depth = 5;

Rational to_rational(const Bound& b) { return Rational(b.mpq()); }

// A polynomial of s alone (the first variable) or of t alone (the second) as a bivariate one.
Poly2 in_s(const Poly1& p) { return Poly2(p); }
Poly2 in_t(const Poly1& p) {
  std::vector<Poly1> by_power_of_t;
  for (int k = 0; k <= p.degree(); ++k) by_power_of_t.push_back(Poly1(p[k]));
  return Poly2(by_power_of_t.begin(), by_power_of_t.end());
}

struct SpanPolys {
  std::array<Poly1, 2> position, tangent;  // x, y and x', y' in the span's local parameter
};

struct PairEquations {
  Poly2 chord_a, chord_b;        // the two chord equations
  Poly2 inner_a, inner_b;        // <C_b - C_a, N_a> and <C_a - C_b, N_b>, N = (-y', x'): > 0 on the inner side
};

PairEquations pair_equations(const SpanPolys& a, const SpanPolys& b) {
  PairEquations e;
  std::array<Poly2, 2> d;  // C_a(s) - C_b(t)
  for (int axis = 0; axis < 2; ++axis) d[axis] = in_s(a.position[axis]) - in_t(b.position[axis]);
  const Poly2 ax = in_s(a.tangent[0]), ay = in_s(a.tangent[1]), bx = in_t(b.tangent[0]), by = in_t(b.tangent[1]);
  e.chord_a = d[0] * ax + d[1] * ay;
  e.chord_b = d[0] * bx + d[1] * by;
  e.inner_a = d[0] * ay - d[1] * ax;  // <-(d), (-ay, ax)>
  e.inner_b = d[1] * bx - d[0] * by;  // <d, (-by, bx)>
  return e;
}

struct RationalRange {
  Rational lo, hi;
};
RationalRange operator+(const RationalRange& a, const RationalRange& b) { return {a.lo + b.lo, a.hi + b.hi}; }
RationalRange operator*(const RationalRange& a, const RationalRange& b) {
  const Rational p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
RationalRange horner(const Poly1& p, const RationalRange& x) {
  RationalRange r{0, 0};
  for (int k = p.degree(); k >= 0; --k) {
    const Rational c(mpz_class(p[k].mpz()));
    r = r * x + RationalRange{c, c};
  }
  return r;
}

RationalRange evaluate(const Poly2& f, const RationalRange& x, const RationalRange& y) {
  RationalRange value{0, 0};
  for (int k = f.degree(); k >= 0; --k) value = value * y + horner(f[k], x);
  return value;
}
bool certainly_nonzero(const RationalRange& v) { return v.lo > 0 || v.hi < 0; }

// Adjacent spans share a knot: there C_a(s) - C_b(t) = 0, a solution of both equations that is one point, not
// two feet (the half-open spans drop it afterwards). A cell holding it is excluded when the tangents of both
// pieces lie in one open half-plane cone (every pairwise dot product > 0): the chord is then an integral of
// such tangents, so <chord, C_a'(s)> != 0 everywhere in the cell but at the shared knot.
struct SharedKnot {
  bool present = false;
  Rational s, t;  // (1, 0) for b = a + 1, (0, 1) for the wrap-around pair (0, n - 1)
  const SpanPolys* a = nullptr;
  const SpanPolys* b = nullptr;
};

RationalRange hull(const RationalRange& p, const RationalRange& q) {
  return {std::min(p.lo, q.lo), std::max(p.hi, q.hi)};
}

bool one_tangent_cone(const SharedKnot& knot, const RationalRange& s, const RationalRange& t) {
  const RationalRange x = hull(horner(knot.a->tangent[0], s), horner(knot.b->tangent[0], t));
  const RationalRange y = hull(horner(knot.a->tangent[1], s), horner(knot.b->tangent[1], t));
  return (x * x + y * y).lo > 0;  // independent factors: a bound of <u, v> for every u, v in the box
}

// A certified exclusion before the costly Solve_2: true when, on every cell of a quadtree over the box, one of
// the two equations certainly has no zero (rational interval evaluation, exact), or the cell holds only the
// shared knot. Only work is saved: a pair it cannot exclude is solved whole.
bool no_solution_in(const Poly2& f, const Poly2& g, const SharedKnot& knot, const RationalRange& s,
                    const RationalRange& t, int depth) {
  if (certainly_nonzero(evaluate(f, s, t)) || certainly_nonzero(evaluate(g, s, t))) return true;
  const bool holds_knot = knot.present && s.lo <= knot.s && knot.s <= s.hi && t.lo <= knot.t && knot.t <= t.hi;
  if (holds_knot && one_tangent_cone(knot, s, t)) return true;
  if (depth == 0) return false;
  const Rational sm = (s.lo + s.hi) / 2, tm = (t.lo + t.hi) / 2;
  for (const RationalRange& sc : {RationalRange{s.lo, sm}, RationalRange{sm, s.hi}})
    for (const RationalRange& tc : {RationalRange{t.lo, tm}, RationalRange{tm, t.hi}})
      if (!no_solution_in(f, g, knot, sc, tc, depth - 1)) return false;
  return true;
}

// The exact sign of f at a solution. Not Sign_at_2: it evaluates the polynomial of the curve it constructs from f,
// which CGAL canonicalizes (a negative leading coefficient is flipped), so its sign can be that of -f. Here: zero
// exactly (Is_zero_at_2, unaffected by the sign), else f over ever narrower rational boxes of the solution.
int exact_sign(const Kernel& kernel, const Poly2& f, const Point& root) {
  if (kernel.is_zero_at_2_object()(f, root)) return 0;
  for (int bits = 32;; bits *= 2) {
    const auto x = kernel.approximate_absolute_x_2_object()(root, bits);
    const auto y = kernel.approximate_absolute_y_2_object()(root, bits);
    const RationalRange X{to_rational(x.first), to_rational(x.second)}, Y{to_rational(y.first), to_rational(y.second)};
    const RationalRange value = evaluate(f, X, Y);
    if (value.lo > 0) return 1;
    if (value.hi < 0) return -1;
  }
}

IsolatingInterval approximate(const std::pair<Bound, Bound>& b) { return {to_rational(b.first), to_rational(b.second)}; }

// The subdivision solver's checks on a distance-critical root, in the same order: the inner side (here an exact
// sign), then the maximality certificate on interval enclosures of the exact feet.
void decide(SolverContext& ctx, AlgebraicSolution& solution, int inner_a, int inner_b) {
  if (inner_a < 0 || inner_b < 0) {
    solution.verdict = AlgebraicVerdict::rejected;
    solution.reason = "disk on the outer side";
    return;
  }
  if (inner_a == 0 || inner_b == 0) {
    solution.verdict = AlgebraicVerdict::undecided;
    solution.reason = "chord tangent to the curve at a foot (zero-radius side test)";
    return;
  }
  // The disk's enclosure under upward rounding; the certificate opens its own scopes.
  std::vector<Ivl> feet;
  Ivl cx(0.0), cy(0.0), r2(0.0);
  {
    const UpwardRounding upward;
    for (const AlgebraicFoot& f : solution.feet)
      feet.push_back(Ivl(f.span) + Ivl(to_double_down(f.s.lo), to_double_up(f.s.hi)));
    const CurvePoint<Ivl> p = eval_point(ctx.ivl, feet[0]), q = eval_point(ctx.ivl, feet[1]);
    const Ivl half(0.5);
    cx = (p.x + q.x) * half;
    cy = (p.y + q.y) * half;
    r2 = (sqr(q.x - p.x) + sqr(q.y - p.y)) * Ivl(0.25);
  }
  const MaximalityResult m = certify_contact_disk(ctx, cx, cy, r2, feet);
  if (m.status == Maximality::certified) {
    solution.verdict = AlgebraicVerdict::maximal;
  } else if (m.status == Maximality::not_maximal) {
    solution.verdict = AlgebraicVerdict::rejected;
    solution.reason = "disk not maximal: " + m.reason;
  } else {
    solution.verdict = AlgebraicVerdict::undecided;
    solution.reason = m.reason;
  }
}

}  // namespace

AlgebraicSolutions algebraic_distance_critical(const LoadedCurve& unit, SolverContext& ctx) {
  const Kernel kernel;
  const mpz_class common = common_denominator(unit.spans);
  std::vector<SpanPolys> spans;
  for (const auto& span : unit.spans) {
    const auto xy = integer_coordinates(span, common);
    SpanPolys p;
    for (int axis = 0; axis < 2; ++axis) {
      p.position[axis] = Poly1(xy[axis].begin(), xy[axis].end());
      p.tangent[axis] = CGAL::differentiate(p.position[axis]);
    }
    spans.push_back(p);
  }
  const auto compare_x = kernel.compare_x_2_object();
  const auto compare_y = kernel.compare_y_2_object();
  const auto compare_1 = kernel.compare_1_object();
  // s - t. (Polynomial(0, 1) with int arguments would be the iterator-range constructor.)
  const std::vector<Poly1> s_minus_t_by_power{Poly1(CGAL::Gmpz(0), CGAL::Gmpz(1)), Poly1(CGAL::Gmpz(-1))};
  const Poly2 s_minus_t(s_minus_t_by_power.begin(), s_minus_t_by_power.end());
  AlgebraicSolutions out;
  const int n = static_cast<int>(spans.size());
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      const std::string pair_name = "span pair (" + std::to_string(a) + ", " + std::to_string(b) + ")";
      try {
        PairEquations e = pair_equations(spans[a], spans[b]);
        if (a == b) {
          // Both equations vanish on the diagonal s = t (C(s) - C(t) is a multiple of s - t): divide it out, so
          // only pairs of distinct feet remain (the quotients at s = t are |C'|^2 > 0: no diagonal root is left).
          e.chord_a = CGAL::integral_division(e.chord_a, s_minus_t);
          e.chord_b = CGAL::integral_division(e.chord_b, s_minus_t);
        }
        SharedKnot knot;  // a closed B-spline has n >= 3 spans: a pair shares at most one knot
        if (b == a + 1 || (a == 0 && b == n - 1))
          knot = {true, Rational(b == a + 1 ? 1 : 0), Rational(b == a + 1 ? 0 : 1), &spans[a], &spans[b]};
        if (no_solution_in(e.chord_a, e.chord_b, knot, {0, 1}, {0, 1}, exclusion_depth)) {
          ++out.pairs_excluded;
          continue;
        }
        ++out.pairs_solved;
        // Solve_2 wants square-free, coprime equations; a common factor is a curve of solutions (non-isolated).
        const Poly2 f = kernel.make_square_free_2_object()(e.chord_a);
        const Poly2 g = kernel.make_square_free_2_object()(e.chord_b);
        if (!kernel.is_coprime_2_object()(f, g)) {
          out.undecided_parts.push_back(pair_name + ": the chord equations share a factor (non-isolated solutions)");
          continue;
        }
        std::vector<std::pair<Point, unsigned>> roots;
        kernel.solve_2_object()(f, g, std::back_inserter(roots));
        for (const auto& [root, multiplicity] : roots) {
          // Spans are half-open [t_j, t_j+1): a foot on a knot belongs to the span it starts.
          if (compare_x(root, 0) == CGAL::SMALLER || compare_x(root, 1) != CGAL::SMALLER) continue;
          if (compare_y(root, 0) == CGAL::SMALLER || compare_y(root, 1) != CGAL::SMALLER) continue;
          if (a == b && compare_1(kernel.compute_x_2_object()(root), kernel.compute_y_2_object()(root)) != CGAL::SMALLER)
            continue;  // each unordered pair once
          AlgebraicSolution s;
          s.type = PointType::distance_critical;
          auto refine = [kernel, root](std::vector<AlgebraicFoot>& feet, int bits) {
            feet[0].s = approximate(kernel.approximate_absolute_x_2_object()(root, bits));
            feet[1].s = approximate(kernel.approximate_absolute_y_2_object()(root, bits));
          };
          s.feet = {{a, {}}, {b, {}}};
          refine(s.feet, 80);
          s.refine = refine;
          if (multiplicity > 1) {
            s.verdict = AlgebraicVerdict::undecided;
            s.reason = "multiple root of the chord equations (a contact of higher order)";
          } else {
            decide(ctx, s, exact_sign(kernel, e.inner_a, root), exact_sign(kernel, e.inner_b, root));
          }
          out.solutions.push_back(std::move(s));
        }
      } catch (const CGAL::Failure_exception& failure) {
        out.undecided_parts.push_back(pair_name + ": CGAL refused the system (" + failure.message() + ")");
      }
    }
  return out;
}

}  // namespace gsm
