#pragma once
// Where the level sets of f change: critical vertices of the piecewise linear f on the tet mesh, classified by the
// connected components of their lower and upper links, and the components of the band between two levels, which
// link the slice components of consecutive levels.
//
// Order of vertices (simulation of simplicity): w is below v when f(w) < f(v), or f(w) = f(v) and w < v, so every
// classification is exact and repeatable.
#include <string>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

struct CriticalVertex {
  int vertex = -1;
  double value = 0;
  // minimum, maximum (no lower / no upper link), merge (lower link in >= 2 components), split (upper link in >= 2),
  // merge_split (both), and for boundary vertices with connected lower and upper links: hole_born (the lower link
  // misses the surface: the rising level touches the surface from inside), hole_closed (the upper link misses it),
  // boundary_saddle (the lower link meets the surface's circle around v in >= 2 arcs: boundary loops join or part).
  // Interior vertices whose connected lower link is not a disk are "genus": the level's genus changes there, but
  // neither its components nor its holes.
  std::string kind;
  bool boundary = false;
  int lower_components = 0, upper_components = 0;
};

// Every vertex that is not regular, ordered as above.
std::vector<CriticalVertex> critical_vertices(const TetMesh& mesh, const std::vector<double>& f);

// Kinds at which the components or the holes of the level set can change (all but "genus").
bool changes_components_or_holes(const std::string& kind);

// Components of the band {lo <= f <= hi} (lo < hi): tets whose f range meets [lo, hi], joined across faces whose
// range meets it (each tet's and face's part of the band is convex, so this is exact). Returns a component id
// per tet, -1 for tets outside the band; `neighbours` is face_neighbours(mesh).
std::vector<int> band_components(const TetMesh& mesh, const std::vector<double>& f,
                                 const std::vector<std::array<int, 4>>& neighbours, double lo, double hi);

}  // namespace gsm::mesh
