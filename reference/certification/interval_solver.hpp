#pragma once
// Shared machinery of the exact solver: the curve in interval tables (double and MPFI), sample points for the
// "a curve point is certainly inside the disk" exclusion, counters, root records and their deduplication.
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "reference/certification/interval_curve.hpp"
#include "reference/certification/krawczyk.hpp"

namespace gsm {

struct ExplainLog;

// Every budget and precision cap of the exact solver: a `degenerate` verdict holds under these limits (the output
// echoes them as "limits"); raising one can only turn degenerate points into decided ones.
struct ExactLimits {
  long dc_boxes_per_pair = 200000;              // distance-critical search boxes per span pair
  long dc_degenerate_boxes = 64;                // undecided boxes kept per span pair before the pair is given up
  double dc_double_cap = 1.0 / (1 << 30);       // box width at which double intervals hand over to MPFI
  double dc_mpfi_cap = 1e-24;                   // box width at which MPFI gives up (degenerate)
  long junction_boxes_per_triple = 2000000;     // junction search boxes per span triple ...
  long junction_boxes_per_late_triple = 4000;   // ... and per triple once junction_boxes_early have been spent
  long junction_boxes_early = 6000000;
  long junction_degenerate_boxes = 4096;        // undecided boxes in one junction search before it is given up
  long junction_degenerate_per_triple = 64;     // undecided boxes kept per span triple
  double junction_double_cap = 1.0 / (1 << 28);
  double junction_mpfi_cap = 1e-22;
  long fallback_bits = 128;                     // MPFI precision of the subdivision fallback
  long maximality_boxes = 400000;               // curve pieces examined per maximality certificate
  double maximality_cap = 1e-11;                // curve piece width at which a near-contact is undecided
  long tightening_iterations = 12;              // Krawczyk iterations tightening a proven root
  // Highest degree solved: isolating the end points' dκ/du numerators (degree 4p - 6 per span, exact Sturm
  // sequences) grows steeply with p (20 spans: degree 8 ~1.5 s, 10 ~4 s, 12 ~9 s on 2 cores).
  long max_degree = 12;

  // (name, value) of every limit, in declaration order: the CLI's --limit names and the output's "limits".
  std::vector<std::pair<std::string, double>> listed() const;
  // Sets one limit by name; false when the name is unknown or the value out of range (counts: integers in [1, 1e15],
  // fallback_bits in [53, 100000], tightening_iterations up to 1000; caps: widths in (0, 1)).
  bool set(const std::string& name, double value);
  // The name of a field of this struct (as listed), for the searches that report under which limit they stopped.
  const char* name_of(const long& field) const;
  const char* name_of(const double& field) const;
};

// Counters of the exact solver (all searches together).
struct ExactStats {
  long boxes = 0;                 // boxes examined in all subdivisions
  long excluded_equations = 0;    // 0 not in F(box)
  long excluded_side = 0;         // the disk would be on the wrong (outer) side
  long excluded_inside = 0;       // a sample curve point certainly strictly inside every candidate disk
  long excluded_radius = 0;       // junction: the radii seen from the feet cannot agree
  long excluded_tangent_cone = 0; // near the diagonal: tangent cone / divided-difference test
  long excluded_monotone_curvature = 0;  // junction feet on a stretch of monotone curvature (Tait–Kneser)
  long excluded_curvature_maxima = 0;    // feet on a gently turning stretch without a curvature maximum between them
  long excluded_krawczyk = 0;     // K(X) misses X
  long excluded_order = 0;        // same-span boxes below the diagonal (mirror images)
  long krawczyk_attempts = 0;
  long krawczyk_proofs = 0;       // K(X) inside int(X): exactly one root
  long krawczyk_contractions = 0; // K(X) ∩ X markedly smaller than the box: searched instead of it
  long duplicate_roots = 0;       // proofs of an already known root (neighbouring boxes, feet on knots)
  long mpfi_fallbacks = 0;        // boxes the double filter could not decide, handed to MPFI subdivision
  long degenerate_boxes = 0;
  long pairs_total = 0, pairs_admitted = 0;      // span pairs of the bitangent pre-pass
  long triples_total = 0, triples_considered = 0;
  long maximality_certified = 0, maximality_rejected = 0, maximality_undecided = 0;
  long tightening_iterations = 0;
  double seconds_simplicity = 0, seconds_pairs = 0, seconds_dc = 0, seconds_junctions = 0, seconds_end_points = 0,
         seconds_certify = 0, seconds_total = 0;
};

struct SolverContext {
  ExactTable ex;
  CurveTable<Ivl> ivl;
  std::vector<std::array<double, 2>> sample_approx;
  // sample_approx in a 2-d tree for nearest_samples: node b holds tree_samples[begin, end) inside its box
  // [lo, hi]; children 2b + 1 and 2b + 2 split that range at its middle, a node of at most tree_leaf samples is a leaf.
  struct TreeNode {
    std::array<double, 2> lo, hi;
    int begin, end;
  };
  static constexpr int tree_leaf = 8;
  std::vector<TreeNode> tree;
  std::vector<int> tree_samples;
  std::vector<std::array<Ivl, 2>> samples_ivl;
  std::vector<std::array<Rational, 2>> samples_exact;
  double diagonal = 0;
  double rmax = 0;  // an upper bound of any inscribed radius
  // Per foot cell (1/rcap_cells of a span, index span * rcap_cells + cell): an upper bound of the radius of any
  // disk tangent inside at a foot of that cell with no sample curve point strictly inside (r <= |q - f|^2 /
  // (2 <q - f, N̂>) for every sample q with <q - f, N̂> > 0), and the sample giving it. Empty until computed.
  // The samples are enclosures of true curve points at rcap_samples_per_span parameters per span; each cell keeps
  // its rcap_keep best samples (-1: none).
  static constexpr int rcap_cells = 16;
  static constexpr int rcap_samples_per_span = 32;
  static constexpr int rcap_keep = 3;
  std::vector<double> cell_rcap;
  std::vector<int> cell_rcap_sample;  // rcap_keep per cell
  std::vector<std::array<Ivl, 2>> rcap_samples;
  ExactStats stats;
  ExactLimits limits;
  ExplainLog* explain = nullptr;  // candidate log (gsm explain); null: nothing recorded

