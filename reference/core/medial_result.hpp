#pragma once
// The result vocabulary of both paths: transition points of a medial axis, schema gsm.medial/1.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reference/core/vec2.hpp"

namespace gsm {

enum class PointType { end, distance_critical, junction };
enum class EndKind { smooth, knot };  // knot: curvature peaks on a knot where dκ/du jumps sign (or κ jumps, p = 2)
enum class Role { source, sink };     // radius has a local minimum (source) / maximum (sink) along the medial axis
// certified: proven (exact path only); converged: a double-precision Newton root that met its stopping test
// (fast path), no proof; degenerate: left undecided, with a reason.
enum class Status { certified, converged, degenerate };

// A closed interval as outward-rounded decimal strings: lo <= true value <= hi.
struct DecimalInterval {
  std::string lo, hi;
};

struct FootEnclosure {
  DecimalInterval u;
  std::array<DecimalInterval, 2> point;
};

struct Enclosure {
  std::array<DecimalInterval, 2> center;
  DecimalInterval radius;
  std::vector<FootEnclosure> feet;
};

struct Foot {
  double u = 0;  // parameter in the input curve's own parametrization (also when the curve was reversed)
  Vec2 point{};
  int curve = 0;  // a region's boundary curve the foot lies on: 0 the outer curve, 1 + i holes[i]
};

struct TransitionPoint {
  std::string id;  // E0.., D0.., J0.. in the deterministic order of the result
  PointType type = PointType::end;
  std::optional<EndKind> kind;  // end points only
  std::optional<Role> role;     // distance-critical points only
  Vec2 center{};
  double radius = 0;
  std::vector<Foot> feet;  // sorted by (curve, u)
  std::optional<Enclosure> enclosure;  // exact mode only
  Status status = Status::certified;
  std::string reason;  // why a point is degenerate
  // Degenerate points from undecided search boxes: centre, radius and feet are estimates from the box, not
  // solutions (a degenerate junction's centre can lie outside the shape); the enclosure, when present, bounds every
  // candidate of the box (feet: the box's parameter intervals; centre and radius: every disk they admit).
  bool approximate = false;
};

// One medial curve between two transition points; samples carry the medial axis transform [x, y, r, u1, u2]
// (center, radius, both feet in the input's parametrization), from `from` to `to`.
struct MedialEdge {
  std::string from, to;
  std::vector<std::array<double, 5>> samples;
  // A region's: the curves u1 and u2 lie on (0 the outer curve, 1 + i holes[i]); an edge's feet never change curve.
  // Written as "curves" only for regions, like a foot's "curve".
  std::array<int, 2> curves{0, 0};
};

struct MedialResult {
  std::string mode;  // "exact" or "fast" (this project's paths), "external" (any other implementation's result)
  bool reversed = false;  // the input was clockwise and was reversed before solving
  // A region with holes: per hole, whether its input ran counter-clockwise and was reversed (holes are solved
  // clockwise). Not empty: the result is a region's, and every foot carries its "curve".
  std::vector<bool> holes_reversed;
  double diagonal = 0;    // bounding-box diagonal of the control polygon
  // Exact mode: every budget and precision cap the solver ran under (ExactLimits, plus the working precision), so
  // a degenerate verdict says under which limits it was reached. Empty (not written) in fast mode.
  std::vector<std::pair<std::string, double>> limits;
  std::vector<TransitionPoint> points;
  std::vector<MedialEdge> edges;  // empty when not computed; written only when present
  std::vector<std::string> notes;  // what the result's producer wants a reader to know (e.g. unconfirmed edges)
};

const char* to_string(PointType t);
const char* to_string(EndKind k);
const char* to_string(Role r);
const char* to_string(Status s);

// Sorts points by type (end, distance_critical, junction), then by feet, and assigns ids E0.., D0.., J0...
void canonicalize(MedialResult& result);

std::string to_json_text(const MedialResult& result);
// Reads a gsm.medial/1 document; throws InputError naming the origin and the offending field.
MedialResult medial_result_from_json_text(const std::string& text, const std::string& origin);

}  // namespace gsm
