#pragma once
// Reading a gsm.slices/1 directory (docs/slices.md), the sweep's only input: the manifest, the tet mesh with f and
// each component's slice mesh (x y z, flattened u v, tet edge) and fitted curve. Every refusal is an InputError
// naming the file and the field or value.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::sweep {

struct ComponentEntry {
  int id = -1;
  std::vector<int> prev, next;  // linked component ids on the slices below and above
  std::string mesh;             // slice PLY, relative to the directory
  std::optional<std::string> curve;  // gsm.curve/1 in the uv plane; absent when the fit failed
  std::optional<std::string> region;  // gsm.region/1 (outer curve and holes) of a component with holes, when fitted
  int genus = 0, holes = 0;
  std::string note;
};

struct SliceEntry {
  int index = 0;
  double value = 0;    // the level u_i of f
  double epsilon = 0;  // longest gradient-flow path to the next level
  std::string placed;  // regular, below_critical, above_critical or refined
  // The mid-structure's threshold: the regular gap the level lies in (the sum of ε from its regular level up to the
  // next one; the last run, which ends at the top of the free range, at least the gap of the run below), so that
  // levels added at critical values or by refinement do not shrink the scale of the structure.
  double simplify_epsilon = 0;
  std::vector<ComponentEntry> components;
};

struct EventEntry {
  int below_slice = 0;  // events happen between slices below_slice and below_slice + 1
  std::string kind;
  std::vector<int> below, above, vertices;
};

struct Manifest {
  std::string directory;
  std::string input;    // the mesh the slices came from
  std::string tet_mesh; // path of tet_mesh.ply
  std::vector<SliceEntry> slices;
  std::vector<EventEntry> events;
  // Kind of each critical vertex gsm slices found (minimum, split, hole_born, ...), by tet mesh vertex id.
  std::map<int, std::string> critical_kinds;
};

// Throws InputError for a missing directory, unreadable or non-JSON manifest, wrong schema, and every field of
// the wrong type or out of range (slice indices not 0..n-1, levels not increasing, links to unknown ids).
Manifest read_manifest(const std::string& directory);

struct TetMeshWithF {
  mesh::TetMesh mesh;
  std::vector<double> f;
};
// tet_mesh.ply: ASCII PLY, vertex x y z f, element tetrahedron with vertex_indices (4 each).
TetMeshWithF read_tet_mesh(const std::string& path);

struct SlicePly {
  std::vector<mesh::Point3> points;
  std::vector<Vec2> uv;                 // empty when the component was not flattened
  std::vector<std::array<int, 2>> tet_edge;     // edge_below, edge_above
  std::vector<std::array<int, 3>> triangles;
};
// slice_IIII_cJ.ply; `tet_vertices` bounds the edge ids.
SlicePly read_slice_ply(const std::string& path, std::size_t tet_vertices);

}  // namespace gsm::sweep
