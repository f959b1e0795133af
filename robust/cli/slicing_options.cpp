#include "robust/cli/slicing_options.hpp"

#include "robust/cli/command.hpp"
#include "robust/mesh/slices.hpp"

namespace gsm::cli {

void add_slicing_options(CLI::App& sub, mesh::SlicesOptions& o, std::string& solver) {
  sub.add_option("mesh", o.input, "closed triangle mesh (.off .obj .ply .stl) or Medit tet mesh (.mesh)")->required();
  sub.add_option("--min", o.min_specs,
                 "vertices where f = 0: vertex ids or points x,y,z (nearest surface vertex); repeatable. "
                 "Write --min=-1,2,3 for a point with a negative first coordinate");
  sub.add_option("--max", o.max_specs, "vertices where f = 1, as --min");
  sub.add_flag("--auto", o.automatic, "pin the two ends of a geodesic diameter: one --min and one --max vertex, farthest apart along the surface's edges");
  sub.add_option("--slices", o.slices, "number of levels, uniform in f over its range outside the pins' tets")
      ->check(CLI::PositiveNumber);
  sub.add_option("--epsilon", o.epsilon,
                 "target longest gradient-flow path between consecutive slices (default without --slices: the "
                 "bounding-box diagonal / 32)")
      ->check(finite_positive);
  sub.add_option("--pin-radius", o.pin_radius,
                 "pin every surface vertex within this distance of a --min / --max vertex (default: 0.02 x the "
                 "bounding-box diagonal; 0 pins the given vertices only)")
      ->check(finite_non_negative);
  sub.add_option("--flow-seeds", o.flow_seeds,
                 "flow lines traced per level for eps_i (one per crossed tet up to this many; see docs/slices.md)")
      ->capture_default_str()->check(CLI::Range(1, 100000000));
  sub.add_option("--max-slices", o.max_slices, "refuse an --epsilon that needs more levels")->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub.add_option("--tetgen", o.tetgen, "TetGen switches (p q a Y A O S T and numbers; Q and z are added)")
      ->capture_default_str();
  sub.add_option("--solver", solver, "linear solver for the harmonic function: cg or cholmod")->capture_default_str()
      ->check(CLI::IsMember({"cg", "cholmod"}));
  sub.add_option("--fit-tol", o.fit.relative_tolerance, "curve fit tolerance relative to the boundary's bounding-box diagonal")
      ->capture_default_str()->check(finite_positive);
  sub.add_option("--smoothing", o.fit.smoothing, "bending weight of the curve fit")->capture_default_str()
      ->check(finite_non_negative);
  sub.add_option("--max-control-points", o.fit.max_control_points, "cap on control points per curve")
      ->capture_default_str()->check(CLI::Range(8, 100000));
}

void apply_solver(mesh::SlicesOptions& o, const std::string& solver) {
  o.solver = solver == "cholmod" ? mesh::Solver::cholmod : mesh::Solver::cg;
}

}  // namespace gsm::cli
