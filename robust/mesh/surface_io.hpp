#pragma once
// Reads OFF/OBJ/PLY/STL through CGAL IO and validates what TetGen and the slicer rely on.
#include <string>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

// parse_surface + validate_surface.
SurfaceMesh read_surface(const std::string& path);

inline constexpr double min_relative_thickness = 1e-6;

// Parses the file (counts in its header checked against the file size before anything is allocated) (extension decides the format) into triangles without checking them.
SurfaceMesh parse_surface(const std::string& path);

// Throws gsm::InputError("<path>: <problem>") unless the file holds one closed, edge- and vertex-manifold,
// consistently oriented triangle mesh with finite coordinates, no degenerate faces, no unused vertices and no
// self-intersections, and not too thin for TetGen: the mean thickness 3 * volume / area must be at least
// min_relative_thickness of the bounding-box diagonal (TetGen's coplanarity tolerance is 1e-8 relative; thinner
// solids crash it). Inward-oriented meshes are flipped to outward. `origin` names the data in messages.
void validate_surface(SurfaceMesh& mesh, const std::string& origin);

}  // namespace gsm::mesh
