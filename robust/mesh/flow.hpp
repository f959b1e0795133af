#pragma once
// Gradient-flow lines of the P1 harmonic function on a tet mesh, and the slice spacing eps_i they define
// (paper Sec. 4.1: eps_i is the longest gradient-flow path from slice i to slice i+1). See docs/slices.md.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

struct FlowLine {
  double length = 0;     // arc length travelled
  double end_value = 0;  // f where the line stopped
  bool stalled = false;  // stopped before its target: no direction of increasing f (a vertex or edge where every
                         // neighbouring tet's flow points back), or the step budget ran out
  int steps = 0;
  Point3 end{};          // where the line stopped (the sweep carries foot points along it)
  int end_tet = -1;      // a tet containing `end`
};

struct FlowGap {
  double epsilon = 0;        // the longest flow line from level a that reached level b
  std::size_t seeds = 0;     // flow lines traced
  std::size_t stalled = 0;   // lines that stopped below b (not counted in epsilon, except when b is the top, f = 1)
  double longest_from[3] = {0, 0, 0};  // where the longest one started
};

// Streamlines of grad f where f is linear on each tet (so grad f is constant per tet): a line is a polyline that
// runs straight through a tet along its gradient and turns at tet faces. At a face where the tet's gradient leaves
// and the neighbour's gradient points back (a sliding face) or where there is no neighbour (the mesh boundary),
// the direction is the projection of the gradient onto the tangent cone of the faces the point lies on (the
// boundary face, or the edge of two faces), i.e. the line slides along the boundary as the projected gradient
// flow does. Lines stop at a target level, at a length budget, or when they stall.
class FlowTracer {
 public:
  // Keeps a reference to `mesh` (which must outlive the tracer) and a copy of f.
  FlowTracer(const TetMesh& mesh, const std::vector<double>& f);
  // The same with the mesh's face_neighbours computed by the caller (gsm slices does it while f is being solved).
  FlowTracer(const TetMesh& mesh, const std::vector<double>& f, std::vector<std::array<int, 4>> neighbours);
  // For each tet, the tet across the face opposite corner k (face_neighbours), for other users of the adjacency.
  const std::vector<std::array<int, 4>>& neighbours() const { return neighbour_; }

  // Follows the flow from point p inside (or on) tet `tet` until f >= target, length >= max_length, or a stall.
  FlowLine trace(int tet, const Point3& p, double target, double max_length) const;

  // Seed points on level c: one per tet that the level crosses (f_min < c <= f_max), at the centroid of the level
  // polygon in that tet (a point of the slice inside the tet). When there are more than max_seeds, keeps the
  // max_seeds / 4 tets with the smallest |grad f| (where flow lines are longest) and about 3 max_seeds / 4 of the rest,
  // chosen by a fixed pseudo-random priority per tet (so nearby levels share most of their seeds).
  std::vector<std::pair<int, Point3>> seeds(double c, std::size_t max_seeds) const;

  // Longest flow path from level a to level b (b >= 1 means up to the top: lines end where they stall near the
  // f = 1 set and all count).
  FlowGap gap(double a, double b, std::size_t max_seeds) const;

  // The largest b such that every seed line from level a reaches b within length E: each seed is traced with
  // budget E and b is the lowest end value among those that used it up. Returns >= 1 when every line reaches
  // the top within E. Lines that stall below their budget do not bound b (they reach no higher slice).
  double reach(double a, double E, std::size_t max_seeds) const;

  double gradient_norm(int tet) const;
  std::size_t tet_count() const { return grad_.size(); }

 using Vec = std::array<double, 3>;

 private:
  struct Plan {
    Vec d;                 // direction (not unit); f grows at `rate` per unit of the parameter
    double dn = 0, rate = 0, s_exit = 0;
    int exit_face = -1, blocked = -1, corner = -1;
  };
  bool plan(int tet, const Point3& p, Plan& out) const;
  Vec bary_grad(int tet, int k) const;

  const TetMesh& mesh_;
  std::vector<double> f_;  // a copy; the mesh must outlive the tracer
  std::vector<std::array<double, 2>> range_;  // per tet, the least and greatest f of its corners (seeds scans them)
  std::vector<std::array<double, 12>> bary_;  // gradients of barycentrics 1..3 (rows), barycentric 0 is minus their sum
  std::vector<Point3> grad_;
  std::vector<std::array<int, 4>> neighbour_;  // across the face opposite corner k; -1 on the boundary
  std::vector<int> star_offset_, star_;         // tets around each vertex
};

struct EpsilonSpacing {
  std::vector<double> levels;  // increasing, in (0, 1)
  double start_level = 0;      // where the sweep started
};

// Greedy sweep from f = `from` upward: each next level is reach(previous, E), so every gap but the last has its
// longest sampled flow line equal to E and the last one (to f = 1) at most E; no level can be removed without a gap
// exceeding E (merging two gaps of length E). Levels stop below `to`. Throws InputError when more than max_levels
// are needed.
EpsilonSpacing epsilon_spacing(const FlowTracer& tracer, double E, int max_levels, std::size_t max_seeds,
                               double from = 1e-6, double to = 1);

// Default number of seed lines per level.
inline constexpr std::size_t default_flow_seeds = 20000;

}  // namespace gsm::mesh
