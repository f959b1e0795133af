#include "reference/certification/interval_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>

namespace gsm {

namespace {
Rational horner_q(const std::vector<Rational>& c, const Rational& s) {
  Rational r = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) r = r * s + *it;
  return r;
}
}  // namespace

namespace {
// Every limit once, with its range: counts are integers in [lo, hi], caps are box widths in (lo, hi).
template <class Limits, class Visit>
void visit_limits(Limits& l, Visit visit) {
  visit("dc_boxes_per_pair", l.dc_boxes_per_pair, 1.0, 1e15);
  visit("dc_degenerate_boxes", l.dc_degenerate_boxes, 1.0, 1e15);
  visit("dc_double_cap", l.dc_double_cap, 0.0, 1.0);
  visit("dc_mpfi_cap", l.dc_mpfi_cap, 0.0, 1.0);
  visit("junction_boxes_per_triple", l.junction_boxes_per_triple, 1.0, 1e15);
  visit("junction_boxes_per_late_triple", l.junction_boxes_per_late_triple, 1.0, 1e15);
  visit("junction_boxes_early", l.junction_boxes_early, 1.0, 1e15);
  visit("junction_degenerate_boxes", l.junction_degenerate_boxes, 1.0, 1e15);
  visit("junction_degenerate_per_triple", l.junction_degenerate_per_triple, 1.0, 1e15);
  visit("junction_double_cap", l.junction_double_cap, 0.0, 1.0);
  visit("junction_mpfi_cap", l.junction_mpfi_cap, 0.0, 1.0);
  visit("fallback_bits", l.fallback_bits, 53.0, 100000.0);
  visit("maximality_boxes", l.maximality_boxes, 1.0, 1e15);
  visit("maximality_cap", l.maximality_cap, 0.0, 1.0);
  visit("tightening_iterations", l.tightening_iterations, 1.0, 1000.0);
  visit("max_degree", l.max_degree, 2.0, 64.0);
}
}  // namespace

std::vector<std::pair<std::string, double>> ExactLimits::listed() const {
  std::vector<std::pair<std::string, double>> out;
  visit_limits(*this, [&](const char* name, const auto& field, double, double) {
    out.push_back({name, static_cast<double>(field)});
  });
  return out;
}

bool ExactLimits::set(const std::string& name, double value) {
  bool ok = false;  // NaN and infinities fail every range test below
  visit_limits(*this, [&](const char* n, auto& field, double lo, double hi) {
    if (name != n) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, long>) {
      ok = value == std::floor(value) && value >= lo && value <= hi;
      if (ok) field = static_cast<long>(value);
    } else {
      ok = value > lo && value < hi;
      if (ok) field = value;
    }
  });
  return ok;
}

namespace {
template <class T>
const char* name_of_field(const ExactLimits& l, const T& field) {
  const char* out = nullptr;
  visit_limits(l, [&](const char* name, const auto& f, double, double) {
    if constexpr (std::is_same_v<std::decay_t<decltype(f)>, T>)
      if (&f == &field) out = name;
  });
  return out;
}
}  // namespace

const char* ExactLimits::name_of(const long& field) const { return name_of_field(*this, field); }
const char* ExactLimits::name_of(const double& field) const { return name_of_field(*this, field); }

