#pragma once
// GENERAL INFO
// The one branch-and-bound of the exact solver: a box queue over D foot parameters, the problem's exclusion tests
// in order, a Krawczyk step on the problem's square system of N unknowns (the feet first, then e.g. the radius),
// bisection, and the filter -> exact fallback: every box is searched in double intervals (Ivl, the filter); a box
// the filter leaves undecided at the filter width is searched again, with every test, in MPFI (Mp at exact_bits, the
// exact stage); a box MPFI leaves undecided at the exact width is recorded undecided with the name of that limit.
// The distance-critical search (D = N = 2) and the junction search (D = 3, N = 4) are problems plugged into it.
//
// CONTRACT
// - Every root the driver reports is certified: Krawczyk proved exactly one solution of the system in the record's X,
//   lying in its K. A box is dropped only when a test or Krawczyk proved it holds no wanted root, when it is a mirror
//   image (feet i, i + 1 on one span with W_i entirely above W_{i+1}), or when a known root's X holds it.
// - Nothing is silently lost: a box not decided within the limits is recorded undecided (its reason and the name of
//   the limit), and a search stopped by a limit records its whole start box.
// - Limits are named after ExactLimits' fields, so a degenerate verdict says under which budget it was reached.
//
// A problem P provides:
//   static constexpr int feet, unknowns;      // D and N (N >= D)
//   static constexpr int krawczyk_depth;      // Krawczyk is tried from this subdivision depth on
//   static constexpr double contraction;      // after an undecided Krawczyk step, search K(X) ∩ X instead of the box
//                                             // when that shrinks the widest foot below this fraction (0: never)
//   static constexpr const char* stage;       // explain-log stage ("... search")
//   const char* undecided_reason;             // the degenerate verdict's reason at the exact width / undecided count
//   const char* budget_reason;                // ... when the box budget ran out
//   template <class I> struct State;          // per box: the foot box W and what the tests learn (e.g. a radius)
//   template <class I> State<I> state(const Box<I, D>& W);
//   tests: a std::tuple of functors, each `template <class I> Exclusion operator()(State<I>&) const`, run in order
//   template <class I> bool krawczyk_ready(const State<I>&) const;
//   template <class I> Box<I, N> unknowns_box(const State<I>&) const;  // the box of unknowns the tests allow
//   template <class I> void system(const Box<I, N>& X, Box<I, N>& F, IMat<I, N>* J);
//   template <class I> void log(const State<I>&, ExplainOutcome, const char* reason);  // only with an explain log
//   const char* text(Exclusion) const;       // the explain log's wording of each exclusion
#include <algorithm>
#include <array>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "reference/certification/interval_solver.hpp"
#include "reference/core/explain_log.hpp"

namespace gsm {

// Why a box holds no wanted root (undecided: the test could not tell). One counter each in ExactStats.
enum class Exclusion { undecided, equations, side, inside, radius, cone, monotone, vertex };

// The verdict on one box or one search: a certified root, excluded (no wanted root), or undecided with a reason.
enum class Verdict { certified, excluded, undecided };

inline void count_exclusion(ExactStats& st, Exclusion w) {
  switch (w) {
    case Exclusion::equations: ++st.excluded_equations; break;
    case Exclusion::side: ++st.excluded_side; break;
    case Exclusion::inside: ++st.excluded_inside; break;
    case Exclusion::radius: ++st.excluded_radius; break;
    case Exclusion::cone: ++st.excluded_tangent_cone; break;
    case Exclusion::monotone: ++st.excluded_monotone_curvature; break;
    case Exclusion::vertex: ++st.excluded_curvature_maxima; break;
    case Exclusion::undecided: break;
  }
}

// The first exclusion among the tests, in order (undecided when none excludes).
template <class State, class Tests>
Exclusion first_exclusion(const Tests& tests, State& s) {
  Exclusion why = Exclusion::undecided;
  std::apply([&](const auto&... test) { (void)((why = test(s), why == Exclusion::undecided) && ...); }, tests);
  return why;
}

// A limit and the name it has in ExactLimits (and in the output's "limits").
template <class T>
struct Limit {
  const char* name;
  T value;
};

template <class T>
Limit<T> named(const ExactLimits& limits, const T& field) {
  return {limits.name_of(field), field};
}

// The limits of one search problem.
struct SubdivisionLimits {
  Limit<double> filter_width;   // box width below which the double filter hands an undecided box to MPFI
  Limit<double> exact_width;    // box width below which MPFI gives up: the box is undecided
  Limit<long> exact_bits;       // MPFI precision of the exact stage
  Limit<long> undecided_boxes;  // undecided boxes in the whole result beyond which a search stops
};

// Boxes left for the searches of one span tuple; the filter and the exact stage both spend it.
struct Budget {
  const char* limit;  // the ExactLimits name of the budget
  long left;
};

inline Budget named_budget(const ExactLimits& limits, const long& field) { return {limits.name_of(field), field}; }

// An undecided box: reported as a degenerate point.
struct DegenerateBox {
  std::vector<Ivl> w;  // foot parameters (global span parameter)
  std::string reason;
  const char* limit = nullptr;  // the limit under which it stayed undecided
};

struct SearchResult {
  std::vector<RootRecord> roots;
  std::vector<DegenerateBox> degenerate;
};

// The verdict of one search: certified (roots proven, nothing undecided), excluded (no root, nothing undecided) or
// undecided (some box recorded undecided; `stopped_by` names the limit when the search stopped early and recorded
// its whole start box).
struct SearchOutcome {
  Verdict verdict = Verdict::excluded;
  const char* stopped_by = nullptr;
};

template <class P>
class Subdivision {
 public:
  static constexpr int D = P::feet, N = P::unknowns;

