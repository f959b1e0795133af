#pragma once
// Boundary samples of the fast path's shrinking-ball seeding (fast_medial.cpp) and the queries it makes of them:
// the maximal tangent disk of a foot against all samples (its partner sample), and which samples lie inside or near
// a disk. They are answered through a bounding-volume hierarchy over runs of consecutive samples: each node bounds
// its arc piece by a box and by a capsule around its chord (a thin arc lies within a hair of its chord, where a
// box's corners would reach into a disk tangent to the curve near the piece). A query visits O(log n) nodes on
// typical curves instead of scanning all n samples, which made the seeding O(n^2) in the number of spans.
//
// Every answer is the one a scan of all samples in index order gives, bit for bit: the tree only skips nodes that
// provably hold no sample that could change it (with a safety margin far above rounding), and per-sample values use
// the scan's formulas.
//
// A region's boundary is several closed curves: their samples lie one curve after the other, each curve's in
// increasing u over its own period. Disk queries see the samples of all curves; neighbours (walk, same_basin,
// step, u_around) are taken cyclically along a sample's own curve, and no tree node below the curves' level holds
// samples of two curves (its chord would join them).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference/core/vec2.hpp"

namespace gsm {

// rho of a sample on the far side of the foot's tangent: no disk tangent there passes through it.
constexpr double no_disk_radius = 1e300;

struct MedialSample {
  double u;
  Vec2 c, t, n;  // point, unit tangent, unit inward normal
  double kappa;
  std::size_t curve;  // the boundary curve it lies on
};

// Foot of a tangent disk: point, unit inward normal, curvature; `self` is its sample index, or -1 off the samples.
struct DiskFoot {
  double u;
  Vec2 c, n;
  double kappa;
  long self;
  std::size_t curve;
};

// Radius of the disk tangent to the curve at foot f (centre on f's inward normal) whose circle passes through q:
// rho = |q - f|^2 / (2 <q - f, n>). Points closer to the foot than sqrt(tiny2) give the osculating radius.
inline double tangent_disk_radius(const DiskFoot& f, Vec2 q, double tiny2) {
  const double dx = q[0] - f.c[0], dy = q[1] - f.c[1];
  const double d2 = dx * dx + dy * dy;
  if (d2 < tiny2) return f.kappa > 0 ? 1.0 / f.kappa : no_disk_radius;
  const double den = 2 * (dx * f.n[0] + dy * f.n[1]);
  return den > 0 ? d2 / den : no_disk_radius;
}

class MedialSamples {
 public:
  MedialSamples() = default;
  // Samples grouped by curve (curve 0 first, every curve present), each curve's in increasing u over one period,
  // periods[k] that of curve k; tiny2 as in tangent_disk_radius.
  MedialSamples(std::vector<MedialSample> samples, std::vector<double> periods, double tiny2);

  std::size_t size() const { return samples_.size(); }
  const MedialSample& operator[](std::size_t i) const { return samples_[i]; }
  std::size_t curve_count() const { return periods_.size(); }
  // The samples of curve k: indices curve_begin(k) .. curve_begin(k + 1) - 1.
  std::size_t curve_begin(std::size_t k) const { return begin_[k]; }
  std::size_t curve_size(std::size_t k) const { return begin_[k + 1] - begin_[k]; }
  double period(std::size_t k) const { return periods_[k]; }
  // The sample d steps from sample j along j's curve, cyclically.
  std::size_t step(std::size_t j, long d) const;
  // u of that sample, extended periodically from j's period (below u_j for d < 0, above for d > 0).
  double u_around(std::size_t j, long d) const;
  // Largest distance between consecutive samples of a curve.
  double max_chord() const { return max_chord_; }
  double tiny2() const { return tiny2_; }

  DiskFoot foot(std::size_t i) const;
  // rho(f, sample j); the foot's own sample gives the osculating radius.
  double rho(const DiskFoot& f, std::size_t j) const;
  // The sample of least rho(f, .), the lowest index among equal values: the maximal tangent disk at f touches the
  // sampled curve there. `hint` (a sample near the expected answer) only speeds the search up.
  std::size_t partner(const DiskFoot& f, std::size_t hint) const;
  // Discrete local minimum of rho(f, .) reached by walking downhill from sample j.
  std::size_t walk(const DiskFoot& f, std::size_t j) const;
  // Whether walking downhill from `from` ends at `target` (or its neighbour on its curve, or a value as low).
  bool same_basin(const DiskFoot& f, std::size_t from, std::size_t target) const;

  // Whether some sample q has |q - centre|^2 < r2.
  bool any_inside(Vec2 centre, double r2) const;
  // Indices, ascending, of the samples q with |q - centre|^2 <= r2.
  std::vector<std::size_t> within(Vec2 centre, double r2) const;

 private:
  struct Node {
    double lo[2], hi[2];  // box of the samples begin..end-1
    Vec2 a, b;            // chord from the first to the last sample
    double thickness;     // largest distance of a sample from the chord
    std::uint32_t begin, end;
    std::int32_t left = -1, right = -1;
  };
  // A lower bound on the distance from p to any sample of the node.
  static double node_distance(const Node& node, Vec2 p);
  // Nodes holding samples of several curves are split at a curve boundary, the others in half.
  std::int32_t build(std::uint32_t begin, std::uint32_t end);
  void search_partner(std::int32_t node, const DiskFoot& f, double self_value, double& best, std::size_t& best_j) const;
  bool search_inside(std::int32_t node, Vec2 centre, double r2, double slack) const;
  void search_within(std::int32_t node, Vec2 centre, double r2, double slack, std::vector<std::size_t>& out) const;
  // A margin on squared distances of magnitude r far above their rounding: nodes are skipped only beyond it.
  double slack2(Vec2 centre, double r) const;

  std::vector<MedialSample> samples_;
  std::vector<double> periods_;
  std::vector<std::size_t> begin_;  // curve k's first sample; begin_.back() = size()
  double max_chord_ = 0, tiny2_ = 0;
  double reach_ = 0;  // largest coordinate magnitude of any sample
  std::vector<Node> nodes_;
  std::vector<double> px_, py_;  // sample points, structure of arrays
};

}  // namespace gsm