SolverContext::SolverContext(const std::vector<RationalSpan>& spans, double diag, const ExactLimits& lim,
                             const std::vector<int>& curve_counts)
    : diagonal(diag), limits(lim) {
  ex = make_exact_table(spans, true, curve_counts);
  ivl = make_ivl_table(ex);
  const int per_span = 8;
  for (int j = 0; j < ex.n; ++j)
    for (int m = 0; m < per_span; ++m) {
      const Rational s(m, per_span);
      std::array<Rational, 2> q{horner_q(ex.pos[j][0], s), horner_q(ex.pos[j][1], s)};
      samples_exact.push_back(q);
      samples_ivl.push_back({ivl_of(q[0]), ivl_of(q[1])});
      sample_approx.push_back({to_double(q[0]), to_double(q[1])});
    }
  build_sample_tree();
  // An inscribed disk lies inside the curve's convex hull, so its diameter is at most the hull's width in any
  // direction d. Each span lies in the hull of its Bernstein coefficients; widths are exact rationals.
  rmax = diagonal;
  std::vector<std::array<Rational, 2>> bez;
  for (int j = 0; j < ex.n; ++j) {
    const int p = static_cast<int>(ex.pos[j][0].size()) - 1;
    for (int i = 0; i <= p; ++i) {
      std::array<Rational, 2> b{Rational(0), Rational(0)};
      // b_i = sum_{k <= i} C(i, k) / C(p, k) a_k
      mpz_class cik = 1, cpk = 1;
      for (int k = 0; k <= i; ++k) {
        if (k > 0) {
          cik = cik * (i - k + 1) / k;
          cpk = cpk * (p - k + 1) / k;
        }
        for (int a = 0; a < 2; ++a)
          if (k < static_cast<int>(ex.pos[j][a].size())) b[a] += Rational(cik, cpk) * ex.pos[j][a][k];
      }
      bez.push_back(b);
    }
  }
  const int dirs[8][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}, {1, 2}, {2, 1}, {1, -2}, {2, -1}};
  for (const auto& d : dirs) {
    Rational lo, hi;
    for (std::size_t i = 0; i < bez.size(); ++i) {
      const Rational v = bez[i][0] * d[0] + bez[i][1] * d[1];
      if (i == 0 || v < lo) lo = v;
      if (i == 0 || v > hi) hi = v;
    }
    const Rational w = hi - lo;
    const Rational r2 = w * w / Rational(4 * (d[0] * d[0] + d[1] * d[1]));
    double bound;
    {
      const UpwardRounding upward;
      bound = upper(sqrt(ivl_of(r2)));
    }
    if (bound < rmax) rmax = bound;
  }
}

const CurveTable<Mp>& SolverContext::mp_table(mpfr_prec_t precision) {
  auto& slot = mp_tables_[static_cast<long>(precision)];
  if (!slot) {
    const MpPrecision scope(precision);
    slot = std::make_unique<CurveTable<Mp>>(make_mp_table(ex));
  }
  return *slot;
}

const std::vector<std::array<Mp, 2>>& SolverContext::mp_samples(mpfr_prec_t precision) {
  auto& slot = mp_samples_[static_cast<long>(precision)];
  if (!slot) {
    const MpPrecision scope(precision);
    slot = std::make_unique<std::vector<std::array<Mp, 2>>>();
    for (const auto& q : samples_exact) slot->push_back({Mp::of(q[0]), Mp::of(q[1])});
  }
  return *slot;
}

namespace {
// The k samples nearest to (x, y), smallest (distance, index) first in the sense of a set: the same set a scan of all
// samples in index order keeps (a later sample replaces one only when strictly nearer), with the distance computed
// by the same expression, so the tree changes no answer.
struct NearestK {
  static constexpr int max_k = 8;
  int k, size = 0;
  std::array<int, max_k> index{};
  std::array<double, max_k> dist{};
  void offer(const SolverContext& c, int i, double x, double y) {
    const double dx = c.sample_approx[i][0] - x, dy = c.sample_approx[i][1] - y, d = dx * dx + dy * dy;
    if (size < k) {
      index[size] = i;
      dist[size++] = d;
      return;
    }
    int worst = 0;
    for (int j = 1; j < k; ++j)
      if (later(j, worst)) worst = j;
    if (d < dist[worst] || (d == dist[worst] && i < index[worst])) {
      index[worst] = i;
      dist[worst] = d;
    }
  }
  bool later(int a, int b) const { return dist[a] > dist[b] || (dist[a] == dist[b] && index[a] > index[b]); }
  bool full() const { return size == k; }
  double kth() const {
    double m = -INFINITY;
    for (int j = 0; j < size; ++j) m = std::max(m, dist[j]);
    return m;
  }
};
}  // namespace

