// gsm sweep SLICES_DIR -o DIR, and gsm run MESH (--min ... --max ... | --auto) [slicing options] -o DIR (slices into
// DIR/slices, then the sweep): the Generalized Swept Mid-structure (docs/gsm.md).
#include <chrono>
#include <filesystem>
#include <future>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

#include "reference/core/input_error.hpp"
#include "reference/core/output_file.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/medial_edges.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/cli/slicing_options.hpp"
#include "robust/mesh/slices.hpp"
#include "robust/sweep/gsm_output.hpp"
#include "robust/sweep/slices_dir.hpp"
#include "robust/sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;

// The files a sweep writes into DIR.
constexpr const char* gsm_files[] = {"gsm.json", "gsm.ply", "gsm.obj", "gsm.ma", "gsm.svg", "gsm.png"};

// DIR must be empty or absent unless --force (which replaces only the gsm.* files, never `input`); created here.
void prepare_output(const std::string& dir, bool force, const std::string& input, const std::string& role) {
  gsm::cli::FileRoles files;
  files.input(input, role);
  for (const char* name : gsm_files) files.output((fs::path(dir) / name).string(), "-o");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw gsm::InputError(dir + ": exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !force) throw gsm::InputError(dir + ": output directory is not empty (use --force to overwrite)");
  }
  fs::create_directories(dir, ec);
  if (ec) throw gsm::IoError(dir + ": cannot create directory (" + ec.message() + ")");
}

// The sweep's options with the exact solver handed in: the CLI is the one place that composes the two paths.
gsm::sweep::SweepOptions with_exact_solver(gsm::sweep::SweepOptions options) {
  options.solve_exact = [](const gsm::LoadedRegion& region) {
    // Both take a region without holes as its outer curve.
    gsm::MedialResult exact = gsm::solve_exact(region);
    gsm::GraphReport graph = gsm::add_medial_edges(region, exact);
    return std::make_pair(std::move(exact), std::move(graph));
  };
  return options;
}

int write_and_report(const gsm::sweep::GsmResult& gsm, const std::string& output, const gsm::sweep::SweepOptions& options,
                     bool timings) {
  // Writing and the picture are timed here: gsm.json holds the sweep's own stages only.
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  // The other files on a thread of their own while the picture is drawn: gsm.svg's text on another, gsm.png's pixels
  // here, each from the same projected shapes. The png's canvas (10 MB on rockerarm) comes from this thread's heap,
  // which the sweep has left warm: on a fresh thread its first touch was 2k page faults at the end of the run.
  double write_seconds = 0;
  std::future<void> files_written = std::async(std::launch::async, [&] {
    const auto clock = std::chrono::steady_clock::now();
    gsm::sweep::write_gsm(output, gsm);
    write_seconds = since(clock);
  });
  const auto clock = std::chrono::steady_clock::now();
  const std::vector<gsm::sweep::PictureShape> shapes = gsm::sweep::gsm_picture(gsm);
  std::future<void> svg_written = std::async(std::launch::async, [&] {
    gsm::write_file_atomically((fs::path(output) / "gsm.svg").string(), gsm::sweep::picture_svg(shapes));
  });
  gsm::write_file_atomically((fs::path(output) / "gsm.png").string(), gsm::sweep::picture_png(shapes));
  svg_written.get();
  const double picture_seconds = since(clock);
  files_written.get();
  std::size_t gaps = 0;
  for (const auto& s : gsm.slices)
    for (const auto& c : s.components) gaps += c.status != "sheet" && c.status != "curve";
  std::cout << "gsm: " << gsm.sheets.size() << " sheets, " << gsm.curves.size() << " curve elements, " << gsm.vertices.size()
            << " vertices, " << gsm.faces.size() << " faces, Euler characteristic " << gsm::sweep::euler_characteristic(gsm)
            << "\ntransitions: " << gsm.transitions.size() << ", unresolved slice pairs: " << gsm.unresolved.size()
            << ", components without a mid-structure (gaps): " << gaps
            << "\nnear-circular single nodes given their axis (near_circle_axis): " << gsm.near_circle_axes
            << ", one-slice edges between single nodes contracted (near_circle_point): " << gsm.near_circle_points
            << ", eroded edges next to single nodes contracted (near_circle_run): " << gsm.near_circle_runs
            << "\nfeet carried: " << gsm.feet_carried
            << " (" << gsm.feet_stalled << " flow lines stalled)\nreconstruction error: " << gsm.reconstruction_error
            << " of the diagonal\nwritten: " << output << "/gsm.json gsm.ply gsm.obj gsm.ma gsm.svg gsm.png\n";
  if (options.exact) {
    std::size_t points = 0, slices = 0;
    for (const auto& s : gsm.slices) {
      bool any = false;
      for (const auto& c : s.components)
        for (const auto& p : c.degenerate) {
          ++points;
          any = true;
          std::ostringstream at;
          at << std::setprecision(17) << p.center[0] << "," << p.center[1];
          std::cout << "degenerate: slice " << s.index << " component " << c.id << " " << p.id << " (" << p.type
                    << "): " << p.reason << "\n  gsm explain " << c.curve << " --at " << at.str() << "\n";
        }
      slices += any;
    }
    std::cout << "exact path: " << points << " degenerate points in " << slices << " slices\n";
  }
  if (timings) {
    for (const auto& [stage, seconds] : gsm.timings) std::cout << "timing " << stage << " " << seconds << "\n";
    std::cout << "timing write_gsm " << write_seconds << "\ntiming picture " << picture_seconds << "\n";
  }
  return 0;
}

