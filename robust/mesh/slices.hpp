#pragma once
// The `gsm slices` pipeline: closed mesh -> tet mesh -> harmonic function -> level-set slices -> LSCM -> fitted
// boundary curves, written as a gsm.slices/1 directory (see docs/slices.md).
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "robust/fit/region_fit.hpp"
#include "robust/mesh/flow.hpp"
#include "robust/mesh/harmonic.hpp"
#include "robust/mesh/level_set.hpp"
#include "robust/mesh/lscm.hpp"
#include "robust/mesh/mesh_types.hpp"

namespace gsm::mesh {

// A surface file (OFF/OBJ/PLY/STL: validated, then TetGen with `tetgen_switches`) or a Medit .mesh tet mesh.
// `surface` receives the surface whose vertex ids the constraints use (the boundary of a .mesh).
struct LoadTimes {
  double read = 0, validate = 0, tetrahedralize = 0;
};
TetMesh load_tet_mesh(const std::string& path, const std::string& tetgen_switches, SurfaceMesh& surface, LoadTimes* times = nullptr);

// Each spec is a surface vertex id (0-based, tet-mesh numbering = input file numbering) or a point "x,y,z" in mesh
// space that picks the nearest surface vertex; `mesh` is in `frame`. `option` names the option in error messages.
// Result sorted, duplicates removed.
std::vector<int> resolve_constraints(const std::vector<std::string>& specs, const TetMesh& mesh,
                                     const SurfaceMesh& surface, const std::string& option, const Similarity& frame = {});

// Levels lo + (hi - lo) i/(N+1), i = 1..N.
std::vector<double> uniform_levels(int count, double lo = 0, double hi = 1);

// Default --pin-radius: this fraction of the bounding-box diagonal.
inline constexpr double default_pin_radius = 0.02;
// Default spacing when neither --slices nor --epsilon is given: --epsilon = diagonal / this.
inline constexpr double default_epsilon_divisor = 32;

// Moves c by small steps until no value of f is within delta of it, so no slice vertex sits on (or within a
// relative delta of) a tet vertex; `sorted_f` is f sorted. Returns c when no such level is found nearby.
double separate_level(const std::vector<double>& sorted_f, double c, double delta = 1e-7);

struct ProcessedComponent {
  SliceComponent component;
  Flattening flat;               // empty uv when not flattened; flat.method says which map was kept
  std::size_t lscm_flipped = 0;  // flips of the LSCM map when the convex fallback replaced it
  std::string lscm_failure;      // why LSCM gave no map, when it did not
  std::vector<Vec2> boundary;  // the fitted polyline: the outer boundary in uv (unit frame)
  fit::FitResult fit;            // valid when has_curve
  // Components with holes: the other uv loops and their curves (clockwise), fitted at the outer curve's
  // tolerance; when has_curve they are laid out as a region with `fit` (simple, disjoint, inside it).
  std::vector<std::vector<Vec2>> hole_boundaries;
  std::vector<fit::FitResult> hole_fits;
  bool has_curve = false;
  std::string note;              // why no curve, when there is none
  double flatten_seconds = 0, fit_seconds = 0;
};
// Flattens a genus-0 component (LSCM; flatten_convex when LSCM flips or fails) and fits its outer boundary (the uv
// loop of largest area) in uv, and every other loop (its holes) when there are any.
ProcessedComponent process_component(SliceComponent component, const fit::FitOptions& fit_options);

struct SlicesOptions {
  std::string input, output_dir;
  std::string tetgen = "pq2Y";
  std::vector<std::string> min_specs, max_specs;
  bool automatic = false;
  int slices = 0;        // > 0: uniform levels
  double epsilon = 0;    // > 0: flow-length spacing (epsilon_spacing in flow.hpp); neither: the default epsilon
  double pin_radius = -1;  // surface vertices this close to a --min/--max vertex are pinned too; < 0: default
  std::size_t flow_seeds = default_flow_seeds;  // flow lines traced per level for eps_i
  int max_slices = 2000; // an --epsilon that needs more levels is an input error
  Solver solver = Solver::cg;
  fit::FitOptions fit;
  int threads = 0;       // 0: all cores
  bool force = false, progress = false, timings = false;
  // Levels added on top of the planned ones (gsm run --max-refine: between two slices the sweep could not match),
  // each moved off vertex values as the regular levels are; "placed": "refined" in the manifest.
  std::vector<double> refine_levels;
  // Called from the slicing's threads with each curve or region file the manifest will name, once it is written and
  // checked: gsm run starts the sweep's solve of it there.
  std::function<void(const std::string& path)> curve_checked;
};

// Runs everything and writes DIR; a human-readable report goes to `report`. Throws InputError for bad input,
// before writing anything when the input or output directory is at fault. Returns the number of components
// without a curve (0 when every component was flattened without flips and fitted within tolerance).
int run_slices(const SlicesOptions& options, std::ostream& report);

}  // namespace gsm::mesh