void SolverContext::build_sample_tree() {
  tree_samples.resize(sample_approx.size());
  std::iota(tree_samples.begin(), tree_samples.end(), 0);
  tree.clear();
  // Nodes in heap order, built breadth first so that node b exists before its children.
  std::vector<std::array<int, 3>> pending{{0, 0, static_cast<int>(tree_samples.size())}};  // node, begin, end
  for (std::size_t next = 0; next < pending.size(); ++next) {
    const auto [node, begin, end] = pending[next];
    TreeNode t{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}, begin, end};
    for (int s = begin; s < end; ++s)
      for (int a = 0; a < 2; ++a) {
        t.lo[a] = std::min(t.lo[a], sample_approx[tree_samples[s]][a]);
        t.hi[a] = std::max(t.hi[a], sample_approx[tree_samples[s]][a]);
      }
    if (tree.size() <= static_cast<std::size_t>(node)) tree.resize(static_cast<std::size_t>(node) + 1);
    tree[static_cast<std::size_t>(node)] = t;
    if (end - begin <= tree_leaf) continue;
    const int axis = t.hi[0] - t.lo[0] >= t.hi[1] - t.lo[1] ? 0 : 1, middle = begin + (end - begin) / 2;
    std::nth_element(tree_samples.begin() + begin, tree_samples.begin() + middle, tree_samples.begin() + end,
                     [&](int i, int j) { return sample_approx[i][axis] < sample_approx[j][axis]; });
    pending.push_back({2 * node + 1, begin, middle});
    pending.push_back({2 * node + 2, middle, end});
  }
}

std::vector<int> nearest_samples(const SolverContext& c, double x, double y, int k) {
  if (k < 1 || k > NearestK::max_k) throw std::invalid_argument("nearest_samples: k out of range");
  NearestK best{k};
  if (!(std::isfinite(x) && std::isfinite(y)) || c.tree.empty()) {  // every distance NaN: the scan keeps the first k
    for (int i = 0; i < static_cast<int>(c.sample_approx.size()); ++i) best.offer(c, i, x, y);
    return std::vector<int>(best.index.begin(), best.index.begin() + best.size);
  }
  // Squared distance from (x, y) to a node's box, by the same monotone operations as a sample's distance, so it is
  // at most any of its samples' distances up to the rounding of each (a relative margin covers that): a node farther
  // than the k-th best holds no sample that would enter, nor tie with it.
  auto box_distance = [&](const SolverContext::TreeNode& t) {
    const double dx = std::max({0.0, t.lo[0] - x, x - t.hi[0]}), dy = std::max({0.0, t.lo[1] - y, y - t.hi[1]});
    return dx * dx + dy * dy;
  };
  auto beyond_kth = [&](double d) { return best.full() && d > best.kth() * (1 + 1e-9); };
  std::array<std::pair<double, int>, 64> stack;  // (box distance, node): two per level of a balanced tree of < 2^31
  int top = 0;
  stack[top++] = {box_distance(c.tree[0]), 0};
  while (top > 0) {
    const auto [d, node] = stack[--top];
    if (beyond_kth(d)) continue;
    const auto& t = c.tree[static_cast<std::size_t>(node)];
    if (t.end - t.begin <= SolverContext::tree_leaf) {
      for (int s = t.begin; s < t.end; ++s) best.offer(c, c.tree_samples[s], x, y);
      continue;
    }
    const std::size_t left = 2 * static_cast<std::size_t>(node) + 1;
    // The nearer child goes on top of the stack, so it is searched first and tightens the k-th best.
    const double dl = box_distance(c.tree[left]), dr = box_distance(c.tree[left + 1]);
    if (dl <= dr) {
      stack[top++] = {dr, static_cast<int>(left + 1)};
      stack[top++] = {dl, static_cast<int>(left)};
    } else {
      stack[top++] = {dl, static_cast<int>(left)};
      stack[top++] = {dr, static_cast<int>(left + 1)};
    }
  }
  return std::vector<int>(best.index.begin(), best.index.begin() + best.size);
}

Ivl inner_ivl(const Mp& a) {
  // Unchecked: an inward rounding may be empty (lo > hi), which CGAL's checked constructor asserts against.
  return Ivl(mpfr_get_d(a.v.left_data(), MPFR_RNDU), mpfr_get_d(a.v.right_data(), MPFR_RNDD), Ivl::no_check_t());
}

