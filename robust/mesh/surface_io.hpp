#pragma once
// Reads OFF/OBJ/PLY/STL through CGAL IO and validates what TetGen and the slicer rely on.
#include <string>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

// parse_surface + validate_surface.
SurfaceMesh read_surface(const std::string& path);

// Parses the file (extension decides the format) into triangles without checking them.
SurfaceMesh parse_surface(const std::string& path);

// Throws gsm::InputError("<path>: <problem>") unless the file holds one closed, edge- and vertex-manifold,
// consistently oriented triangle mesh with finite coordinates, no degenerate faces, no unused vertices and no
// self-intersections. Inward-oriented meshes are flipped to outward. `origin` names the data in messages.
void validate_surface(SurfaceMesh& mesh, const std::string& origin);

}  // namespace gsm::mesh