  // layout: where the curves' spans lie (feet are compared up to shifts by their curve's period); out collects
  // roots and undecided boxes of every search run through this driver.
  Subdivision(P& problem, const SubdivisionLimits& limits, const SpanLayout& layout, ExactStats& stats,
              ExplainLog* explain, SearchResult& out)
      : p_(problem), limits_(limits), layout_(layout), st_(stats), explain_(explain), out_(out) {}

  // Searches `start` (subdivision depth `depth`); ordered[i]: feet i and i + 1 lie on one span, only W_i < W_{i+1}
  // is searched.
  SearchOutcome search(const Box<Ivl, D>& start, int depth, const std::array<bool, D - 1>& ordered, Budget& budget) {
    const std::size_t roots_before = out_.roots.size(), undecided_before = out_.degenerate.size();
    const Stop stop = run<Ivl>(start, depth, ordered, budget);
    SearchOutcome o;
    if (stop != Stop::complete) {
      const bool spent = stop == Stop::budget;
      o.stopped_by = spent ? budget.limit : limits_.undecided_boxes.name;
      out_.degenerate.push_back({as_ivl(start), spent ? p_.budget_reason : p_.undecided_reason, o.stopped_by});
    }
    if (out_.degenerate.size() > undecided_before) o.verdict = Verdict::undecided;
    else if (out_.roots.size() > roots_before) o.verdict = Verdict::certified;
    return o;
  }

 private:
  enum class Stop { complete, budget, exact_width, undecided_boxes };

  template <class I>
  static std::vector<Ivl> as_ivl(const Box<I, D>& b) {
    std::vector<Ivl> v;
    for (const I& x : b) v.push_back(to_ivl(x));
    return v;
  }
  template <class I, int M>
  static double widest(const Box<I, M>& b) {
    double w = 0;
    for (const I& x : b) w = std::max(w, width(x));
    return w;
  }
  void count(const std::string& what) {
    if (explain_) ++explain_->counters[std::string(P::stage) + ": " + what];
  }