RootRecord make_root(int feet, const std::vector<Ivl>& K, const std::vector<Ivl>& X) {
  RootRecord r;
  r.feet = feet;
  for (const auto& k : K) r.K.emplace_back(k);
  for (const auto& x : X) r.X.emplace_back(x);
  r.K_out = K;
  r.X_in = X;
  return r;
}
RootRecord make_root(int feet, const std::vector<Mp>& K, const std::vector<Mp>& X) {
  RootRecord r;
  r.feet = feet;
  r.K = K;
  r.X = X;
  for (const auto& k : K) r.K_out.push_back(to_ivl(k));
  for (const auto& x : X) r.X_in.push_back(inner_ivl(x));
  return r;
}

namespace {
// Order of the feet of a box by their midpoints reduced to their curves' spans.
std::vector<int> foot_order(const std::vector<Ivl>& box, int feet, const SpanLayout& layout) {
  std::vector<int> idx(static_cast<std::size_t>(feet));
  std::iota(idx.begin(), idx.end(), 0);
  auto key = [&](int i) { return layout.reduce(mid(box[i])); };
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return key(a) < key(b); });
  return idx;
}
// True when, for some cyclic rotation of the sorted feet (feet sorted mod n may start at a different foot when a
// foot sits near w = 0) and shifts by their curve's period, `test(a_i, b_i)` holds for every matched pair of unknowns.
template <class Test>
bool under_symmetry(const std::vector<Ivl>& a, const std::vector<Ivl>& b, int feet, const SpanLayout& layout, Test test) {
  const auto oa = foot_order(a, feet, layout), ob = foot_order(b, feet, layout);
  const UpwardRounding upward;  // the shifted copies of a's feet are rounded outward
  auto foot_test = [&](const Ivl& x, const Ivl& y) {
    const int n = layout.period_at(mid(x));
    for (int k = -1; k <= 1; ++k)
      if (test(k == 0 ? x : x + Ivl(static_cast<double>(k) * n), y)) return true;
    return false;
  };
  for (int rot = 0; rot < feet; ++rot) {
    bool ok = true;
    for (int i = 0; i < feet && ok; ++i) ok = foot_test(a[oa[i]], b[ob[(i + rot) % feet]]);
    for (std::size_t i = feet; i < a.size() && ok; ++i) ok = test(a[i], b[i]);
    if (ok) return true;
  }
  return false;
}
bool contained(const std::vector<Ivl>& a, const std::vector<Ivl>& b, int feet, const SpanLayout& layout) {
  return under_symmetry(a, b, feet, layout, [](const Ivl& x, const Ivl& y) { return y.inf() <= x.inf() && x.sup() <= y.sup(); });
}
bool overlapping(const std::vector<Ivl>& a, const std::vector<Ivl>& b, int feet, const SpanLayout& layout) {
  return under_symmetry(a, b, feet, layout, [](const Ivl& x, const Ivl& y) { return x.inf() <= y.sup() && y.inf() <= x.sup(); });
}
}  // namespace

ProofRelation relation(const RootRecord& a, const RootRecord& b, const SpanLayout& layout) {
  if (contained(a.K_out, b.X_in, a.feet, layout) || contained(b.K_out, a.X_in, a.feet, layout)) return ProofRelation::same_root;
  return overlapping(a.K_out, b.K_out, a.feet, layout) ? ProofRelation::unseparated : ProofRelation::distinct;
}

bool covered_by(const std::vector<Ivl>& box, const RootRecord& root, const SpanLayout& layout) {
  return contained(box, root.X_in, root.feet, layout);
}

bool add_root(std::vector<RootRecord>& roots, RootRecord root, const SpanLayout& layout, ExactStats& stats) {
  for (const auto& r : roots)
    if (contained(root.K_out, r.X_in, root.feet, layout) || contained(r.K_out, root.X_in, root.feet, layout)) {
      ++stats.duplicate_roots;
      return false;
    }
  roots.push_back(std::move(root));
  return true;
}

}  // namespace gsm
