#pragma once
// The slice's mid-structure M_i = G(N_i, E_i) (paper Sec. 5.4): the medial graph simplified with a threshold ε.
// Leaf edges smaller than ε are deleted, internal ones shorter than ε contracted (junctions may then have degree
// > 3), nodes of degree 2 (distance-critical points, junctions left with two edges) merged away; when every edge is
// shorter than ε the structure contracts to the region's centroid. The medial graph of a region with h holes has h
// independent cycles: an edge on a cycle is contracted only when its shortest cycle is shorter than ε (the cycle
// then goes as a whole; a long cycle of short edges stays, down to a single node with a loop edge; cycles are
// measured with the edges contracted so far, so one hole's short cycle going leaves a neighbouring hole's long
// cycle, which shared an edge with it, its length), so the centroid is reached only when no cycle of length ε or
// more is left. Works on either path's result, once it has
// edges.
// A leaf edge's size is its erosion thickness by default (ours), its length as in the paper on request.
#include <functional>
#include <string>
#include <vector>

#include "reference/core/curve.hpp"
#include "reference/core/fast_curve.hpp"
#include "reference/core/medial_result.hpp"

namespace gsm {

struct MidNode {
  std::string id;    // N0, N1, ...
  std::string type;  // "end", "junction", "centroid"
  Vec2 center{};
  double radius = 0;
  std::vector<Foot> feet;           // every foot of the transition points merged into this node
  std::vector<std::string> merged;  // ids of those transition points
};

struct MidEdge {
  std::string from, to;
  double length = 0;
  std::vector<std::array<double, 5>> samples;  // [x, y, r, u1, u2] from `from` to `to`
  // Per sample, the curves of its u1 and u2 (a region's, written as "curves"; they change where two medial edges
  // were joined at a point merged away).
  std::vector<std::array<int, 2>> curves;
};

// How a leaf edge is measured against ε. `erosion`: its length less the growth of the radius along it, from the leaf
// to its inner end (the depth of the boundary feature it stands for: a blunt corner's branch, whose disks grow
// about as fast as they move, is thin however long; a protrusion's keeps its length). `length`: the paper's rule.
enum class LeafMeasure { erosion, length };
const char* to_string(LeafMeasure m);
LeafMeasure leaf_measure_from_string(const std::string& text);  // throws InputError naming the value

struct MidStructure {
  double epsilon = 0;
  LeafMeasure leaf_measure = LeafMeasure::erosion;
  std::string mode;  // of the medial result it came from
  bool region = false;  // it came from a region's result: feet carry their curve (written as "curve")
  std::vector<MidNode> nodes;
  std::vector<MidEdge> edges;
};

// Length in ε's units per length in the curve's at a point of the plane (a slice's flattening is conformal, not
// isometric: ε is a 3D length).
using LengthScale = std::function<double(const Vec2&)>;

// `result` must carry edges (a single point needs none). `centroid` and `centroid_radius` place the node a
// structure with only short edges contracts to. Throws InputError when the result has no edges to simplify.
// `keep_holes`: a hole's cycle shorter than ε contracts down to a loop at one node but no further (the sweep: the
// solid's topology must not change with ε from one slice to the next). `keep_one_edge`: simplification stops at
// one edge between two end points instead of contracting to the centroid (the sweep's near_circle_axis rule: a
// near-circular slice in a run of one-edge slices keeps its axis). `length_scale`: what an edge's length, a
// cycle's and a leaf's radius growth are multiplied by, point by point, before they are compared with ε (none: 1);
// the written edge lengths stay in the curve's units.
MidStructure simplify_medial_graph(const MedialResult& result, double epsilon, const Vec2& centroid,
                                   double centroid_radius, LeafMeasure leaf_measure = LeafMeasure::erosion,
                                   bool keep_holes = false, bool keep_one_edge = false,
                                   const LengthScale& length_scale = {});

// An edge between two end points eroded from both: its length less the growth of the radius from each end to its
// widest disk, in ε's units (`length_scale` as above). A near-circle's axis erodes to about its long extent less its
// short one, however long the axis between its two flattest spots is.
double eroded_length(const MidEdge& edge, const LengthScale& length_scale = {});

// Area centroid of the region a counter-clockwise (or clockwise) closed spline bounds.
Vec2 region_centroid(const BSplineCurve<double>& curve);
// Area centroid of a region with holes: the outer curve's region less the holes' (each curve oriented, the region on
// its left, so the holes' areas and moments come out negative).
Vec2 region_centroid(const FastRegion& region);

std::string to_json_text(const MidStructure& m);

}  // namespace gsm
