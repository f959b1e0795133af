// gsm slices MESH (--min ... --max ... | --auto) [--slices N | --epsilon E] -o DIR: fitted level-set slices.
#include <iostream>
#include <memory>

#include "reference/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/mesh/skeleton.hpp"
#include "robust/mesh/slices.hpp"
#include "robust/mesh/surface_io.hpp"

namespace {

gsm::cli::Action setup_slices(CLI::App& sub) {
  auto o = std::make_shared<gsm::mesh::SlicesOptions>();
  auto solver = std::make_shared<std::string>("cg");
  sub.add_option("mesh", o->input, "closed triangle mesh (.off .obj .ply .stl) or Medit tet mesh (.mesh)")->required();
  sub.add_option("--min", o->min_specs,
                 "vertices where f = 0: vertex ids or points x,y,z (nearest surface vertex); repeatable. "
                 "Write --min=-1,2,3 for a point with a negative first coordinate");
  sub.add_option("--max", o->max_specs, "vertices where f = 1, as --min");
  sub.add_flag("--auto", o->automatic, "choose one --min and one --max vertex from the mean-curvature-flow skeleton");
  sub.add_option("--slices", o->slices, "number of levels, uniform in f over its range outside the pins' tets")
      ->check(CLI::PositiveNumber);
  sub.add_option("--epsilon", o->epsilon,
                 "target longest gradient-flow path between consecutive slices (default without --slices: the "
                 "bounding-box diagonal / 32)")
      ->check(gsm::cli::finite_positive);
  sub.add_option("--pin-radius", o->pin_radius,
                 "pin every surface vertex within this distance of a --min / --max vertex (default: 0.02 x the "
                 "bounding-box diagonal; 0 pins the given vertices only)")
      ->check(gsm::cli::finite_non_negative);
  sub.add_option("--flow-seeds", o->flow_seeds,
                 "flow lines traced per level for eps_i (one per crossed tet up to this many; see docs/slices.md)")
      ->capture_default_str()->check(CLI::Range(1, 100000000));
  sub.add_option("--max-slices", o->max_slices, "refuse an --epsilon that needs more levels")->capture_default_str()->check(CLI::PositiveNumber);
  sub.add_option("-o,--output", o->output_dir, "output directory (must be empty or absent unless --force)")->required();
  sub.add_flag("--force", o->force, "write into a non-empty output directory (replaces its manifest.json and slice_* files)");
  sub.add_option("--threads", o->threads, "worker threads for slicing, flattening and fitting (0: all cores)")->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--tetgen", o->tetgen, "TetGen switches (p q a Y A O S T and numbers; Q and z are added)")->capture_default_str();
  sub.add_option("--solver", *solver, "linear solver for the harmonic function: cg or cholmod")->capture_default_str()
      ->check(CLI::IsMember({"cg", "cholmod"}));
  sub.add_option("--fit-tol", o->fit.relative_tolerance,
                 "curve fit tolerance relative to the boundary's bounding-box diagonal")->capture_default_str()->check(gsm::cli::finite_positive);
  sub.add_option("--smoothing", o->fit.smoothing, "bending weight of the curve fit")->capture_default_str()->check(gsm::cli::finite_non_negative);
  sub.add_option("--max-control-points", o->fit.max_control_points, "cap on control points per curve")->capture_default_str()
      ->check(CLI::Range(8, 100000));
  sub.add_flag("--timings", o->timings, "print per-stage times (seconds) as 'timing STAGE S' lines");
  sub.add_flag("--progress", o->progress, "progress bar on stderr even when it is not a terminal");
  return [o, solver]() {
    o->solver = *solver == "cholmod" ? gsm::mesh::Solver::cholmod : gsm::mesh::Solver::cg;
    gsm::mesh::run_slices(*o, std::cout);
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(slices, "Level-set slices of a closed mesh with fitted boundary curves (-> gsm.slices/1)",
                     setup_slices);

namespace {

gsm::cli::Action setup_skeleton(CLI::App& sub) {
  auto mesh = std::make_shared<std::string>();
  sub.add_option("mesh", *mesh, "closed triangle mesh (.off .obj .ply .stl)")->required();
  return [mesh]() {
    const gsm::mesh::SurfaceMesh surface = gsm::mesh::read_surface(*mesh);
    std::cout << "timing skeleton " << gsm::mesh::full_skeleton_seconds(surface) << "\n";
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(skeleton, "Seconds of CGAL's mean-curvature-flow skeleton of a whole mesh (the reference of scripts/bench_mesh)",
                     setup_skeleton);
