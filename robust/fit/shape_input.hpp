#pragma once
// Planar shapes to fit: MPEG-7 CE-Shape-1 contour files (.ctx, Freeman chain codes) and polygons in gsm.polygon/1:
//   {"schema":"gsm.polygon/1","points":[[x,y],...],"holes":[[[x,y],...],...]}
// (every loop closed implicitly, either orientation; `holes` optional: pairwise disjoint loops inside `points`).
#include <string>
#include <vector>

#include "reference/core/vec2.hpp"

namespace gsm {

struct ShapeHole {
  std::vector<Vec2> polygon;  // closed implicitly
  std::string name;           // for messages: "contour 94" (.ctx) or "holes[3]" (gsm.polygon/1)
  double area = 0;            // enclosed area (positive)
};

struct Shape {
  std::vector<Vec2> polygon;    // the outer boundary, closed implicitly
  std::vector<ShapeHole> holes;  // every inner contour of that boundary, in file order
  int islands = 0;              // .ctx contours inside a hole (separate pieces of foreground): not read
  std::string note;             // e.g. which contour of several was taken
};

// The largest outer contour of a .ctx file and the contours whose `parent` it is (its holes), pixel coordinates
// with y pointing up.
Shape read_ctx_shape(const std::string& path);
Shape read_polygon_json(const std::string& path);
// Dispatches on the extension (.ctx, otherwise gsm.polygon/1).
Shape read_shape(const std::string& path);

// Gaussian smoothing along a closed polygon (σ in vertices): takes pixel staircases down to the shape they
// sample before a fit, so steps do not become curvature wiggles and spurious medial branches.
std::vector<Vec2> smooth_closed_polygon(const std::vector<Vec2>& polygon, double sigma);
double polygon_area(const std::vector<Vec2>& polygon);  // signed: positive when counter-clockwise
// Largest distance from a vertex of `a` to the nearest vertex of `b` (both dense): how far smoothing moved it.
double max_vertex_deviation(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace gsm
