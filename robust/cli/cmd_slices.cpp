// gsm slices MESH (--min ... --max ... | --auto) [--slices N | --epsilon E] -o DIR: fitted level-set slices.
#include <iostream>
#include <memory>

#include "reference/core/input_error.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/slicing_options.hpp"
#include "robust/mesh/skeleton.hpp"
#include "robust/mesh/slices.hpp"
#include "robust/mesh/surface_io.hpp"

namespace {

gsm::cli::Action setup_slices(CLI::App& sub) {
  auto o = std::make_shared<gsm::mesh::SlicesOptions>();
  auto solver = std::make_shared<std::string>("cg");
  gsm::cli::add_slicing_options(sub, *o, *solver);
  sub.add_option("-o,--output", o->output_dir, "output directory (must be empty or absent unless --force)")->required();
  sub.add_flag("--force", o->force, "write into a non-empty output directory (replaces its manifest.json and slice_* files)");
  sub.add_option("--threads", o->threads, "worker threads for slicing, flattening and fitting (0: all cores)")->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_flag("--timings", o->timings, "print per-stage times (seconds) as 'timing STAGE S' lines");
  sub.add_flag("--progress", o->progress, "progress bar on stderr even when it is not a terminal");
  return [o, solver]() {
    gsm::cli::apply_solver(*o, *solver);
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
