#pragma once
// LSCM flattening of one slice component.
#include <string>

#include "robust/mesh/level_set.hpp"

namespace gsm::mesh {

struct Flattening {
  std::vector<Point2> uv;     // one per component vertex, same units as the 3D mesh (total areas equal)
  std::size_t flipped = 0;    // triangles with non-positive signed area in uv
  std::string failure;        // non-empty when CGAL could not parameterize
  bool ok() const { return failure.empty() && flipped == 0; }
};

// The component must have at least one boundary loop (holes allowed: LSCM has a free boundary). The result is
// oriented so that uv triangles are counter-clockwise.
Flattening flatten_lscm(const SliceMesh& mesh);

}  // namespace gsm::mesh
