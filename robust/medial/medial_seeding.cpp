#include "robust/medial/medial_seeding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace gsm {

namespace {

constexpr std::uint32_t leaf_size = 8;

// Squared distance from p to the box [lo, hi].
double box_distance2(const double lo[2], const double hi[2], Vec2 p) {
  double s = 0;
  for (int a = 0; a < 2; ++a) {
    const double d = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0.0);
    s += d * d;
  }
  return s;
}

double segment_distance(Vec2 a, Vec2 b, Vec2 p) {
  const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = p[0] - (a[0] + t * ex), dy = p[1] - (a[1] + t * ey);
  return std::sqrt(dx * dx + dy * dy);
}

// Largest <x - origin, dir> over the box.
double box_max_along(const double lo[2], const double hi[2], Vec2 origin, Vec2 dir) {
  double s = 0;
  for (int a = 0; a < 2; ++a) s += std::max((lo[a] - origin[a]) * dir[a], (hi[a] - origin[a]) * dir[a]);
  return s;
}

}  // namespace

MedialSamples::MedialSamples(std::vector<MedialSample> samples, std::vector<double> periods, double tiny2)
    : samples_(std::move(samples)), periods_(std::move(periods)), tiny2_(tiny2) {
  const std::size_t n = samples_.size();
  begin_.assign(periods_.size() + 1, n);
  for (std::size_t i = n; i-- > 0;) begin_[samples_[i].curve] = i;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = samples_[i].c, b = samples_[step(i, 1)].c;
    max_chord_ = std::max(max_chord_, std::hypot(b[0] - a[0], b[1] - a[1]));
    reach_ = std::max({reach_, std::fabs(a[0]), std::fabs(a[1])});
  }
  px_.resize(n), py_.resize(n);
  for (std::size_t i = 0; i < n; ++i) px_[i] = samples_[i].c[0], py_[i] = samples_[i].c[1];
  nodes_.reserve(2 * n / leaf_size + 2 * periods_.size());
  if (n > 0) build(0, static_cast<std::uint32_t>(n));
}

std::int32_t MedialSamples::build(std::uint32_t begin, std::uint32_t end) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  Node node;
  node.begin = begin, node.end = end;
  node.lo[0] = node.lo[1] = std::numeric_limits<double>::infinity();
  node.hi[0] = node.hi[1] = -std::numeric_limits<double>::infinity();
  node.a = samples_[begin].c, node.b = samples_[end - 1].c;
  node.thickness = 0;
  for (std::uint32_t k = begin; k < end; ++k) {
    const Vec2 p = samples_[k].c;
    for (int a = 0; a < 2; ++a) node.lo[a] = std::min(node.lo[a], p[a]), node.hi[a] = std::max(node.hi[a], p[a]);
    node.thickness = std::max(node.thickness, segment_distance(node.a, node.b, p));
  }
  std::uint32_t mid = begin + (end - begin) / 2;
  const bool several_curves = samples_[begin].curve != samples_[end - 1].curve;
  if (several_curves) {
    // The curve boundary nearest the middle.
    std::uint32_t best = end;
    for (std::size_t k = samples_[begin].curve + 1; k <= samples_[end - 1].curve; ++k) {
      const auto b = static_cast<std::uint32_t>(begin_[k]);
      if (best == end || (b > mid ? b - mid : mid - b) < (best > mid ? best - mid : mid - best)) best = b;
    }
    mid = best;
  }
  if (several_curves || end - begin > leaf_size) {
    node.left = build(begin, mid);
    node.right = build(mid, end);
  }
  nodes_[static_cast<std::size_t>(id)] = node;
  return id;
}

double MedialSamples::node_distance(const Node& node, Vec2 p) {
  return std::max(std::sqrt(box_distance2(node.lo, node.hi, p)),
                  segment_distance(node.a, node.b, p) - node.thickness);
}

double MedialSamples::slack2(Vec2 centre, double r) const {
  const double m = r + std::fabs(centre[0]) + std::fabs(centre[1]) + reach_;
  return 1e-9 * m * m;
}

std::size_t MedialSamples::step(std::size_t j, long d) const {
  const std::size_t k = samples_[j].curve, b = begin_[k];
  const long n = static_cast<long>(curve_size(k)), i = static_cast<long>(j - b) + d;
  return b + static_cast<std::size_t>(((i % n) + n) % n);
}

double MedialSamples::u_around(std::size_t j, long d) const {
  const std::size_t k = samples_[j].curve, b = begin_[k];
  const long n = static_cast<long>(curve_size(k)), i = static_cast<long>(j - b) + d;
  long q = i / n, r = i % n;
  if (r < 0) r += n, --q;
  return samples_[b + static_cast<std::size_t>(r)].u + static_cast<double>(q) * periods_[k];
}

DiskFoot MedialSamples::foot(std::size_t i) const {
  const auto& s = samples_[i];
  return {s.u, s.c, s.n, s.kappa, static_cast<long>(i), s.curve};
}

double MedialSamples::rho(const DiskFoot& f, std::size_t j) const {
  if (static_cast<long>(j) == f.self) return f.kappa > 0 ? 1.0 / f.kappa : no_disk_radius;
  return tangent_disk_radius(f, samples_[j].c, tiny2_);
}

std::size_t MedialSamples::partner(const DiskFoot& f, std::size_t hint) const {
  const double self_value = f.kappa > 0 ? 1.0 / f.kappa : no_disk_radius;
  double best = rho(f, hint);
  std::size_t best_j = hint;
  if (f.self >= 0 && (self_value < best || (self_value == best && static_cast<std::size_t>(f.self) < best_j)))
    best = self_value, best_j = static_cast<std::size_t>(f.self);
  search_partner(0, f, self_value, best, best_j);
  // All values are the no-disk sentinel: a scan's first minimum is sample 0.
  return best >= no_disk_radius ? 0 : best_j;
}