// The slice pairs a level in between may resolve: one per pair, however many of its components are unresolved,
// and not at a split or merge, which such a level only moves to the next pair (the critical vertex stays in one
// band).
std::set<int> refinable_pairs(const gsm::sweep::GsmResult& gsm) {
  std::set<int> pairs;
  for (const auto& u : gsm.unresolved)
    if (u.below.size() == 1 && u.above.size() == 1) pairs.insert(u.slice);
  return pairs;
}

struct SweepArgs {
  std::string slices_dir, output;
  bool force = false, timings = false;
  int max_refine = 2;  // on by default: more than one change between two slices is what a level in between separates
  gsm::sweep::SweepOptions options;
};

void add_sweep_options(CLI::App& sub, SweepArgs& a) {
  sub.add_option("-o,--output", a.output, "output directory (must be empty or absent unless --force)")->required();
  sub.add_flag("--force", a.force, "write into a non-empty output directory (replaces its gsm.* files)");
  sub.add_option("--threads", a.options.threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub.add_flag("--progress", a.options.progress, "progress bar on stderr even when it is not a terminal");
  sub.add_flag("--exact", a.options.exact,
               "every slice's transition points from the exact path; its degenerate points are listed in gsm.json "
               "(degenerate_points) with the gsm explain command that shows why");
  sub.add_option_function<std::string>(
         "--leaf-measure", [&a](const std::string& v) { a.options.leaf_measure = gsm::leaf_measure_from_string(v); },
         "leaf edges of the mid-structures measured by erosion thickness (default) or length (the paper's rule)")
      ->check(CLI::IsMember({"erosion", "length"}));
  sub.add_flag("--timings", a.timings, "print per-stage times (seconds) as 'timing STAGE S' lines");
}

gsm::cli::Action setup_sweep(CLI::App& sub) {
  auto a = std::make_shared<SweepArgs>();
  sub.add_option("slices", a->slices_dir, "output directory of gsm slices (manifest.json, tet_mesh.ply, slice_*)")->required();
  add_sweep_options(sub, *a);
  return [a]() {
    gsm::sweep::read_manifest(a->slices_dir);  // refuse a bad input before touching the output directory
    prepare_output(a->output, a->force, (fs::path(a->slices_dir) / "manifest.json").string(), "the slices' manifest");
    return write_and_report(gsm::sweep::run_sweep(a->slices_dir, with_exact_solver(a->options)), a->output, a->options, a->timings);
  };
}

gsm::cli::Action setup_run(CLI::App& sub) {
  auto a = std::make_shared<SweepArgs>();
  auto o = std::make_shared<gsm::mesh::SlicesOptions>();
  auto solver = std::make_shared<std::string>("cg");
  gsm::cli::add_slicing_options(sub, *o, *solver);
  add_sweep_options(sub, *a);
  sub.add_option("--max-refine", a->max_refine,
                 "rounds of refinement: a level inserted halfway between every slice pair the sweep leaves unresolved "
                 "(more than one change between them), then slices and sweep again; each insertion is listed in "
                 "gsm.json (refinements)")
      ->capture_default_str()->check(CLI::Range(0, 8));
  return [a, o, solver]() {
    prepare_output(a->output, a->force, o->input, "the mesh");
    const gsm::KeptRegions curves_checked_by_slicing;  // loaded once: checked by the slicing, solved by the sweep
    gsm::sweep::SolvesAhead solved_ahead(a->options.threads);
    gsm::sweep::SweepOptions sweep_options = with_exact_solver(a->options);
    gsm::mesh::SlicesOptions slicing = *o;
    if (!a->options.exact) {
      sweep_options.solved_ahead = &solved_ahead;
      slicing.curve_checked = [&solved_ahead](const std::string& path) { solved_ahead.start(path); };
    }
    gsm::cli::apply_solver(slicing, *solver);
    slicing.output_dir = (fs::path(a->output) / "slices").string();
    slicing.force = a->force;
    slicing.threads = a->options.threads;
    slicing.progress = a->options.progress;
    slicing.timings = a->timings;
    std::vector<gsm::sweep::Refinement> refinements;
    std::size_t unresolved_before = std::numeric_limits<std::size_t>::max();
    for (int round = 1;; ++round) {
      gsm::mesh::run_slices(slicing, std::cout);
      gsm::sweep::GsmResult gsm = gsm::sweep::run_sweep(slicing.output_dir, sweep_options);
      const std::set<int> pairs = refinable_pairs(gsm);
      // Stop when out of rounds, or when the last round left as many unresolved pairs as before it: the change there
      // is not one a level in between separates.
      const bool stuck = gsm.unresolved.size() >= unresolved_before;
      if (pairs.empty() || round > a->max_refine || stuck) {
        if (stuck)
          std::cout << "refinement stopped: round " << round - 1 << " left " << gsm.unresolved.size()
                    << " unresolved slice pairs, as many as before it\n";
        gsm.refinements = refinements;
        return write_and_report(gsm, a->output, a->options, a->timings);
      }
      unresolved_before = gsm.unresolved.size();
      std::map<int, double> level_of;
      for (const auto& s : gsm.slices) level_of[s.index] = s.value;
      for (int slice : pairs) {
        const double below = level_of.at(slice), above = level_of.at(slice + 1);
        refinements.push_back({round, below, above, below / 2 + above / 2});
        slicing.refine_levels.push_back(below / 2 + above / 2);
      }
      std::cout << "refine round " << round << ": " << pairs.size()
                << " unresolved slice pairs, a level inserted halfway between each; slicing and sweeping again\n";
      slicing.force = true;  // DIR/slices is the previous round's, written by gsm slices
    }
  };
}

}  // namespace

GSM_REGISTER_COMMAND(sweep, "The Generalized Swept Mid-structure of a gsm slices directory (-> gsm.gsm/1, PLY, OBJ, .ma)",
                     setup_sweep);
GSM_REGISTER_COMMAND(run, "Mesh to GSM: gsm slices into DIR/slices, then gsm sweep into DIR", setup_run);
