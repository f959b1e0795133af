// The subdivision driver (reference/certification/subdivision.hpp) on toy problems with known rational roots, its
// invariants checked independently of the driver by exact rational arithmetic:
//   CERTIFIED_ONE_ROOT      every certified root's K (rounded outward) and X hold exactly one true root;
//   EXCLUDED_NO_ROOT        every box a test or Krawczyk excluded holds no true root;
//   COMPLETE                every true root in the start box is certified or inside an undecided box;
//   BUDGET_NAMED            a search stopped by its box budget is undecided, names the budget and records the box;
//   EXACT_WIDTH_NAMED       a root the filter and MPFI cannot isolate (a double root) is undecided under the exact
//                           width's name, after the filter handed it to MPFI (counted in the explain log).
#include <doctest/doctest.h>

#include <type_traits>

#include <gmpxx.h>

#include <string>
#include <vector>

#include "reference/certification/subdivision.hpp"

using namespace gsm;

namespace {

// A box the driver reported to the problem's log, with its outcome.
struct Logged {
  std::vector<Ivl> w;
  ExplainOutcome outcome;
};

template <class I>
I constant(const Rational& q) {
  if constexpr (std::is_same_v<I, Ivl>) return ivl_of(q);
  else return I::of(q);
}

// Toy 1D: f(x) = prod (x - r_k) over the given rational roots (a root listed twice is a double root).
template <class I>
struct Point1 {
  Box<I, 1> W;
};
struct NoRootInValue {
  const std::vector<Rational>* roots;
  template <class I>
  Exclusion operator()(Point1<I>& b) const {
    I v(1.0);
    for (const Rational& r : *roots) v = v * (b.W[0] - constant<I>(r));
    return has_zero(v) ? Exclusion::undecided : Exclusion::equations;
  }
};
struct Polynomial1 {
  static constexpr int feet = 1, unknowns = 1, krawczyk_depth = 1;
  static constexpr double contraction = 0;
  static constexpr const char* stage = "toy search";
  const char* undecided_reason = "toy: root not isolated";
  const char* budget_reason = "toy: budget exhausted";
  std::vector<Rational> roots;
  std::tuple<NoRootInValue> tests;
  std::vector<Logged> logged;

  explicit Polynomial1(std::vector<Rational> r) : roots(std::move(r)), tests{NoRootInValue{&roots}} {}
  template <class I>
  using State = Point1<I>;
  template <class I>
  State<I> state(const Box<I, 1>& W) {
    return {W};
  }
  template <class I>
  bool krawczyk_ready(const State<I>&) const {
    return true;
  }
  template <class I>
  Box<I, 1> unknowns_box(const State<I>& b) const {
    return b.W;
  }
  template <class I>
  void system(const Box<I, 1>& X, Box<I, 1>& F, IMat<I, 1>* J) {
    using D = Dual<1, I>;
    D v(1.0);
    const D x = D::variable(X[0], 0);
    for (const Rational& r : roots) v = v * (x - constant<I>(r));
    F[0] = v.v;
    if (J) (*J)[0][0] = v.d[0];
  }
  template <class I>
  void log(const State<I>& b, ExplainOutcome o, const char*) {
    logged.push_back({{to_ivl(b.W[0])}, o});
  }
  const char* text(Exclusion) const { return "0 not in f(X)"; }
};

// Toy 2D, symmetric in its two unknowns like the foot systems: x + y = s, x y = p, roots (a, b) and (b, a).
template <class I>
struct Point2 {
  Box<I, 2> W;
};
struct Pair2 {
  static constexpr int feet = 2, unknowns = 2, krawczyk_depth = 1;
  static constexpr double contraction = 0;
  static constexpr const char* stage = "toy pair search";
  const char* undecided_reason = "toy: pair not isolated";
  const char* budget_reason = "toy: budget exhausted";
  Rational a, b;
  struct Equations {
    const Pair2* p;
    template <class I>
    Exclusion operator()(Point2<I>& s) const {
      Box<I, 2> F;
      p->values(s.W, F);
      return has_zero(F[0]) && has_zero(F[1]) ? Exclusion::undecided : Exclusion::equations;
    }
  };
  std::tuple<Equations> tests;
  std::vector<Logged> logged;

