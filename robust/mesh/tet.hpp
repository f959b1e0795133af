#pragma once
// Tetrahedral meshes: TetGen on a validated surface, or a Medit .mesh file.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

// Default TetGen switches: PLC input (p), radius-edge quality bound 2 (q), boundary triangles kept exactly (Y),
// so the input vertices come back as the first nodes with the same indices.
inline constexpr const char* default_tetgen_switches = "pq2Y";

// `switches` are TetGen's command-line switches (letters from "pqaYAOST0123456789./"); Q (quiet) and z
// (zero-based) are added. The surface must have passed validate_surface (TetGen aborts the process on some
// invalid surfaces). Throws InputError when TetGen reports an error.
TetMesh tetrahedralize(const SurfaceMesh& surface, const std::string& switches);

// Heap pages TetGen will need, faulted in on another core while this thread checks the surface and runs TetGen.
// TetGen allocates its pools as it grows, and each first touch of a fresh page is a page fault, which on the virtual
// machines measured costs 10-20 µs: rockerarm's 10k faults inside TetGen were a third of its time. The blocks are
// allocated by this thread, so from its heap, and a helper touches and frees them one by one, so TetGen's allocations
// find them faulted in (freed memory stays in the heap under main's mallopt). The destructor stops the helper.
class PrefaultedHeap {
 public:
  explicit PrefaultedHeap(const SurfaceMesh& surface);  // about 2.5 KB per triangle, TetGen's pq2Y use on rockerarm
  ~PrefaultedHeap();
  PrefaultedHeap(const PrefaultedHeap&) = delete;
  PrefaultedHeap& operator=(const PrefaultedHeap&) = delete;

 private:
  struct Helper;
  std::unique_ptr<Helper> helper_;
};

// Medit ASCII .mesh: Vertices and Tetrahedra blocks (1-based); other blocks are skipped.
TetMesh read_medit(const std::string& path);

// Orients every tet positively (throws on a flat tet) and fills boundary_faces, oriented outward.
void finish_tet_mesh(TetMesh& mesh, const std::string& origin);

// Every face of every tet: its corners sorted (key), the tet and the corner opposite it.
struct TetFace {
  std::array<int, 3> key;
  int tet, corner;
};
// All 4 x tets faces ordered by key, so the faces a tet shares with another are next to each other (in no particular
// order). A counting sort on the smallest corner, then a sort of each small bucket: a few times faster than one sort
// of them all (rockerarm: 200k faces), for the several users of face adjacency.
std::vector<TetFace> faces_by_corners(const TetMesh& mesh);
// The faces of exactly one tet (the boundary), in key order; none when a face is shared by more than two tets.
std::optional<std::vector<TetFace>> unshared_faces(const TetMesh& mesh);

// For each tet, the tet across the face opposite corner k (-1 on the boundary).
std::vector<std::array<int, 4>> face_neighbours(const TetMesh& mesh);

// The boundary surface of a tet mesh, over the tet mesh's vertex ids (unused ids keep their position).
SurfaceMesh boundary_surface(const TetMesh& mesh);

}  // namespace gsm::mesh