  template <class I>
  Stop run(const Box<I, D>& start, int start_depth, const std::array<bool, D - 1>& ordered, Budget& budget) {
    struct Item {
      Box<I, D> w;
      int depth;
    };
    std::vector<Item> stack{{start, start_depth}};
    const double width_cap = std::is_same_v<I, Ivl> ? limits_.filter_width.value : limits_.exact_width.value;
    while (!stack.empty()) {
      Item it = std::move(stack.back());
      stack.pop_back();
      ++st_.boxes;
      if (--budget.left < 0) return Stop::budget;
      const Box<I, D>& W = it.w;
      bool mirror = false;
      for (int i = 0; i + 1 < D; ++i) mirror = mirror || (ordered[i] && lower(W[i]) >= upper(W[i + 1]));
      if (mirror) {
        ++st_.excluded_order;
        continue;
      }
      auto s = p_.template state<I>(W);
      const Exclusion why = first_exclusion(p_.tests, s);
      if (why != Exclusion::undecided) {
        count_exclusion(st_, why);
        if (explain_) p_.log(s, ExplainOutcome::rejected, p_.text(why));
        continue;
      }
      const Box<I, N> U = p_.unknowns_box(s);
      {
        std::vector<Ivl> b;
        for (const I& x : U) b.push_back(to_ivl(x));
        bool covered = false;
        for (const auto& r : out_.roots) covered = covered || covered_by(b, r, layout_);
        if (covered) {
          ++st_.duplicate_roots;
          continue;
        }
      }
      const double wmax = widest<I, D>(W);
      if (it.depth >= P::krawczyk_depth && p_.krawczyk_ready(s)) {
        Box<I, N> K;
        if (krawczyk<I>(s, U, K) != Verdict::undecided) continue;
        if constexpr (P::contraction > 0) {
          // Every root of the box lies in K(X) ∩ X: none when the feet miss it; else search K(X) ∩ W instead of
          // the box while that shrinks it markedly.
          Box<I, D> contracted;
          bool empty = false;
          for (int i = 0; i < D && !empty; ++i) empty = !intersect(W[i], K[i], contracted[i]);
          if (empty) {
            ++st_.excluded_krawczyk;
            continue;
          }
          if (widest<I, D>(contracted) < P::contraction * wmax) {
            ++st_.krawczyk_contractions;
            stack.push_back({contracted, it.depth});
            continue;
          }
        }
      }
      if (wmax < width_cap) {
        if constexpr (std::is_same_v<I, Ivl>) {
          const Stop exact = search_exact(W, it.depth, ordered, budget);
          if (exact == Stop::complete) continue;
          if (exact == Stop::budget) return Stop::budget;
          ++st_.degenerate_boxes;
          if (explain_)
            p_.log(s, ExplainOutcome::degenerate,
                   (std::string(p_.undecided_reason) + " [at " + limits_.exact_width.name + "]").c_str());
          out_.degenerate.push_back({as_ivl(W), p_.undecided_reason, limits_.exact_width.name});
          if (static_cast<long>(out_.degenerate.size()) > limits_.undecided_boxes.value) return Stop::undecided_boxes;
          continue;
        } else {
          return Stop::exact_width;  // the filter stage records its whole box
        }
      }
      // Split the widest foot intervals (all of those within a factor 2 of the widest).
      I parts[D][2];
      int pieces[D];
      for (int i = 0; i < D; ++i) {
        pieces[i] = width(W[i]) * 2 >= wmax ? 2 : 1;
        if (pieces[i] == 2) bisect(W[i], parts[i][0], parts[i][1]);
        else parts[i][0] = W[i];
      }
      int total = 1;
      for (int i = 0; i < D; ++i) total *= pieces[i];
      for (int k = 0; k < total; ++k) {
        Box<I, D> child;
        int rest = k;
        for (int i = D - 1; i >= 0; --i) {
          child[i] = parts[i][rest % pieces[i]];
          rest /= pieces[i];
        }
        stack.push_back({child, it.depth + 1});
      }
    }
    return Stop::complete;
  }

  // Krawczyk on the box of unknowns inflated by 10 % (a root on the box's edge lies inside the inflated one):
  // certified (the root recorded unless known), excluded, or undecided with K(X) ∩ X in `K`.
  template <class I>
  Verdict krawczyk(const typename P::template State<I>& s, const Box<I, N>& U, Box<I, N>& K) {
    Box<I, N> X;
    for (int i = 0; i < N; ++i) X[i] = U[i] + (U[i] - mid_point(U[i])) * I(0.1);
    ++st_.krawczyk_attempts;
    const auto k = krawczyk_step<I, N>(X, [&](const Box<I, N>& B, Box<I, N>& F, IMat<I, N>* J) {
      p_.template system<I>(B, F, J);
    });
    if (k.status == KStatus::proven) {
      ++st_.krawczyk_proofs;
      if (explain_) p_.log(s, ExplainOutcome::certified, "Krawczyk: K(X) inside X, exactly one root");
      add_root(out_.roots, make_root(D, std::vector<I>(k.K.begin(), k.K.end()), std::vector<I>(X.begin(), X.end())),
               layout_, st_);
      return Verdict::certified;
    }
    if (k.status == KStatus::excluded) {
      ++st_.excluded_krawczyk;
      if (explain_) p_.log(s, ExplainOutcome::rejected, "Krawczyk: K(X) misses X, no root");
      return Verdict::excluded;
    }
    K = k.K;
    return Verdict::undecided;
  }

  // The exact stage on a box the filter left undecided at the filter width.
  Stop search_exact(const Box<Ivl, D>& W, int depth, const std::array<bool, D - 1>& ordered, Budget& budget) {
    ++st_.mpfi_fallbacks;
    count(std::string("double filter undecided at ") + limits_.filter_width.name + ", box handed to MPFI");
    const MpPrecision scope(static_cast<mpfr_prec_t>(limits_.exact_bits.value));
    Box<Mp, D> b;
    for (int i = 0; i < D; ++i) b[i] = Mp(W[i]);
    const Stop stop = run<Mp>(b, depth, ordered, budget);
    if (stop == Stop::complete) count("decided by MPFI");
    else if (stop == Stop::exact_width) count(std::string("undecided by MPFI at ") + limits_.exact_width.name);
    return stop;
  }

  P& p_;
  SubdivisionLimits limits_;
  SpanLayout layout_;
  ExactStats& st_;
  ExplainLog* explain_;
  SearchResult& out_;
};

}  // namespace gsm
