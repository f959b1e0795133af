// gsm sweep SLICES_DIR -o DIR, and gsm run MESH (--min ... --max ... | --auto) [slicing options] -o DIR (slices into
// DIR/slices, then the sweep): the Generalized Swept Mid-structure (docs/gsm.md).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

#include "reference/core/input_error.hpp"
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

int sweep_and_write(const std::string& slices_dir, const std::string& output, gsm::sweep::SweepOptions options,
                    bool timings) {
  options.solve_exact = [](const gsm::LoadedCurve& curve) {
    gsm::MedialResult exact = gsm::solve_exact(curve);
    gsm::GraphReport graph = gsm::add_medial_edges(curve, exact);
    return std::make_pair(std::move(exact), std::move(graph));
  };
  const gsm::sweep::GsmResult gsm = gsm::sweep::run_sweep(slices_dir, options);
  gsm::sweep::write_gsm(output, gsm);
  // gsm.png from gsm.svg by rsvg-convert (librsvg2-bin, in scripts/setup), as gsm render's pictures; without it the
  // SVG is still there and the run says so.
  const std::string svg = (fs::path(output) / "gsm.svg").string(), png = (fs::path(output) / "gsm.png").string();
  const std::string convert = "rsvg-convert -o '" + png + "' '" + svg + "' 2>/dev/null";
  const bool picture = output.find('\'') == std::string::npos && std::system(convert.c_str()) == 0;
  std::size_t gaps = 0;
  for (const auto& s : gsm.slices)
    for (const auto& c : s.components) gaps += c.status != "sheet" && c.status != "curve";
  std::cout << "gsm: " << gsm.sheets.size() << " sheets, " << gsm.curves.size() << " curve elements, " << gsm.vertices.size()
            << " vertices, " << gsm.faces.size() << " faces, Euler characteristic " << gsm::sweep::euler_characteristic(gsm)
            << "\ntransitions: " << gsm.transitions.size() << ", unresolved slice pairs: " << gsm.unresolved.size()
            << ", components without a mid-structure (gaps): " << gaps << "\nfeet carried: " << gsm.feet_carried
            << " (" << gsm.feet_stalled << " flow lines stalled)\nreconstruction error: " << gsm.reconstruction_error
            << " of the diagonal\nwritten: " << output << "/gsm.json gsm.ply gsm.obj gsm.ma gsm.svg"
            << (picture ? " gsm.png" : " (no gsm.png: rsvg-convert failed or is not installed)") << "\n";
  if (timings)
    for (const auto& [stage, seconds] : gsm.timings) std::cout << "timing " << stage << " " << seconds << "\n";
  return 0;
}

struct SweepArgs {
  std::string slices_dir, output;
  bool force = false, timings = false;
  gsm::sweep::SweepOptions options;
};

void add_sweep_options(CLI::App& sub, SweepArgs& a) {
  sub.add_option("-o,--output", a.output, "output directory (must be empty or absent unless --force)")->required();
  sub.add_flag("--force", a.force, "write into a non-empty output directory (replaces its gsm.* files)");
  sub.add_option("--threads", a.options.threads, "worker threads (0: all cores)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub.add_flag("--progress", a.options.progress, "progress bar on stderr even when it is not a terminal");
  sub.add_flag("--timings", a.timings, "print per-stage times (seconds) as 'timing STAGE S' lines");
}

gsm::cli::Action setup_sweep(CLI::App& sub) {
  auto a = std::make_shared<SweepArgs>();
  sub.add_option("slices", a->slices_dir, "output directory of gsm slices (manifest.json, tet_mesh.ply, slice_*)")->required();
  add_sweep_options(sub, *a);
  return [a]() {
    gsm::sweep::read_manifest(a->slices_dir);  // refuse a bad input before touching the output directory
    prepare_output(a->output, a->force, (fs::path(a->slices_dir) / "manifest.json").string(), "the slices' manifest");
    return sweep_and_write(a->slices_dir, a->output, a->options, a->timings);
  };
}

gsm::cli::Action setup_run(CLI::App& sub) {
  auto a = std::make_shared<SweepArgs>();
  auto o = std::make_shared<gsm::mesh::SlicesOptions>();
  auto solver = std::make_shared<std::string>("cg");
  gsm::cli::add_slicing_options(sub, *o, *solver);
  add_sweep_options(sub, *a);
  return [a, o, solver]() {
    prepare_output(a->output, a->force, o->input, "the mesh");
    gsm::cli::apply_solver(*o, *solver);
    o->output_dir = (fs::path(a->output) / "slices").string();
    o->force = a->force;
    o->threads = a->options.threads;
    o->progress = a->options.progress;
    o->timings = a->timings;
    gsm::mesh::run_slices(*o, std::cout);
    return sweep_and_write(o->output_dir, a->output, a->options, a->timings);
  };
}

}  // namespace

GSM_REGISTER_COMMAND(sweep, "The Generalized Swept Mid-structure of a gsm slices directory (-> gsm.gsm/1, PLY, OBJ, .ma)",
                     setup_sweep);
GSM_REGISTER_COMMAND(run, "Mesh to GSM: gsm slices into DIR/slices, then gsm sweep into DIR", setup_run);
