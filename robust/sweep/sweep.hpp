#pragma once
// The Generalized Swept Mid-structure from a gsm.slices/1 directory (paper Sec. 4.1, 5.4, 6; docs/gsm.md):
// per-slice mid-structures, feet carried along the gradient flow of f to the next slice, matching with Type 1 /
// Type 2 transitions, curve elements and bifurcations, and the welded complex of sheets and curves.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/input/region_input.hpp"
#include "robust/medial/medial_graph.hpp"
#include "robust/medial/midstructure.hpp"
#include "robust/mesh/mesh_types.hpp"

namespace gsm::sweep {

struct GsmVertex {
  mesh::Point3 point{};  // mesh space
  double radius = 0;     // distance to the surface (3D)
  double u = 0;          // f: the level of the slice the vertex lies on
  double v = 0;          // arc parameter in [0, 1] along its mid-structure edge (0 on centroid nodes)
  int slice = 0;
};

struct GsmFace {
  std::array<int, 3> vertices{};
  int sheet = -1;
};

struct Sheet {
  int id = 0;
  int first_slice = 0, last_slice = 0;  // slices whose edges it sweeps
  double area = 0;
  std::size_t faces = 0;
  std::vector<int> neighbours;       // sheets sharing a vertex with it
  std::vector<int> curves;           // curve elements sharing a vertex with it
};

struct CurveElement {
  int id = 0;
  std::vector<std::array<int, 2>> segments;  // vertex pairs, in slice order
  int first_slice = 0, last_slice = 0;
  double length = 0;
};

// A topological change between slices `slice` and `slice + 1` (Sec. 6.1, 6.3).
struct Transition {
  std::string kind;  // leaf_creation, leaf_annihilation, flip, curve_to_sheet, sheet_to_curve, split, merge, ...
  int slice = 0;
  std::vector<int> below, above;  // component ids on the two slices
  std::string detail;
};

// What was left unmatched between two slices (more than one change on an edge, or a configuration the paper's
// rules do not cover): the structure there has no strip.
struct Unresolved {
  int slice = 0;
  std::vector<int> below, above;
  int edges_below = 0, edges_above = 0;  // edges with no strip on that side
};

// A transition point the exact path left undecided (--exact), with the curve file it belongs to, so that
// `gsm explain CURVE --at X,Y` shows why.
struct DegeneratePoint {
  std::string id, type, reason;
  std::array<double, 2> center{};  // in the curve file's coordinates
};

// One level gsm run --max-refine inserted between two slices the sweep left unresolved.
struct Refinement {
  int round = 0;          // 1, 2, ...: the retry that used it
  double below = 0, above = 0;  // the levels of the unresolved pair
  double level = 0;       // the level asked for (halfway); the slice takes it moved off vertex values
};

struct ComponentStatus {
  int id = 0;
  std::string status;  // sheet, curve, no_curve, gap_holes, gap_genus, failed
  // Path of the transition points: fast, or exact (--exact, or where the fast tree was incomplete); with --exact,
  // fast where the exact tree was incomplete (degenerate points) and the fast one was not.
  std::string mode = "fast";
  std::string curve;  // the component's curve file as found (slices directory joined with the manifest's name)
  std::vector<DegeneratePoint> degenerate;  // --exact only
  int nodes = 0, edges = 0;
  double epsilon = 0;
  std::string note;
};

struct SliceStatus {
  int index = 0;
  double value = 0;
  std::vector<ComponentStatus> components;
};

// Surface vertices (evenly strided) the reconstruction error is measured on.
inline constexpr std::size_t reconstruction_samples = 4000;

// Fast-path solves of slice curves begun before the sweep needs them: gsm run starts one as its slicing writes and
// checks each curve, on the cores the slicing leaves idle (its last slices, linking, the tet mesh, the sweep's reading).
// A solve is what the sweep's mid-structure would compute from the file's text (the region and its fast graph), and
// the sweep takes it only while the file still holds that text, so outputs are the same with or without one.
class SolvesAhead {
 public:
  explicit SolvesAhead(int threads);  // 0: all cores; 1: none is begun early (no core to spare)
  ~SolvesAhead();                     // drops the solves not begun, waits for those under way
  SolvesAhead(const SolvesAhead&) = delete;
  SolvesAhead& operator=(const SolvesAhead&) = delete;
  void start(const std::string& path);  // thread-safe
  void finish();                        // the calling thread helps until every solve begun is done
  struct Solved;
  struct SolvedDeleter {
    void operator()(Solved* solved) const;
  };
  using SolvedPtr = std::unique_ptr<Solved, SolvedDeleter>;
  // The solve of `path` if one was begun for its current text (then removed), else null.
  SolvedPtr take(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SweepOptions {
  int threads = 0;  // 0: all cores
  bool progress = false;
  bool exact = false;  // every mid-structure from the exact path (its degenerate points listed per component)
  LeafMeasure leaf_measure = LeafMeasure::erosion;  // how the mid-structures measure leaf edges against ε_i
  // A slice region's (or curve's) exact transition points with their edges, for the slices whose fast graph is
  // incomplete (used when its graph is complete). Handed in by the CLI, the one place that composes the exact and fast paths;
  // empty: no fallback.
  std::function<std::pair<MedialResult, GraphReport>(const LoadedRegion&)> solve_exact;
  SolvesAhead* solved_ahead = nullptr;  // gsm run's early fast solves; used unless `exact`
};

struct GsmResult {
  std::string slices_dir, input;
  bool exact = false;  // --exact: per-slice transition points from the exact path
  LeafMeasure leaf_measure = LeafMeasure::erosion;
  mesh::SurfaceMesh surface;  // the solid's boundary (mesh space), from the tet mesh
  std::vector<GsmVertex> vertices;
  std::vector<GsmFace> faces;
  std::vector<Sheet> sheets;
  std::vector<CurveElement> curves;
  std::vector<Transition> transitions;
  std::vector<Unresolved> unresolved;
  std::vector<Refinement> refinements;  // gsm run --max-refine; empty for gsm sweep
  std::vector<SliceStatus> slices;
  std::size_t feet_carried = 0, feet_stalled = 0;
  std::size_t near_circle_axes = 0;  // single-node components given their one-edge axis (near_circle_axis rule)
  std::size_t near_circle_points = 0;  // one-edge components contracted to a node (near_circle_point rule)
  std::size_t near_circle_runs = 0;    // one-edge components contracted in runs next to single nodes (near_circle_run)
  double diagonal = 0;                 // of the surface's bounding box (mesh space)
  double reconstruction_error = 0;     // one-sided Hausdorff, surface vertices to the union of balls, / diagonal
  std::size_t reconstruction_samples = 0;  // surface vertices it was measured on
  std::vector<std::pair<std::string, double>> timings;
};

// Throws InputError for a bad slices directory (see slices_dir.hpp).
GsmResult run_sweep(const std::string& slices_dir, const SweepOptions& options);

// V - E + F of the complex (edges of the faces and of the curve elements, counted once).
long euler_characteristic(const GsmResult& gsm);

}  // namespace gsm::sweep
