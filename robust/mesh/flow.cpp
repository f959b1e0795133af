#include "robust/mesh/flow.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "reference/core/input_error.hpp"
#include "robust/mesh/tet.hpp"

namespace gsm::mesh {
namespace {
using Vec = FlowTracer::Vec;

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec axpy(double s, const Vec& x, const Vec& y) { return {y[0] + s * x[0], y[1] + s * x[1], y[2] + s * x[2]}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

constexpr double on_face_tol = 1e-9;   // barycentric coordinate below which a point counts as on the face
constexpr int max_steps = 20000;     // per line; a line crossing the kitten (186k tets) takes a few hundred

}  // namespace

FlowTracer::FlowTracer(const TetMesh& mesh, const std::vector<double>& f) : FlowTracer(mesh, f, face_neighbours(mesh)) {}

FlowTracer::FlowTracer(const TetMesh& mesh, const std::vector<double>& f, std::vector<std::array<int, 4>> neighbours)
    : mesh_(mesh), f_(f), range_(mesh.tets.size()), bary_(mesh.tets.size()), grad_(mesh.tets.size()),
      neighbour_(std::move(neighbours)) {
  const auto& X = mesh.points;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    const Vec a = sub(X[v[1]], X[v[0]]), b = sub(X[v[2]], X[v[0]]), c = sub(X[v[3]], X[v[0]]);
    // Rows of the inverse of [a b c] (columns): cross products over the determinant.
    const Vec r0{b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
    const Vec r1{c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
    const Vec r2{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double det = dot(a, r0);
    auto& B = bary_[t];
    for (int k = 0; k < 3; ++k) B[k] = r0[k] / det, B[3 + k] = r1[k] / det, B[6 + k] = r2[k] / det;
    Vec g{0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c3 = 0; c3 < 3; ++c3) g[c3] += (f[v[k + 1]] - f[v[0]]) * B[3 * k + c3];
    grad_[t] = g;
    double lo = 2, hi = -1;
    for (int i : v) lo = std::min(lo, f[i]), hi = std::max(hi, f[i]);
    range_[t] = {lo, hi};
  }
  // Tets around each vertex (compressed rows).
  star_offset_.assign(mesh.points.size() + 1, 0);
  for (const auto& v : mesh.tets)
    for (int i : v) ++star_offset_[i + 1];
  for (std::size_t i = 0; i < mesh.points.size(); ++i) star_offset_[i + 1] += star_offset_[i];
  star_.resize(4 * mesh.tets.size());
  {
    std::vector<int> fill(star_offset_.begin(), star_offset_.end() - 1);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      for (int i : mesh.tets[t]) star_[fill[i]++] = static_cast<int>(t);
  }
}

double FlowTracer::gradient_norm(int tet) const { return norm(grad_[tet]); }

Vec FlowTracer::bary_grad(int tet, int k) const {
  const auto& B = bary_[tet];
  if (k > 0) return {B[3 * (k - 1)], B[3 * (k - 1) + 1], B[3 * (k - 1) + 2]};
  return {-(B[0] + B[3] + B[6]), -(B[1] + B[4] + B[7]), -(B[2] + B[5] + B[8])};
}

// The direction the flow takes from p in tet t: t's gradient projected onto the tangent cone of the faces p lies
// on (the best feasible projection onto the span complement of a subset of their normals), and how far it can go
// before leaving t. Returns false when p is not in t (beyond the tolerance) or no direction increases f.
bool FlowTracer::plan(int t, const Point3& p, Plan& out) const {
  const auto& v = mesh_.tets[t];
  const Vec rel = sub(p, mesh_.points[v[0]]);
  std::array<Vec, 4> n;  // barycentric gradients: n[k] points away from face k, into the tet
  for (int k = 0; k < 4; ++k) n[k] = bary_grad(t, k);
  std::array<double, 4> lam;
  lam[1] = dot(n[1], rel), lam[2] = dot(n[2], rel), lam[3] = dot(n[3], rel);
  lam[0] = 1 - lam[1] - lam[2] - lam[3];
  int on[4], non = 0;
  // The corner with the largest barycentric coordinate: every tet containing p contains it.
  out.corner = v[std::max_element(lam.begin(), lam.end()) - lam.begin()];
  for (int k = 0; k < 4; ++k) {
    if (lam[k] < -100 * on_face_tol) return false;
    if (lam[k] <= on_face_tol) on[non++] = k;
  }
  const Vec& g = grad_[t];
  const double gn = norm(g);
  if (!(gn > 0)) return false;
  out.blocked = -1;
  for (int i = 0; i < non; ++i)
    if (dot(n[on[i]], g) < -1e-12 * gn * norm(n[on[i]]) && out.blocked < 0) out.blocked = on[i];
  Vec d = g;
  if (out.blocked >= 0) {
    double best = -1;
    Vec chosen{0, 0, 0};
    for (int mask = 1; mask < (1 << non); ++mask) {
      Vec basis[3];
      int nb = 0;
      for (int i = 0; i < non; ++i) {
        if (!(mask & (1 << i))) continue;
        Vec w = n[on[i]];
        for (int j = 0; j < nb; ++j) w = axpy(-dot(w, basis[j]), basis[j], w);
        const double wn = norm(w);
        if (wn > 1e-12 * norm(n[on[i]])) basis[nb++] = {w[0] / wn, w[1] / wn, w[2] / wn};
      }
      Vec q = g;
      for (int j = 0; j < nb; ++j) q = axpy(-dot(q, basis[j]), basis[j], q);
      bool feasible = true;
      for (int i = 0; i < non; ++i)
        if (dot(n[on[i]], q) < -1e-12 * gn * norm(n[on[i]])) feasible = false;
      const double q2 = dot(q, q);
      if (feasible && q2 > best) best = q2, chosen = q;
    }
    if (!(best > 1e-20 * gn * gn)) return false;
    d = chosen;
  }
  out.d = d;
  out.dn = norm(d);
  out.rate = dot(g, d);
  if (!(out.rate > 0)) return false;
  out.s_exit = std::numeric_limits<double>::infinity();
  out.exit_face = -1;
  for (int k = 0; k < 4; ++k) {
    const double r = dot(n[k], d);
    if (!(r < -1e-12 * out.dn * norm(n[k]))) continue;  // not moving towards face k (or sliding along it)
    const double sk = std::max(lam[k], 0.0) / -r;
    if (sk < out.s_exit) out.s_exit = sk, out.exit_face = k;
  }
  return true;
}

FlowLine FlowTracer::trace(int t, const Point3& start, double target, double max_length) const {
  FlowLine line;
  Point3 p = start;
  auto value = [&](int tet, const Point3& q) {
    const auto& v = mesh_.tets[tet];
    return f_[v[0]] + dot(grad_[tet], sub(q, mesh_.points[v[0]]));
  };
  auto moves = [&](const Plan& P) { return P.s_exit * P.dn > 1e-13 * (1 + norm(p)); };
  auto stop = [&]() -> FlowLine& {
    line.end = p;
    line.end_tet = t;
    return line;
  };
  while (line.steps < max_steps) {
    ++line.steps;
    const double fp = value(t, p);
    line.end_value = fp;
    if (fp >= target) return stop();
    Plan P;
    const bool ok = plan(t, p, P);
    if (!ok || P.blocked >= 0 || !moves(P)) {
      // On a face, edge or vertex that t's gradient leaves through (or stuck in t): among the tets containing p
      // (all contain the corner of t nearest p), one whose own gradient enters it freely, with the largest rate;
      // else the one whose cone-projected flow (sliding along the boundary or a sliding face) is fastest.
      const int corner = P.corner >= 0 ? P.corner : mesh_.tets[t][0];
      int best = -1;
      bool best_free = false;
      Plan chosen;
      for (int k = star_offset_[corner]; k < star_offset_[corner + 1]; ++k) {
        const int c = star_[k];
        Plan Q;
        if (!plan(c, p, Q) || !moves(Q)) continue;
        const bool free = Q.blocked < 0;
        if (best < 0 || (free && !best_free) || (free == best_free && Q.rate > chosen.rate))
          best = c, best_free = free, chosen = Q;
      }
      if (best < 0) break;
      t = best;
      P = chosen;
    }
    double s = (target - fp) / P.rate;
    bool at_target = true, at_budget = false;
    const double s_budget = (max_length - line.length) / P.dn;
    if (s_budget < s) s = s_budget, at_target = false, at_budget = true;
    int exit_face = -1;
    if (P.s_exit < s) s = P.s_exit, exit_face = P.exit_face, at_target = at_budget = false;
    p = axpy(s, P.d, p);
    line.length += s * P.dn;
    if (at_target) {
      line.end_value = target;
      return stop();
    }
    if (at_budget) {
      line.end_value = value(t, p);
      return stop();
    }
    if (exit_face >= 0 && neighbour_[t][exit_face] >= 0) t = neighbour_[t][exit_face];
  }
  line.stalled = true;
  return stop();
}

std::vector<std::pair<int, Point3>> FlowTracer::seeds(double c, std::size_t max_seeds) const {
  std::vector<int> crossed;
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
    if (range_[t][0] < c && c <= range_[t][1]) crossed.push_back(static_cast<int>(t));
  std::vector<int> chosen;
  if (crossed.size() <= max_seeds) {
    chosen = crossed;
  } else {
    const std::size_t slow = max_seeds / 4;
    std::vector<int> order = crossed;
    std::partial_sort(order.begin(), order.begin() + slow, order.end(),
                      [&](int x, int y) { return dot(grad_[x], grad_[x]) < dot(grad_[y], grad_[y]); });
    chosen.assign(order.begin(), order.begin() + slow);
    std::sort(chosen.begin(), chosen.end());
    // The others by a fixed pseudo-random priority per tet, so nearby levels share most of their sample (a
    // stride would pick a different set whenever one tet enters or leaves the crossed list).
    const double keep = double(max_seeds - slow) / double(crossed.size());
    for (int t : crossed) {
      std::uint64_t h = std::uint64_t(t) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 31, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 29;
      if (double(h >> 11) * 0x1.0p-53 < keep && !std::binary_search(chosen.begin(), chosen.begin() + slow, t))
        chosen.push_back(t);
    }
  }
  std::vector<std::pair<int, Point3>> out;
  out.reserve(chosen.size());
  for (int t : chosen) {
    const auto& v = mesh_.tets[t];
    Point3 sum{0, 0, 0};
    int count = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        int a = v[i], b = v[j];
        if ((f_[a] < c) == (f_[b] < c)) continue;
        if (f_[a] >= c) std::swap(a, b);  // a below, b above (as in level_set)
        const double w = (c - f_[a]) / (f_[b] - f_[a]);
        for (int k = 0; k < 3; ++k) sum[k] += mesh_.points[a][k] + w * (mesh_.points[b][k] - mesh_.points[a][k]);
        ++count;
      }
    out.push_back({t, {sum[0] / count, sum[1] / count, sum[2] / count}});
  }
  return out;
}

FlowGap FlowTracer::gap(double a, double b, std::size_t max_seeds) const {
  const auto starts = seeds(a, max_seeds);
  std::vector<FlowLine> lines(starts.size());
  const double target = std::min(b, 1.0);
  tbb::parallel_for(std::size_t(0), starts.size(), [&](std::size_t i) {
    lines[i] = trace(starts[i].first, starts[i].second, target, std::numeric_limits<double>::infinity());
  });
  FlowGap out;
  out.seeds = starts.size();
  const bool top = b >= 1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool reached = !lines[i].stalled;
    if (!reached) ++out.stalled;
    if ((reached || top) && lines[i].length > out.epsilon) {
      out.epsilon = lines[i].length;
      for (int k = 0; k < 3; ++k) out.longest_from[k] = starts[i].second[k];
    }
  }
  return out;
}

double FlowTracer::reach(double a, double E, std::size_t max_seeds) const {
  const auto starts = seeds(a, max_seeds);
  std::vector<FlowLine> lines(starts.size());
  tbb::parallel_for(std::size_t(0), starts.size(),
                    [&](std::size_t i) { lines[i] = trace(starts[i].first, starts[i].second, 1.0, E); });
  double b = 2;
  for (const auto& l : lines)
    if (!l.stalled && l.end_value < 1 && l.length >= E * (1 - 1e-12)) b = std::min(b, l.end_value);
  return b;
}

EpsilonSpacing epsilon_spacing(const FlowTracer& tracer, double E, int max_levels, std::size_t max_seeds, double from,
                               double to) {
  EpsilonSpacing out;
  out.start_level = from;
  double a = out.start_level;
  while (true) {
    const double b = tracer.reach(a, E, max_seeds);
    if (b >= to) break;
    // A line that cannot move (E far below the mesh size) would stop the sweep: always advance a little.
    const double next = std::max(b, a + 1e-9);
    out.levels.push_back(next);
    if (static_cast<int>(out.levels.size()) > max_levels)
      throw InputError("--epsilon: " + std::to_string(E) + " needs more than --max-slices " + std::to_string(max_levels) +
                       " slices (reached f = " + std::to_string(next) + ")");
    a = next;
  }
  return out;
}

}  // namespace gsm::mesh