void MedialSamples::search_partner(std::int32_t id, const DiskFoot& f, double self_value, double& best,
                                   std::size_t& best_j) const {
  const Node& node = nodes_[static_cast<std::size_t>(id)];
  // Samples within sqrt(tiny2) of the foot count as the foot itself (value self_value). Their squared distances are
  // rounded by an ulp of the coordinates, far below the margin.
  const bool may_hold_foot =
      self_value <= best &&
      node_distance(node, f.c) <= std::sqrt(tiny2_) + 1e-9 * (reach_ + std::fabs(f.c[0]) + std::fabs(f.c[1]));
  if (!may_hold_foot) {
    if (best >= no_disk_radius) {
      // No finite disk yet: only samples on the inner side of the foot's tangent can give one.
      const double along_chord =
          std::max((node.a[0] - f.c[0]) * f.n[0] + (node.a[1] - f.c[1]) * f.n[1],
                   (node.b[0] - f.c[0]) * f.n[0] + (node.b[1] - f.c[1]) * f.n[1]) + node.thickness;
      const double reach = std::min(box_max_along(node.lo, node.hi, f.c, f.n), along_chord);
      if (reach < -1e-9 * (reach_ + std::fabs(f.c[0]) + std::fabs(f.c[1]))) return;
    } else {
      // rho(q) <= best exactly when q lies in the closed disk of radius best tangent at the foot.
      const Vec2 centre{f.c[0] + best * f.n[0], f.c[1] + best * f.n[1]};
      const double bound2 = best * best + slack2(centre, best);
      if (box_distance2(node.lo, node.hi, centre) > bound2) return;
      const double d = segment_distance(node.a, node.b, centre) - node.thickness;
      if (d > 0 && d * d > bound2) return;
    }
  }
  if (node.left < 0) {
    for (std::size_t j = node.begin; j < node.end; ++j) {
      const double v = rho(f, j);
      if (v < best || (v == best && j < best_j)) best = v, best_j = j;
    }
    return;
  }
  // Nearer child first: its samples shrink the disk fastest.
  std::int32_t first = node.left, second = node.right;
  if (best < no_disk_radius) {
    const Vec2 centre{f.c[0] + best * f.n[0], f.c[1] + best * f.n[1]};
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    if (box_distance2(r.lo, r.hi, centre) < box_distance2(l.lo, l.hi, centre)) std::swap(first, second);
  }
  search_partner(first, f, self_value, best, best_j);
  search_partner(second, f, self_value, best, best_j);
}

std::size_t MedialSamples::walk(const DiskFoot& f, std::size_t j) const {
  double fj = rho(f, j);
  for (int guard = 0; guard < static_cast<int>(curve_size(samples_[j].curve)); ++guard) {
    const std::size_t l = step(j, -1), r = step(j, 1);
    const double fl = rho(f, l), fr = rho(f, r);
    if (fl < fj && fl <= fr) j = l, fj = fl;
    else if (fr < fj) j = r, fj = fr;
    else break;
  }
  return j;
}

bool MedialSamples::same_basin(const DiskFoot& f, std::size_t from, std::size_t target) const {
  if (rho(f, from) >= no_disk_radius) return false;
  const std::size_t w = walk(f, from);
  bool adjacent = false;
  if (samples_[w].curve == samples_[target].curve) {
    const long n = static_cast<long>(curve_size(samples_[w].curve));
    long d = std::labs(static_cast<long>(w) - static_cast<long>(target)) % n;
    d = std::min(d, n - d);
    adjacent = d <= 1;
  }
  return adjacent || rho(f, w) <= rho(f, target) * (1 + 1e-12);
}

bool MedialSamples::any_inside(Vec2 centre, double r2) const {
  return !nodes_.empty() && search_inside(0, centre, r2, slack2(centre, std::sqrt(std::max(r2, 0.0))));
}

bool MedialSamples::search_inside(std::int32_t id, Vec2 centre, double r2, double slack) const {
  const Node& node = nodes_[static_cast<std::size_t>(id)];
  const double d = node_distance(node, centre);
  if (d > 0 && d * d > r2 + slack) return false;
  if (node.left < 0) {
    for (std::uint32_t k = node.begin; k < node.end; ++k) {
      const double dx = px_[k] - centre[0], dy = py_[k] - centre[1];
      if (dx * dx + dy * dy < r2) return true;
    }
    return false;
  }
  return search_inside(node.left, centre, r2, slack) || search_inside(node.right, centre, r2, slack);
}

std::vector<std::size_t> MedialSamples::within(Vec2 centre, double r2) const {
  std::vector<std::size_t> out;
  if (!nodes_.empty()) search_within(0, centre, r2, slack2(centre, std::sqrt(std::max(r2, 0.0))), out);
  return out;  // in index order: leaves are visited left to right
}

void MedialSamples::search_within(std::int32_t id, Vec2 centre, double r2, double slack,
                                  std::vector<std::size_t>& out) const {
  const Node& node = nodes_[static_cast<std::size_t>(id)];
  const double d = node_distance(node, centre);
  if (d > 0 && d * d > r2 + slack) return;
  if (node.left < 0) {
    for (std::uint32_t k = node.begin; k < node.end; ++k) {
      const double dx = px_[k] - centre[0], dy = py_[k] - centre[1];
      if (dx * dx + dy * dy <= r2) out.push_back(k);
    }
    return;
  }
  search_within(node.left, centre, r2, slack, out);
  search_within(node.right, centre, r2, slack, out);
}

}  // namespace gsm