  // `curve_counts`: the span counts of the curves `spans` concatenates (a region's boundary); empty: one curve.
  explicit SolverContext(const std::vector<RationalSpan>& spans, double diagonal, const ExactLimits& limits = {},
                         const std::vector<int>& curve_counts = {});
  void build_sample_tree();
  // MPFI tables per precision (built on first use).
  const CurveTable<Mp>& mp_table(mpfr_prec_t precision);
  const std::vector<std::array<Mp, 2>>& mp_samples(mpfr_prec_t precision);

 private:
  std::map<long, std::unique_ptr<CurveTable<Mp>>> mp_tables_;
  std::map<long, std::unique_ptr<std::vector<std::array<Mp, 2>>>> mp_samples_;
};

template <class I>
struct Tables;
template <>
struct Tables<Ivl> {
  static const CurveTable<Ivl>& curve(SolverContext& c) { return c.ivl; }
  static const std::vector<std::array<Ivl, 2>>& samples(SolverContext& c) { return c.samples_ivl; }
};
template <>
struct Tables<Mp> {
  static const CurveTable<Mp>& curve(SolverContext& c) { return c.mp_table(MpPrecision::bits()); }
  static const std::vector<std::array<Mp, 2>>& samples(SolverContext& c) { return c.mp_samples(MpPrecision::bits()); }
};

// Indices of the k samples nearest to an approximate point (plain doubles: only chooses which samples to try).
std::vector<int> nearest_samples(const SolverContext& c, double x, double y, int k);

// Hull of two parameter intervals along the shorter way around their curve's period (b possibly shifted by it);
// of intervals on two different curves, their plain hull (wide: no stretch of one curve).
template <class I>
I cyclic_hull(const I& a, const I& b, const SpanLayout& layout) {
  if constexpr (std::is_same_v<I, Ivl>) require_upward_rounding();
  const I direct = hull(a, b);
  if (!layout.same_curve(mid(a), mid(b))) return direct;
  const int n = layout.period_at(mid(a));
  const I shifted = b - I(static_cast<double>(n));
  const I wrapped = hull(a, shifted);
  const I shifted2 = b + I(static_cast<double>(n));
  const I wrapped2 = hull(a, shifted2);
  const double wd = width(direct), ww = width(wrapped), ww2 = width(wrapped2);
  if (ww < wd && ww <= ww2) return wrapped;
  if (ww2 < wd) return wrapped2;
  return direct;
}

// A certified root of a square system whose first `feet` unknowns are foot parameters w (symmetric under
// permutations of the feet and shifts by the period): exactly one solution in X, and it lies in K.
struct RootRecord {
  int feet = 0;
  std::vector<Mp> K, X;          // MPFI boxes (N unknowns)
  std::vector<Ivl> K_out, X_in;  // K rounded outward, X rounded inward (X_in may be empty: lo > hi)
};

// Inward rounding of an MPFI interval to doubles (may be empty for tiny boxes: then lo > hi).
Ivl inner_ivl(const Mp& a);

// Builds a record from Krawczyk boxes of either interval type.
RootRecord make_root(int feet, const std::vector<Ivl>& K, const std::vector<Ivl>& X);
RootRecord make_root(int feet, const std::vector<Mp>& K, const std::vector<Mp>& X);

// True when `box` (a double box over the same unknowns, feet in any order/shift) lies inside the X of `root`
// up to the symmetry of the system: then every solution in `box` is that root's solution.
bool covered_by(const std::vector<Ivl>& box, const RootRecord& root, const SpanLayout& layout);
// Two proofs of the same system: the same root (one's K inside the other's X: the other's X holds exactly one root),
// certainly distinct roots (their K boxes disjoint under every symmetry), or neither (overlapping K boxes, neither
// inside the other's X). Decisive on tightened K boxes, where overlap without containment means a root on the edge
// of a proof box.
enum class ProofRelation { distinct, same_root, unseparated };
ProofRelation relation(const RootRecord& a, const RootRecord& b, const SpanLayout& layout);
// Adds `root` unless it is a known one (its K inside another's X or vice versa); returns true when added.
bool add_root(std::vector<RootRecord>& roots, RootRecord root, const SpanLayout& layout, ExactStats& stats);

}  // namespace gsm