  Pair2(Rational x, Rational y) : a(std::move(x)), b(std::move(y)), tests{Equations{this}} {}
  template <class I>
  void values(const Box<I, 2>& X, Box<I, 2>& F) const {
    F = {X[0] + X[1] - constant<I>(a + b), X[0] * X[1] - constant<I>(a * b)};
  }
  template <class I>
  using State = Point2<I>;
  template <class I>
  State<I> state(const Box<I, 2>& W) {
    return {W};
  }
  template <class I>
  bool krawczyk_ready(const State<I>&) const {
    return true;
  }
  template <class I>
  Box<I, 2> unknowns_box(const State<I>& s) const {
    return s.W;
  }
  template <class I>
  void system(const Box<I, 2>& X, Box<I, 2>& F, IMat<I, 2>* J) {
    values(X, F);
    if (J) *J = {{{I(1.0), I(1.0)}, {X[1], X[0]}}};
  }
  template <class I>
  void log(const State<I>& s, ExplainOutcome o, const char*) {
    logged.push_back({{to_ivl(s.W[0]), to_ivl(s.W[1])}, o});
  }
  const char* text(Exclusion) const { return "0 not in F(X)"; }
};

bool holds(const Ivl& box, const Rational& x) { return Rational(lower(box)) <= x && x <= Rational(upper(box)); }
bool holds(const std::vector<Ivl>& box, const std::vector<Rational>& x) {
  for (std::size_t i = 0; i < box.size(); ++i)
    if (!holds(box[i], x[i])) return false;
  return true;
}
int roots_in(const std::vector<Ivl>& box, const std::vector<std::vector<Rational>>& roots) {
  int k = 0;
  for (const auto& r : roots) k += holds(box, r) ? 1 : 0;
  return k;
}
std::vector<Ivl> outward(const std::vector<Mp>& box) {
  std::vector<Ivl> v;
  for (const Mp& x : box) v.push_back(to_ivl(x));
  return v;
}
// Exact value of the toy polynomial at a double.
Rational value_at(const std::vector<Rational>& roots, double x) {
  Rational v = 1;
  for (const Rational& r : roots) v *= Rational(x) - r;
  return v;
}

const SubdivisionLimits toy_limits{{"toy_filter_width", 1e-6}, {"toy_exact_width", 1e-15}, {"toy_bits", 128},
                                   {"toy_undecided_boxes", 16}};

// Checks CERTIFIED_ONE_ROOT, EXCLUDED_NO_ROOT and COMPLETE for a search over `roots` (each a point).
void check_invariants(const SearchResult& out, const std::vector<Logged>& logged,
                      const std::vector<std::vector<Rational>>& roots) {
  for (const RootRecord& r : out.roots) {
    CHECK(roots_in(r.K_out, roots) == 1);
    CHECK(roots_in(outward(r.X), roots) == 1);
  }
  int excluded = 0;
  for (const Logged& l : logged)
    if (l.outcome == ExplainOutcome::rejected) {
      ++excluded;
      CHECK(roots_in(l.w, roots) == 0);
    }
  CHECK(excluded > 0);
  for (const auto& root : roots) {
    bool found = false;
    for (const RootRecord& r : out.roots) found = found || holds(r.K_out, root);
    for (const DegenerateBox& d : out.degenerate) found = found || holds(d.w, root);
    CHECK(found);
  }
}

}  // namespace

TEST_CASE("subdivision CERTIFIED_ONE_ROOT, EXCLUDED_NO_ROOT, COMPLETE: three simple roots of a cubic") {
  const std::vector<Rational> roots{Rational(1, 3), Rational(1, 2), Rational(7, 10)};
  Polynomial1 problem(roots);
  ExactStats stats;
  ExplainLog log;
  SearchResult out;
  Subdivision<Polynomial1> driver(problem, toy_limits, SpanLayout::of({1000}), stats, &log, out);
  Budget budget{"toy_boxes", 10000};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0)}, 0, {}, budget);
  CHECK(o.verdict == Verdict::certified);
  CHECK(o.stopped_by == nullptr);
  CHECK(out.degenerate.empty());
  REQUIRE(out.roots.size() == 3);
  check_invariants(out, problem.logged, {{roots[0]}, {roots[1]}, {roots[2]}});
  // Independently of the known roots: the cubic changes sign across each certified K.
  for (const RootRecord& r : out.roots)
    CHECK(sgn(value_at(roots, lower(r.K_out[0]))) * sgn(value_at(roots, upper(r.K_out[0]))) < 0);
  CHECK(stats.krawczyk_proofs >= 3);
  CHECK(stats.mpfi_fallbacks == 0);
}

TEST_CASE("subdivision EXCLUDED_NO_ROOT: a box without roots is excluded, no root and nothing undecided") {
  Polynomial1 problem({Rational(5, 2), Rational(-3, 7)});
  ExactStats stats;
  ExplainLog log;
  SearchResult out;
  Subdivision<Polynomial1> driver(problem, toy_limits, SpanLayout::of({1000}), stats, &log, out);
  Budget budget{"toy_boxes", 10000};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0)}, 0, {}, budget);
  CHECK(o.verdict == Verdict::excluded);
  CHECK(out.roots.empty());
  CHECK(out.degenerate.empty());
  check_invariants(out, problem.logged, {});
}

TEST_CASE("subdivision CERTIFIED_ONE_ROOT in 2D: a symmetric system, its mirror root removed by the order test") {
  const Rational a(1, 3), b(3, 5);
  Pair2 problem(a, b);
  ExactStats stats;
  ExplainLog log;
  SearchResult out;
  Subdivision<Pair2> driver(problem, toy_limits, SpanLayout::of({1000}), stats, &log, out);
  Budget budget{"toy_boxes", 100000};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0), Ivl(0.0, 1.0)}, 0, {true}, budget);
  CHECK(o.verdict == Verdict::certified);
  CHECK(out.degenerate.empty());
  REQUIRE(out.roots.size() == 1);
  CHECK(holds(out.roots[0].K_out, {a, b}));
  check_invariants(out, problem.logged, {{a, b}});
  // The mirror root is no wanted root (the order test drops boxes below the diagonal) but is a root: no test may
  // exclude a box holding it, and no certified box holds both.
  for (const Logged& l : problem.logged)
    if (l.outcome == ExplainOutcome::rejected) CHECK(!holds(l.w, {b, a}));
  for (const RootRecord& r : out.roots) CHECK(roots_in(r.K_out, {{a, b}, {b, a}}) == 1);
  CHECK(stats.excluded_order > 0);
}

TEST_CASE("subdivision BUDGET_NAMED: budget exhaustion is undecided under the budget's name, the start box kept") {
  const std::vector<Rational> roots{Rational(1, 3), Rational(1, 2), Rational(7, 10)};
  Polynomial1 problem(roots);
  ExactStats stats;
  SearchResult out;
  Subdivision<Polynomial1> driver(problem, toy_limits, SpanLayout::of({1000}), stats, nullptr, out);
  Budget budget{"toy_boxes", 5};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0)}, 0, {}, budget);
  CHECK(o.verdict == Verdict::undecided);
  REQUIRE(o.stopped_by != nullptr);
  CHECK(std::string(o.stopped_by) == "toy_boxes");
  REQUIRE(out.degenerate.size() == 1);
  CHECK(std::string(out.degenerate[0].limit) == "toy_boxes");
  CHECK(out.degenerate[0].reason == problem.budget_reason);
  CHECK(lower(out.degenerate[0].w[0]) == 0.0);
  CHECK(upper(out.degenerate[0].w[0]) == 1.0);
}

TEST_CASE("subdivision EXACT_WIDTH_NAMED: a double root is undecided under the exact width after the MPFI stage") {
  const std::vector<Rational> roots{Rational(1, 3), Rational(1, 3), Rational(7, 10)};
  Polynomial1 problem(roots);
  ExactStats stats;
  ExplainLog log;
  SearchResult out;
  Subdivision<Polynomial1> driver(problem, toy_limits, SpanLayout::of({1000}), stats, &log, out);
  Budget budget{"toy_boxes", 100000};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0)}, 0, {}, budget);
  CHECK(o.verdict == Verdict::undecided);
  CHECK(o.stopped_by == nullptr);  // the search ran to its end; the double root's boxes are recorded
  REQUIRE(!out.degenerate.empty());
  bool holds_double_root = false;
  for (const DegenerateBox& d : out.degenerate) {
    CHECK(std::string(d.limit) == "toy_exact_width");
    CHECK(d.reason == problem.undecided_reason);
    holds_double_root = holds_double_root || holds(d.w[0], Rational(1, 3));
  }
  CHECK(holds_double_root);
  REQUIRE(out.roots.size() == 1);  // the simple root 7/10
  CHECK(holds(out.roots[0].K_out[0], Rational(7, 10)));
  CHECK(stats.mpfi_fallbacks >= 1);
  CHECK(log.counters["toy search: double filter undecided at toy_filter_width, box handed to MPFI"] >= 1);
  CHECK(log.counters["toy search: undecided by MPFI at toy_exact_width"] >= 1);
  CHECK(format_explain(log).find("undecided by MPFI at toy_exact_width") != std::string::npos);
  check_invariants(out, problem.logged, {{Rational(1, 3)}, {Rational(7, 10)}});
}

TEST_CASE("subdivision: the undecided-box limit stops a search under its name") {
  const std::vector<Rational> roots{Rational(1, 3), Rational(1, 3)};
  Polynomial1 problem(roots);
  ExactStats stats;
  SearchResult out;
  SubdivisionLimits limits = toy_limits;
  limits.undecided_boxes.value = 0;
  Subdivision<Polynomial1> driver(problem, limits, SpanLayout::of({1000}), stats, nullptr, out);
  Budget budget{"toy_boxes", 100000};
  const UpwardRounding upward;  // as the solvers: interval arithmetic only under upward rounding
  const SearchOutcome o = driver.search({Ivl(0.0, 1.0)}, 0, {}, budget);
  CHECK(o.verdict == Verdict::undecided);
  REQUIRE(o.stopped_by != nullptr);
  CHECK(std::string(o.stopped_by) == "toy_undecided_boxes");
  REQUIRE(!out.degenerate.empty());
  CHECK(std::string(out.degenerate.back().limit) == "toy_undecided_boxes");
}

TEST_CASE("subdivision limits carry the names of ExactLimits, as the output's \"limits\" lists them") {
  const ExactLimits l;
  CHECK(std::string(named(l, l.dc_double_cap).name) == "dc_double_cap");
  CHECK(std::string(named(l, l.junction_degenerate_boxes).name) == "junction_degenerate_boxes");
  CHECK(std::string(named_budget(l, l.junction_boxes_per_late_triple).limit) == "junction_boxes_per_late_triple");
  CHECK(named_budget(l, l.dc_boxes_per_pair).left == l.dc_boxes_per_pair);
}
