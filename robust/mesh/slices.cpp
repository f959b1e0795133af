#include "robust/mesh/slices.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reference/input/region_input.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/output_file.hpp"
#include "robust/mesh/auto_pins.hpp"
#include "robust/mesh/surface_io.hpp"
#include "robust/mesh/tet.hpp"
#include "robust/mesh/topology.hpp"

namespace gsm::mesh {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

double dist2(const Point3& a, const Point3& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

// A PLY list row: the count, then the indices.
template <std::size_t N>
void append_list(std::string& out, const std::array<int, N>& indices) {
  append_number(out, static_cast<int>(N));
  for (int v : indices) {
    out += ' ';
    append_number(out, v);
  }
  out += '\n';
}

void write_ply(const std::string& path, const SliceMesh& m, const std::vector<Vec2>& uv) {
  AtomicFile file(path);
  std::FILE* f = file.file();
  std::fprintf(f, "ply\nformat ascii 1.0\ncomment gsm slice component: x y z in mesh space%s\n",
               uv.empty() ? "" : "; u v its LSCM flattening, the plane of the fitted curve");
  std::fprintf(f, "comment edge_below edge_above: the vertices of tet_mesh.ply whose edge the point lies on\n");
  std::fprintf(f, "element vertex %zu\nproperty double x\nproperty double y\nproperty double z\n", m.points.size());
  if (!uv.empty()) std::fprintf(f, "property double u\nproperty double v\n");
  std::fprintf(f, "property int edge_below\nproperty int edge_above\n");
  std::fprintf(f, "element face %zu\nproperty list uchar int vertex_indices\nend_header\n", m.triangles.size());
  std::string body;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    for (double x : m.points[i]) {
      append_number(body, x);
      body += ' ';
    }
    if (!uv.empty())
      for (double x : uv[i]) {
        append_number(body, x);
        body += ' ';
      }
    append_number(body, m.edges[i][0]);
    body += ' ';
    append_number(body, m.edges[i][1]);
    body += '\n';
  }
  for (const auto& t : m.triangles) append_list(body, t);
  std::fwrite(body.data(), 1, body.size(), f);
  file.commit();
}

// The tet mesh in mesh space with f per vertex, one ASCII PLY: vertices x y z f, elements "tetrahedron".
void write_tet_mesh(const std::string& path, const TetMesh& mesh, const std::vector<double>& f,
                    const std::function<Point3(int)>& mesh_point) {
  AtomicFile file(path);
  std::FILE* out = file.file();
  std::fprintf(out, "ply\nformat ascii 1.0\ncomment gsm tet mesh: x y z in mesh space, f the harmonic function; "
                    "tetrahedra positively oriented\n");
  std::fprintf(out, "element vertex %zu\nproperty double x\nproperty double y\nproperty double z\nproperty double f\n",
               mesh.points.size());
  std::fprintf(out, "element tetrahedron %zu\nproperty list uchar int vertex_indices\nend_header\n", mesh.tets.size());
  std::string body;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    for (double x : mesh_point(static_cast<int>(v))) {
      append_number(body, x);
      body += ' ';
    }
    append_number(body, f[v]);
    body += '\n';
  }
  for (const auto& t : mesh.tets) append_list(body, t);
  std::fwrite(body.data(), 1, body.size(), out);
  file.commit();
}

// Unit-frame coordinates rounded to multiples of 2^-40 (about 1e-12 of the mesh's extent): the last bits that
// rounding leaves different between a mesh and its scaled copy are cleared, so TetGen (whose Steiner points react
// to them) gets the same numbers.
Point3 snapped(const Point3& p) {
  Point3 q;
  for (int k = 0; k < 3; ++k) q[k] = std::ldexp(std::nearbyint(std::ldexp(p[k], 40)), -40);
  return q;
}

nlohmann::json point_json(const Point3& p) { return nlohmann::json::array({p[0], p[1], p[2]}); }

// Slice points, uv map (scaled to the 3D area, so it scales with the mesh) and fitted curve, from the unit frame back
// to mesh space. The curve's control points are rounded to decimals of about a thousandth of the tolerance: the
// curve file then holds short decimals, whose exact rationals make gsm medial's loader (run on every curve) about a
// quarter faster; the fit error is measured again on the rounded curve.
void to_mesh_space(ProcessedComponent& pc, const Similarity& frame) {
  for (auto& p : pc.component.mesh.points) p = frame.to_mesh(p);
  for (auto& q : pc.flat.uv) q = {q[0] * frame.scale, q[1] * frame.scale};
  const double unit_tolerance = pc.fit.tolerance;
  // One curve to mesh space, rounded; its unit-frame copy of the rounded control points is returned.
  auto round_curve = [&](fit::FitResult& fit, const std::vector<Vec2>& boundary) {
    fit.tolerance *= frame.scale;
    fit.max_error *= frame.scale;
    const double per_unit = std::pow(10.0, -std::floor(std::log10(fit.tolerance / 1000)));
    BSplineCurve<double> unit = fit.curve;  // the rounded curve back in the unit frame, where distances cannot overflow
    for (std::size_t i = 0; i < unit.control_points.size(); ++i) {
      auto& c = fit.curve.control_points[i];
      c = {std::nearbyint(c[0] * frame.scale * per_unit) / per_unit, std::nearbyint(c[1] * frame.scale * per_unit) / per_unit};
      unit.control_points[i] = {c[0] / frame.scale, c[1] / frame.scale};
    }
    fit.max_error = fit::hausdorff_distance(unit, boundary, unit_tolerance / 4) * frame.scale;
    return unit;
  };
  if (!pc.has_curve) {
    pc.fit.tolerance *= frame.scale;
    pc.fit.max_error *= frame.scale;
    return;
  }
  std::vector<BSplineCurve<double>> unit_curves{round_curve(pc.fit, pc.boundary)};
  for (std::size_t k = 0; k < pc.hole_fits.size(); ++k) unit_curves.push_back(round_curve(pc.hole_fits[k], pc.hole_boundaries[k]));
  for (std::size_t k = 0; k < unit_curves.size(); ++k) {
    const fit::FitResult& fit = k == 0 ? pc.fit : pc.hole_fits[k - 1];
    if (fit.max_error > fit.tolerance) {
      pc.has_curve = false;
      std::ostringstream why;
      why << "no curve: Hausdorff error " << fit.max_error << " > tolerance " << fit.tolerance
          << (k == 0 ? "" : " on holes[" + std::to_string(k - 1) + "]") << " once the control points are rounded to decimals";
      pc.note = why.str();
      return;
    }
  }
  if (pc.hole_fits.empty()) return;
  // Rounding moved the curves: they must still be laid out as a region.
  std::vector<std::vector<Vec2>> sampled;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < unit_curves.size(); ++k) {
    sampled.push_back(fit::sample_curve_polygon(unit_curves[k], unit_tolerance / 4));
    names.push_back(k == 0 ? "the outer curve" : "holes[" + std::to_string(k - 1) + "]");
  }
  if (const std::string problem = fit::region_layout_problem(sampled, names); !problem.empty()) {
    pc.has_curve = false;
    pc.note = "no curve: once the control points are rounded to decimals, " + problem;
  }
}

struct LinkedComponent {
  int tet = -1;  // a tet it was cut from: its band component on either side
  int holes = 0;
  int id = -1;
  std::vector<int> prev{}, next{};
};

// Ids, prev/next and events from the bands between consecutive levels (band_components). A component keeps the id
// of its only predecessor when that band component holds exactly one component on each side with the same holes.
nlohmann::json link_components(const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours,
                               const std::vector<double>& f, const std::vector<double>& levels,
                               const std::vector<CriticalVertex>& critical,
                               std::vector<std::vector<LinkedComponent>>& linked, tbb::task_arena& arena) {
  const int n = static_cast<int>(levels.size());
  std::vector<int> tet_of_vertex(mesh.points.size(), -1);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int v : mesh.tets[t]) tet_of_vertex[v] = static_cast<int>(t);
  // Per band: the band component of each component below and above, and of each critical vertex inside.
  struct Band {
    std::vector<int> below, above, critical_band;
    int count = 0;
  };
  std::vector<Band> bands(std::max(0, n - 1));
  arena.execute([&] {
    tbb::parallel_for(0, n - 1, [&](int i) {
      const std::vector<int> id = band_components(mesh, f, neighbours, levels[i], levels[i + 1]);
      Band& b = bands[i];
      for (const auto& c : linked[i]) b.below.push_back(id[c.tet]);
      for (const auto& c : linked[i + 1]) b.above.push_back(id[c.tet]);
      for (const auto& c : critical)
        b.critical_band.push_back(c.value > levels[i] && c.value < levels[i + 1] ? id[tet_of_vertex[c.vertex]] : -1);
      b.count = 1 + *std::max_element(id.begin(), id.end());
    });
  });
  int next_id = 0;
  if (n > 0)
    for (auto& c : linked[0]) c.id = next_id++;
  nlohmann::json events = nlohmann::json::array();
  for (int i = 0; i + 1 < n; ++i) {
    const Band& b = bands[i];
    for (int k = 0; k < b.count; ++k) {
      std::vector<int> below, above;
      for (std::size_t j = 0; j < b.below.size(); ++j)
        if (b.below[j] == k) below.push_back(static_cast<int>(j));
      for (std::size_t j = 0; j < b.above.size(); ++j)
        if (b.above[j] == k) above.push_back(static_cast<int>(j));
      if (below.empty() && above.empty()) continue;  // a band component that touches neither level cannot exist
      std::string kind;
      if (below.empty()) kind = "birth";
      else if (above.empty()) kind = "death";
      else if (below.size() == 1 && above.size() >= 2) kind = "split";
      else if (below.size() >= 2 && above.size() == 1) kind = "merge";
      else if (below.size() >= 2) kind = "merge_split";
      else if (linked[i + 1][above[0]].holes > linked[i][below[0]].holes) kind = "hole_born";
      else if (linked[i + 1][above[0]].holes < linked[i][below[0]].holes) kind = "hole_closed";
      if (kind.empty()) {
        linked[i + 1][above[0]].id = linked[i][below[0]].id;
      } else {
        for (int j : above) linked[i + 1][j].id = next_id++;
      }
      for (int j : below)
        for (int a : above) linked[i][j].next.push_back(linked[i + 1][a].id), linked[i + 1][a].prev.push_back(linked[i][j].id);
      if (kind.empty()) continue;
      // The critical vertices of this band component that can cause the event: a split needs a split vertex, ...
      auto fits = [&](const std::string& vertex_kind) {
        if (kind == "birth") return vertex_kind == "minimum";
        if (kind == "death") return vertex_kind == "maximum";
        if (kind == "split" || kind == "merge") return vertex_kind == kind || vertex_kind == "merge_split";
        if (kind == "merge_split") return vertex_kind == "merge" || vertex_kind == "split" || vertex_kind == "merge_split";
        return vertex_kind != "genus";
      };
      nlohmann::json vertices = nlohmann::json::array();
      for (std::size_t c = 0; c < critical.size(); ++c)
        if (b.critical_band[c] == k && fits(critical[c].kind)) vertices.push_back(critical[c].vertex);
      nlohmann::json below_ids = nlohmann::json::array(), above_ids = nlohmann::json::array();
      for (int j : below) below_ids.push_back(linked[i][j].id);
      for (int j : above) above_ids.push_back(linked[i + 1][j].id);
      events.push_back({{"between", {i, i + 1}}, {"kind", kind}, {"vertices", vertices}, {"below", below_ids},
                        {"above", above_ids}});
    }
  }
  return events;
}

// Whether the band lo <= f <= hi around `vertex` holds one component of each level, with as many holes: whatever
// happened inside (a hole born and closed again) left the level's topology as it was.
bool band_keeps_topology(const TetMesh& mesh, const std::vector<double>& f, int vertex, double lo, double hi) {
  const std::vector<int> id = band_components(mesh, f, face_neighbours(mesh), lo, hi);
  int tet = -1;
  for (std::size_t t = 0; t < mesh.tets.size() && tet < 0; ++t)
    for (int v : mesh.tets[t])
      if (v == vertex) tet = static_cast<int>(t);
  if (tet < 0 || id[tet] < 0) return false;
  std::vector<int> holes[2];
  for (int side = 0; side < 2; ++side)
    for (const SliceComponent& c : split_components(level_set(mesh, f, side == 0 ? lo : hi)))
      if (id[c.mesh.tets.front()] == id[tet]) holes[side].push_back(c.holes());
  return holes[0].size() == 1 && holes[1].size() == 1 && holes[0][0] == holes[1][0];
}

// The files of an output directory that a run (re)writes, and so --force replaces.
bool written_by_slices(const std::string& name) {
  return name == "manifest.json" || name == "tet_mesh.ply" || name.rfind("slice_", 0) == 0;
}

}  // namespace

TetMesh load_tet_mesh(const std::string& path, const std::string& tetgen_switches, SurfaceMesh& surface, LoadTimes* times) {
  LoadTimes local;
  LoadTimes& t = times ? *times : local;
  auto start = Clock::now();
  if (lower_extension(path) == ".mesh") {
    TetMesh mesh = read_medit(path);
    surface = boundary_surface(mesh);
    t.read = seconds_since(start);
    return mesh;
  }
  surface = parse_surface(path);
  t.read = seconds_since(start);
  start = Clock::now();
  const PrefaultedHeap for_tetgen(surface);
  validate_surface(surface, path);
  t.validate = seconds_since(start);
  start = Clock::now();
  TetMesh mesh = tetrahedralize(surface, tetgen_switches);
  t.tetrahedralize = seconds_since(start);
  return mesh;
}

std::vector<int> resolve_constraints(const std::vector<std::string>& specs, const TetMesh& mesh,
                                     const SurfaceMesh& surface, const std::string& option, const Similarity& frame) {
  std::vector<char> on_surface(mesh.points.size(), 0);
  for (const auto& t : surface.triangles)
    for (int v : t) on_surface[v] = 1;
  std::vector<int> ids;
  for (const auto& spec : specs) {
    const std::string bad = option + ": '" + spec + "' is neither a vertex id nor a point x,y,z";
    if (spec.find(',') == std::string::npos) {
      std::size_t used = 0;
      long long id = 0;
      try {
        id = std::stoll(spec, &used);
      } catch (const std::exception&) {
        throw InputError(bad);
      }
      if (used != spec.size()) throw InputError(bad);
      if (id < 0 || id >= static_cast<long long>(mesh.points.size()))
        throw InputError(option + ": vertex id " + spec + " out of range (the mesh has " +
                         std::to_string(mesh.points.size()) + " vertices)");
      if (!on_surface[id])
        throw InputError(option + ": vertex " + spec + " is not a surface vertex but inside the solid");
      ids.push_back(static_cast<int>(id));
      continue;
    }
    Point3 p;
    std::istringstream in(spec);
    char c1 = 0, c2 = 0;
    std::string rest;
    if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || (in >> rest) ||
        !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(bad);
    p = frame.to_frame(p);
    int best = -1;
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      if (on_surface[v] && (best < 0 || dist2(mesh.points[v], p) < dist2(mesh.points[best], p))) best = static_cast<int>(v);
    ids.push_back(best);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<double> uniform_levels(int count, double lo, double hi) {
  std::vector<double> levels;
  for (int i = 1; i <= count; ++i) levels.push_back(lo + (hi - lo) * i / (count + 1));
  return levels;
}

double separate_level(const std::vector<double>& sorted_f, double c, double delta) {
  auto clear = [&](double x) {
    const auto it = std::lower_bound(sorted_f.begin(), sorted_f.end(), x - delta);
    return it == sorted_f.end() || *it > x + delta;
  };
  for (int k = 0; k < 200; ++k) {
    const double up = c + k * delta, down = c - k * delta;
    if (up < 1 && clear(up)) return up;
    if (down > 0 && clear(down)) return down;
  }
  return c;
}

ProcessedComponent process_component(SliceComponent component, const fit::FitOptions& fit_options) {
  ProcessedComponent out;
  out.component = std::move(component);
  const auto& comp = out.component;
  if (comp.genus > 0) {
    out.note = "genus " + std::to_string(comp.genus) + ": not flattened";
    return out;
  }
  auto start = Clock::now();
  out.flat = flatten_lscm(comp.mesh);
  if (!out.flat.ok()) {
    // Flips (or no LSCM map at all): the convex-combination map is injective by construction.
    const Flattening lscm = std::move(out.flat);
    out.lscm_flipped = lscm.flipped;
    out.lscm_failure = lscm.failure;
    out.flat = flatten_convex(comp.mesh, comp.boundary_loops, lscm.failure.empty() ? &lscm : nullptr);
  }
  out.flatten_seconds = seconds_since(start);
  if (!out.flat.failure.empty()) {
    out.note = "flattening failed: " + out.flat.failure + (out.lscm_failure.empty() ? "" : " (LSCM: " + out.lscm_failure + ")");
    out.flat.uv.clear();
    return out;
  }
  if (out.flat.flipped > 0) {
    out.note = out.flat.method + " map flipped " + std::to_string(out.flat.flipped) + " triangles: rejected";
    out.flat.uv.clear();
    return out;
  }
  // The outer boundary is the uv loop enclosing the largest area; the others bound holes.
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::string> names;
  auto uv_loops = [&] {
    out.boundary.clear();
    out.hole_boundaries.clear();
    const std::vector<int>* outer = nullptr;
    double best = -1;
    for (const auto& loop : comp.boundary_loops) {
      double area = 0;
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const auto &a = out.flat.uv[loop[i]], &b = out.flat.uv[loop[(i + 1) % loop.size()]];
        area += a[0] * b[1] - a[1] * b[0];
      }
      if (std::abs(area) > best) best = std::abs(area), outer = &loop;
    }
    for (int v : *outer) out.boundary.push_back(out.flat.uv[v]);
    loops = {out.boundary};
    names = {"the outer boundary"};
    for (const auto& loop : comp.boundary_loops) {
      if (&loop == outer) continue;
      names.push_back("holes[" + std::to_string(out.hole_boundaries.size()) + "]");
      out.hole_boundaries.emplace_back();
      for (int v : loop) out.hole_boundaries.back().push_back(out.flat.uv[v]);
      loops.push_back(out.hole_boundaries.back());
    }
    return fit::region_layout_problem(loops, names);
  };
  // A map without flipped triangles can still overlap itself globally (the boundary crossing itself, a hole crossing
  // the outer boundary); then the convex-combination map, injective by construction, replaces it.
  std::string layout = uv_loops();
  if (!layout.empty() && out.flat.method == "lscm") {
    start = Clock::now();
    out.lscm_failure = "the uv boundary loops are no region: " + layout;
    Flattening convex = flatten_convex(comp.mesh, comp.boundary_loops, nullptr);
    out.flatten_seconds += seconds_since(start);
    if (convex.failure.empty() && convex.flipped == 0) {
      out.flat = std::move(convex);
      layout = uv_loops();
    }
  }
  if (!layout.empty()) {
    out.note = "no curve: the uv boundary loops are no region: " + layout;
    return out;
  }
  start = Clock::now();
  try {
    fit::RegionFit region = fit::fit_region(loops, names, fit_options);
    out.fit = std::move(region.outer);
    out.hole_fits = std::move(region.holes);
    out.has_curve = region.problem.empty();
    if (!out.fit.converged) {
      std::ostringstream why;
      why << "no curve: fit not converged at " << out.fit.control_points << " control points: Hausdorff error "
          << out.fit.max_error << (out.fit.max_error > out.fit.tolerance ? " > " : " <= ") << "tolerance "
          << out.fit.tolerance << (out.fit.simple ? "" : ", self-intersecting");
      out.note = why.str();
    } else if (!region.problem.empty()) {
      out.note = "no curve: " + region.problem;
    }
  } catch (const fit::UnfittablePolyline& e) {
    out.note = std::string("boundary cannot be fitted: ") + e.what();
  }
  out.fit_seconds = seconds_since(start);
  return out;
}

int run_slices(const SlicesOptions& o, std::ostream& report) {
  if (o.automatic == (!o.min_specs.empty() || !o.max_specs.empty()))
    throw InputError("constraints: give either --auto or both --min and --max");
  if (!o.automatic && (o.min_specs.empty() || o.max_specs.empty()))
    throw InputError("constraints: --min and --max each need at least one vertex id or point");
  if (o.slices > 0 && o.epsilon > 0) throw InputError("spacing: give at most one of --slices N and --epsilon E");
  if (o.output_dir.empty()) throw InputError("-o: an output directory is required");
  std::error_code ec;
  if (fs::exists(o.output_dir, ec)) {
    if (!fs::is_directory(o.output_dir, ec)) throw InputError(o.output_dir + ": exists and is not a directory");
    if (!fs::is_empty(o.output_dir, ec) && !o.force)
      throw InputError(o.output_dir + ": output directory is not empty (use --force to overwrite)");
  }
  const fs::path mesh_path = fs::weakly_canonical(fs::absolute(o.input), ec);
  if (mesh_path.parent_path() == fs::weakly_canonical(fs::absolute(o.output_dir), ec) &&
      written_by_slices(mesh_path.filename().string()))
    throw InputError(o.input + ": the mesh is one of the files -o " + o.output_dir + " replaces; refusing to overwrite it");

  const auto wall = Clock::now();
  LoadTimes load;
  SurfaceMesh surface;
  TetMesh mesh;
  double constraint_seconds = 0;
  // Everything from here on computes in the unit frame; what is written is mapped back to mesh space.
  Similarity frame;
  std::vector<Point3> input_points;  // mesh-space coordinates of the input vertices, written as they were read
  if (lower_extension(o.input) == ".mesh") {
    mesh = load_tet_mesh(o.input, o.tetgen, surface, &load);
    input_points = mesh.points;
    frame = unit_frame_of(mesh.points);
    for (auto& p : mesh.points) p = snapped(frame.to_frame(p));
    surface = boundary_surface(mesh);
  } else {
    auto t0 = Clock::now();
    surface = parse_surface(o.input);
    load.read = seconds_since(t0);
    t0 = Clock::now();
    const PrefaultedHeap for_tetgen(surface);
    validate_surface(surface, o.input);
    load.validate = seconds_since(t0);
    input_points = surface.points;
    frame = unit_frame_of(surface.points);
    for (auto& p : surface.points) p = snapped(frame.to_frame(p));
    t0 = Clock::now();
    mesh = tetrahedralize(surface, o.tetgen);
    load.tetrahedralize = seconds_since(t0);
  }
  report << "tet mesh: " << mesh.points.size() << " vertices, " << mesh.tets.size() << " tets, "
         << mesh.boundary_faces.size() << " boundary faces\n";

  std::vector<int> zero, one;
  nlohmann::json constraints;
  if (o.automatic) {
    const auto t0 = Clock::now();
    const AutoConstraints a = auto_constraints(surface);
    constraint_seconds = seconds_since(t0);
    zero = {a.min_vertex};
    one = {a.max_vertex};
    constraints["mode"] = "auto";
    constraints["reason"] = a.reason;
    report << "auto: " << a.reason << "\n";
  } else {
    const auto t0 = Clock::now();
    zero = resolve_constraints(o.min_specs, mesh, surface, "--min", frame);
    one = resolve_constraints(o.max_specs, mesh, surface, "--max", frame);
    constraints["mode"] = "manual";
    constraint_seconds = seconds_since(t0);
  }
  for (int v : zero)
    if (std::binary_search(one.begin(), one.end(), v))
      throw InputError("--min/--max: vertex " + std::to_string(v) + " is in both sets");
  auto mesh_point = [&](int v) {
    return v < static_cast<int>(input_points.size()) ? input_points[v] : frame.to_mesh(mesh.points[v]);
  };
  for (const char* key : {"min", "max"}) {
    nlohmann::json list = nlohmann::json::array();
    for (int v : (key[1] == 'i' ? zero : one)) list.push_back({{"vertex", v}, {"point", point_json(mesh_point(v))}});
    constraints[key] = list;
  }
  // Pin regions (the method's V_B): a single pinned vertex makes f spike around it, so every surface vertex within
  // the pin radius of a given vertex is pinned as well.
  double diagonal = 0;
  {
    Point3 lo = surface.points[0], hi = surface.points[0];
    for (const auto& p : surface.points)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) * frame.scale;
  }
  const double pin_radius = o.pin_radius >= 0 ? o.pin_radius : default_pin_radius * diagonal;
  std::vector<char> on_surface(mesh.points.size(), 0);
  for (const auto& t : surface.triangles)
    for (int v : t) on_surface[v] = 1;
  auto pin_region = [&](const std::vector<int>& seeds) {
    std::vector<int> region;
    const double r = pin_radius / frame.scale;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      if (!on_surface[v]) continue;
      for (int s : seeds)
        if (dist2(mesh.points[v], mesh.points[s]) <= r * r) {
          region.push_back(static_cast<int>(v));
          break;
        }
    }
    return region;
  };
  zero = pin_region(zero);
  one = pin_region(one);
  for (int v : zero)
    if (std::binary_search(one.begin(), one.end(), v))
      throw InputError("--pin-radius: " + std::to_string(pin_radius) + " pins vertex " + std::to_string(v) +
                       " to both f = 0 and f = 1 (choose a smaller radius)");
  constraints["pin_radius"] = pin_radius;
  constraints["pin_radius_rule"] = o.pin_radius >= 0 ? "given" : "0.02 x bounding-box diagonal";
  constraints["pinned_min"] = zero.size();
  constraints["pinned_max"] = one.size();
  report << "pins: radius " << pin_radius << ", " << zero.size() << " vertices at f = 0, " << one.size() << " at f = 1\n";

  // The tet adjacency, for the flow tracer and the links between components, on another core while f is solved.
  const auto adjacency_policy = o.threads == 1 ? std::launch::deferred : std::launch::async;
  std::future<std::vector<std::array<int, 4>>> adjacency =
      std::async(adjacency_policy, [&mesh] { return face_neighbours(mesh); });
  auto start = Clock::now();
  HarmonicOptions hopt;
  hopt.solver = o.solver;
  HarmonicResult harmonic = solve_harmonic(mesh, zero, one, hopt);
  double solve_seconds = seconds_since(start);

  // The pinned neighbourhoods: tets with a pinned corner. Levels go where f is free of them, (f_low, f_high): above
  // every value of the tets at f = 0 and below every value of those at f = 1, so no level is spent on a pin.
  std::vector<char> pinned(mesh.points.size(), 0);
  for (int v : zero) pinned[v] = 1;
  for (int v : one) pinned[v] = 1;
  std::vector<char> pinned_tet;
  double f_low = 0, f_high = 1;
  auto find_free_range = [&] {
    pinned_tet.assign(mesh.tets.size(), 0);
    f_low = 0, f_high = 1;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      const auto& tet = mesh.tets[t];
      bool at_zero = false, at_one = false;
      for (int v : tet) at_zero |= pinned[v] && harmonic.values[v] == 0, at_one |= pinned[v] && harmonic.values[v] == 1;
      pinned_tet[t] = at_zero || at_one;
      for (int v : tet) {
        if (at_zero) f_low = std::max(f_low, harmonic.values[v]);
        if (at_one) f_high = std::min(f_high, harmonic.values[v]);
      }
    }
  };
  find_free_range();
  std::string tetgen_used = lower_extension(o.input) == ".mesh" ? "" : o.tetgen;
  // No free range: TetGen's `Y` left a coarse surface's solid as cones to a few interior points (the bundled
  // 162-vertex sphere: 320 tets around one centre). With the default switches, mesh again with a volume bound
  // (diagonal^3 / 5000 in the unit frame) so the pins' tets stay near the pins.
  if (!(f_low < f_high) && o.tetgen == default_tetgen_switches && lower_extension(o.input) != ".mesh") {
    const auto t0 = Clock::now();
    std::ostringstream refined;
    refined << default_tetgen_switches << "a" << std::pow(diagonal / frame.scale, 3) / 5000;
    tetgen_used = refined.str();
    adjacency.wait();  // it reads the mesh replaced here
    mesh = tetrahedralize(surface, tetgen_used);
    adjacency = std::async(adjacency_policy, [&mesh] { return face_neighbours(mesh); });
    load.tetrahedralize += seconds_since(t0);
    report << "tet mesh refined (no level outside the pins' tets; TetGen " << refined.str() << "): " << mesh.points.size()
           << " vertices, " << mesh.tets.size() << " tets\n";
    pinned.resize(mesh.points.size(), 0);
    start = Clock::now();
    harmonic = solve_harmonic(mesh, zero, one, hopt);
    solve_seconds += seconds_since(start);
    find_free_range();
  }
  report << "harmonic: residual " << harmonic.residual << ", free values in [" << harmonic.min_free << ", "
         << harmonic.max_free << "], " << harmonic.outside_range << " outside [0, 1], " << harmonic.interior_extrema
         << " interior local extrema";
  if (o.solver == Solver::cg) report << ", " << harmonic.iterations << " CG iterations";
  report << "\n";
  if (!(f_low < f_high)) f_low = 0, f_high = 1;  // the neighbourhoods overlap in f: fall back to the whole range
  report << "free range: levels in (" << f_low << ", " << f_high << "), outside the tets around pinned vertices\n";

  start = Clock::now();
  const FlowTracer tracer(mesh, harmonic.values, adjacency.get());
  const std::size_t seeds = std::max<std::size_t>(1, o.flow_seeds);
  const double epsilon = o.slices > 0 ? 0 : o.epsilon > 0 ? o.epsilon : diagonal / default_epsilon_divisor;
  EpsilonSpacing spacing;
  if (o.slices > 0) {
    spacing.levels = uniform_levels(o.slices, f_low, f_high);
    if (static_cast<int>(spacing.levels.size()) > o.max_slices)
      throw InputError("--slices: " + std::to_string(o.slices) + " is more than --max-slices " + std::to_string(o.max_slices));
  } else {
    // From just above f = 0 when there is no free range: level 0 is the pinned set itself and seeds no flow line.
    spacing = epsilon_spacing(tracer, epsilon / frame.scale, o.max_slices, seeds, f_low > 0 ? f_low : 1e-6, f_high);
    if (spacing.levels.empty()) spacing.levels = {f_low / 2 + f_high / 2};  // E longer than every flow line: one slice
  }
  std::vector<double> levels = spacing.levels;
  std::vector<double> sorted_f = harmonic.values;
  std::sort(sorted_f.begin(), sorted_f.end());
  // Keep the levels' order and spacing: in flat regions of f (e.g. a big body between point constraints) --epsilon
  // levels can be 1e-5 apart, so each may move by at most a tenth of the distance to its neighbours.
  {
    const std::vector<double> planned = levels;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const double lo = i > 0 ? planned[i] - planned[i - 1] : planned[i];
      const double hi = i + 1 < planned.size() ? planned[i + 1] - planned[i] : 1 - planned[i];
      const double room = 0.1 * std::min(lo, hi);
      levels[i] = separate_level(sorted_f, planned[i], std::min(1e-7, room / 200));
    }
  }
  // A level just below and just above every critical value where the level's components or holes can change,
  // halfway to the nearest other vertex value, so no uniform step can pass over a narrow critical band. Inside the
  // pins' tets only the changes a pin cannot cause count: next to a one-vertex pin on a coarse mesh a handle's first
  // split can lie there (the eight with --auto: 0.1758 where the free range starts at 0.1775), and without its
  // levels the sweep saw no handle and reported a GSM of the wrong Euler characteristic as complete; but the caps
  // rising from several f = 0 pin points merge and close rings there (8 points on a circle of the torus), which is
  // the pins' doing. Next to the f = 1 pins it is the other way round. A hole born from or closed to a point (a local
  // minimum or maximum of f on the surface) is no pin's doing at either end: couplingdown's last two holes close at
  // 0.783 and 0.787, above its free range, and without their levels its GSM ended in an open tube.
  tbb::task_arena flow_arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  std::vector<CriticalVertex> all_critical;
  flow_arena.execute([&] { all_critical = critical_vertices(mesh, harmonic.values); });
  std::vector<CriticalVertex> critical;  // free vertices only: the pinned sets are the ends of the range
  for (const auto& c : all_critical)
    if (c.value > 0 && c.value < 1) critical.push_back(c);
  const std::size_t regular_levels = levels.size();
  struct Placed {
    double value;
    int critical_vertex;  // -1 for a regular or refined level
    bool below;           // just below the critical value (else just above)
    bool refined = false;
  };
  std::vector<Placed> placed;
  for (double u : levels) placed.push_back({u, -1, false});
  for (double u : o.refine_levels) {
    if (!(u > f_low && u < f_high)) throw InputError("refined level " + std::to_string(u) + " is outside the free range");
    placed.push_back({separate_level(sorted_f, u, 1e-9), -1, false, true});
  }
  for (const auto& c : critical) {
    if (!changes_components_or_holes(c.kind)) continue;
    const bool surface_extremum = c.kind == "hole_born" || c.kind == "hole_closed";
    if (c.value <= f_low && c.kind != "split" && c.kind != "merge_split" && !surface_extremum) continue;
    if (c.value >= f_high && c.kind != "merge" && c.kind != "merge_split" && !surface_extremum) continue;
    const auto at = std::lower_bound(sorted_f.begin(), sorted_f.end(), c.value);
    const auto past = std::upper_bound(sorted_f.begin(), sorted_f.end(), c.value);
    const double lower = at == sorted_f.begin() ? 0 : *(at - 1), upper = past == sorted_f.end() ? 1 : *past;
    placed.push_back({lower / 2 + c.value / 2, c.vertex, true});
    placed.push_back({c.value / 2 + upper / 2, c.vertex, false});
  }
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.value < b.value; });
  placed.erase(std::unique(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.value == b.value; }),
               placed.end());
  // A hole born at a vertex and closed again by the next critical vertex, with no regular level between them, is a
  // dent of the surface thinner than the regular spacing, which no mid-structure could follow: where the level's
  // topology is the same across the levels enclosing the pair, the pair gets no levels of its own (kitten-2500: a
  // hole at its tail living 0.02 epsilon gave 5 sheets each within f 0.00003 and an unresolved pair, and the level just
  // past the saddle closing it, a C whose lips touch, flattened onto a circle: a curve element between sheets).
  // Only the levels of the pair's own two vertices go: a level of a third change between them keeps them.
  std::map<int, std::string> kind_of;
  for (const auto& c : critical) kind_of[c.vertex] = c.kind;
  std::size_t dents_dropped = 0;
  for (std::size_t k = 1; k + 4 < placed.size(); ++k) {
    const int born = placed[k].critical_vertex, closer = placed[k + 2].critical_vertex;
    if (born < 0 || kind_of[born] != "hole_born" || closer < 0 || closer == born) continue;
    if (!placed[k].below || placed[k + 1].critical_vertex != born || !placed[k + 2].below ||
        placed[k + 3].critical_vertex != closer)
      continue;
    if (!band_keeps_topology(mesh, harmonic.values, born, placed[k - 1].value, placed[k + 4].value)) continue;
    placed.erase(placed.begin() + static_cast<std::ptrdiff_t>(k), placed.begin() + static_cast<std::ptrdiff_t>(k + 4));
    ++dents_dropped;
    --k;  // the level after the pair may open the next one
  }
  levels.clear();
  for (const auto& p : placed) levels.push_back(p.value);
  if (static_cast<int>(levels.size()) > o.max_slices)
    throw InputError("--max-slices: " + std::to_string(regular_levels) + " regular levels and " +
                     std::to_string(levels.size() - regular_levels) + " around critical values exceed " +
                     std::to_string(o.max_slices));
  // eps_i for the levels actually used: slice i to slice i+1, the last one to the top of the free range, and its
  // bottom to the first.
  const int n = static_cast<int>(levels.size());
  std::vector<FlowGap> gaps(n);
  flow_arena.execute([&] {
    // The top of the range: f_high, or halfway to 1 when a critical level lies above it.
    const double top = levels[n - 1] < f_high ? f_high : levels[n - 1] / 2 + 0.5;
    tbb::parallel_for(0, n, [&](int i) { gaps[i] = tracer.gap(levels[i], i + 1 < n ? levels[i + 1] : top, seeds); });
  });
  // Likewise the bottom: f_low, or halfway from 0 when a critical level lies below it.
  const double bottom = !(f_low > 0) ? std::min(1e-6, levels[0] / 2) : f_low < levels[0] ? f_low : levels[0] / 2;
  FlowGap first_gap = tracer.gap(bottom, levels[0], seeds);
  const double flow_seconds = seconds_since(start);
  first_gap.epsilon *= frame.scale;  // lengths in mesh space from here on
  for (auto& g : gaps) g.epsilon *= frame.scale;
  double eps_min = first_gap.epsilon, eps_max = first_gap.epsilon;
  std::size_t stalled = first_gap.stalled;
  for (const auto& g : gaps) eps_min = std::min(eps_min, g.epsilon), eps_max = std::max(eps_max, g.epsilon), stalled += g.stalled;
  report << "spacing: " << n << " levels, eps from the bottom of the free range to the first " << first_gap.epsilon << ", eps_i in [" << eps_min
         << ", " << eps_max << "]";
  if (epsilon > 0) report << " (target " << epsilon << ")";
  report << ", " << stalled << " of the traced flow lines stalled\n";

  fs::create_directories(o.output_dir, ec);
  if (ec) throw IoError(o.output_dir + ": cannot create directory (" + ec.message() + ")");
  if (o.force)  // remove what an earlier run wrote, so no stale slice stays behind
    for (const auto& entry : fs::directory_iterator(o.output_dir))
      if (written_by_slices(entry.path().filename().string())) fs::remove(entry.path(), ec);

  std::vector<nlohmann::json> slice_json(n);
  std::atomic<int> done{0};
  std::atomic<int> problems{0};
  std::mutex progress_mutex;
  std::vector<double> slice_seconds(n), flatten_seconds(n), fit_seconds(n), write_seconds(n);
  std::vector<std::vector<LinkedComponent>> linked(n);
  const bool bar = o.progress || isatty(2);
  auto work = [&](int i) {
    auto t0 = Clock::now();
    std::vector<SliceComponent> comps = split_components(level_set(mesh, harmonic.values, levels[i]));
    slice_seconds[i] = seconds_since(t0);
    nlohmann::json sj;
    sj["index"] = i;
    sj["value"] = levels[i];
    if (placed[i].refined) {
      sj["placed"] = "refined";
    } else if (placed[i].critical_vertex < 0) {
      sj["placed"] = "regular";
    } else {
      sj["placed"] = placed[i].below ? "below_critical" : "above_critical";
      sj["critical_vertex"] = placed[i].critical_vertex;
    }
    sj["epsilon"] = gaps[i].epsilon;
    sj["epsilon_seeds"] = gaps[i].seeds;
    sj["epsilon_stalled"] = gaps[i].stalled;
    sj["components"] = nlohmann::json::array();
    bool crosses_free_tet = false;
    for (const auto& comp : comps)
      for (int t : comp.mesh.tets) crosses_free_tet |= !pinned_tet[t];
    sj["pinned_only"] = !crosses_free_tet;
    for (std::size_t j = 0; j < comps.size(); ++j) {
      linked[i].push_back({comps[j].mesh.tets.front(), comps[j].holes()});
      ProcessedComponent pc = process_component(std::move(comps[j]), o.fit);
      to_mesh_space(pc, frame);
      flatten_seconds[i] += pc.flatten_seconds;
      fit_seconds[i] += pc.fit_seconds;
      t0 = Clock::now();
      char stem[64];
      std::snprintf(stem, sizeof stem, "slice_%04d_c%zu", i, j);
      write_ply((fs::path(o.output_dir) / (std::string(stem) + ".ply")).string(), pc.component.mesh, pc.flat.uv);
      nlohmann::json cj;
      cj["mesh"] = std::string(stem) + ".ply";
      cj["genus"] = pc.component.genus;
      cj["holes"] = pc.component.holes();
      cj["flattened"] = !pc.flat.uv.empty();
      cj["flipped"] = pc.flat.flipped;
      if (!pc.flat.uv.empty()) cj["flatten_method"] = pc.flat.method;
      if (pc.flat.method != "lscm") {
        cj["lscm_flipped"] = pc.lscm_flipped;
        cj["lscm_blend"] = pc.flat.lscm_blend;
        if (!pc.lscm_failure.empty()) cj["lscm_failure"] = pc.lscm_failure;
      }
      const std::string region_file = std::string(stem) + ".region.json";
      if (pc.has_curve) {
        // The manifest names only curves gsm medial accepts: the written file goes through its loader (exact
        // checks, certified simplicity), and a refused curve is removed. A region goes through the region loader
        // (every curve simple, the holes disjoint and inside the outer curve, certified); its outer curve is the
        // curve file's, number for number, so that one load covers the curve file too. The sweep loads the same
        // file: under gsm run the loaded region is kept for it (KeptRegions).
        const std::string curve_path = (fs::path(o.output_dir) / (std::string(stem) + ".json")).string();
        const std::string region_path = (fs::path(o.output_dir) / region_file).string();
        fit::write_curve_json(curve_path, pc.fit);
        try {
          const std::string& checked = pc.hole_fits.empty() ? curve_path : region_path;
          if (!pc.hole_fits.empty()) write_file_atomically(region_path, fit::region_json_text({pc.fit, pc.hole_fits, ""}));
          load_and_keep_region_file(checked);
          if (o.curve_checked) o.curve_checked(checked);
        } catch (const InputError& e) {
          std::error_code ignored;
          fs::remove(curve_path, ignored);
          fs::remove(region_path, ignored);
          pc.has_curve = false;
          pc.note = std::string("no curve: gsm medial refuses the fitted curve: ") + e.what();
        }
      }
      cj["fit_tolerance"] = pc.fit.tolerance;
      cj["control_points"] = pc.fit.control_points;
      if (pc.has_curve) {
        cj["curve"] = std::string(stem) + ".json";
        cj["fit_error"] = pc.fit.max_error;
      } else {
        cj["curve"] = nullptr;
        cj["fit_error"] = nullptr;
      }
      if (pc.component.holes() > 0) {
        cj["region"] = pc.has_curve ? nlohmann::json(region_file) : nlohmann::json();
        double worst = pc.fit.max_error;
        for (const auto& hole : pc.hole_fits) worst = std::max(worst, hole.max_error);
        cj["region_fit_error"] = pc.has_curve ? nlohmann::json(worst) : nlohmann::json();
      }
      if (!pc.note.empty()) {
        cj["note"] = pc.note;
        ++problems;
      }
      sj["components"].push_back(cj);
      write_seconds[i] += seconds_since(t0);
    }
    slice_json[i] = std::move(sj);
    const int finished = ++done;
    if (bar) {
      std::lock_guard lock(progress_mutex);
      const int width = 40, filled = finished * width / n;
      std::fprintf(stderr, "\r[%s%s] %d/%d slices", std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                   finished, n);
      if (finished == n) std::fprintf(stderr, "\n");
    }
  };
  start = Clock::now();
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  arena.execute([&] { tbb::parallel_for(0, n, work); });
  const double parallel_seconds = seconds_since(start);

  start = Clock::now();
  const nlohmann::json events = link_components(mesh, tracer.neighbours(), harmonic.values, levels, critical, linked, arena);
  for (int i = 0; i < n; ++i)
    for (std::size_t j = 0; j < linked[i].size(); ++j) {
      auto& cj = slice_json[i]["components"][j];
      cj["id"] = linked[i][j].id;
      cj["prev"] = linked[i][j].prev;
      cj["next"] = linked[i][j].next;
    }
  const double link_seconds = seconds_since(start);
  start = Clock::now();
  write_tet_mesh((fs::path(o.output_dir) / "tet_mesh.ply").string(), mesh, harmonic.values, mesh_point);
  const double tet_write_seconds = seconds_since(start);
  nlohmann::json critical_json = nlohmann::json::array();
  for (const auto& c : critical)
    critical_json.push_back({{"vertex", c.vertex}, {"point", point_json(mesh_point(c.vertex))}, {"value", c.value},
                             {"kind", c.kind}, {"boundary", c.boundary}, {"lower_components", c.lower_components},
                             {"upper_components", c.upper_components}});

  int pinned_levels = 0;
  for (const auto& sj : slice_json) pinned_levels += sj["pinned_only"].get<bool>();
  report << "pinned levels: " << pinned_levels << " of " << n << " cross only tets around pinned vertices\n";

  nlohmann::json manifest;
  manifest["schema"] = "gsm.slices/1";
  manifest["input"] = o.input;
  manifest["constraints"] = constraints;
  manifest["tet_mesh"] = {{"file", "tet_mesh.ply"}, {"vertices", mesh.points.size()}, {"tets", mesh.tets.size()},
                          {"tetgen", tetgen_used}};
  manifest["harmonic"] = {{"solver", o.solver == Solver::cg ? "cg" : "cholmod"}, {"residual", harmonic.residual},
                          {"min_free", harmonic.min_free}, {"max_free", harmonic.max_free},
                          {"outside_range", harmonic.outside_range}, {"interior_extrema", harmonic.interior_extrema}};
  manifest["spacing"] = {{"mode", o.slices > 0 ? "slices" : o.epsilon > 0 ? "epsilon" : "default_epsilon"},
                         {"free_range", {f_low, f_high}},
                         {"pinned_levels", pinned_levels},
                         {"epsilon_definition", "longest traced gradient-flow line from slice i to slice i+1 (docs/slices.md)"},
                         {"seeds_per_level", seeds},
                         {"epsilon_first", first_gap.epsilon},
                         {"epsilon_min", eps_min},
                         {"epsilon_max", eps_max},
                         {"stalled_lines", stalled},
                         {"dents_dropped", dents_dropped}};
  if (o.slices > 0) manifest["spacing"]["count"] = o.slices;
  else manifest["spacing"]["target"] = epsilon;
  manifest["critical"] = critical_json;
  manifest["events"] = events;
  manifest["slices"] = slice_json;
  {
    write_file_atomically((fs::path(o.output_dir) / "manifest.json").string(), manifest.dump(1) + "\n");
  }

  std::size_t components = 0;
  for (const auto& sj : slice_json) components += sj["components"].size();
  std::size_t critical_levels = 0;
  for (const auto& c : critical) critical_levels += changes_components_or_holes(c.kind);
  report << "critical: " << critical.size() << " free critical vertices, " << critical_levels
         << " where components or holes can change (a level just below and above each), " << dents_dropped
         << " dents (a hole born and closed within a regular gap) without levels of their own; " << events.size() << " events\n";
  report << "slices: " << n << " levels, " << components << " components, " << problems << " without a fitted curve or with a note\n";
  if (o.timings) {
    auto sum = [](const std::vector<double>& v) { double s = 0; for (double x : v) s += x; return s; };
    report << "timing read " << load.read << "\ntiming validate " << load.validate << "\ntiming tetrahedralize "
           << load.tetrahedralize << "\ntiming constraints " << constraint_seconds << "\ntiming solve " << solve_seconds << "\ntiming flow " << flow_seconds << "\ntiming slice " << sum(slice_seconds)
           << "\ntiming flatten " << sum(flatten_seconds) << "\ntiming fit " << sum(fit_seconds) << "\ntiming write "
           << sum(write_seconds) << "\ntiming link " << link_seconds << "\ntiming write_tet_mesh " << tet_write_seconds << "\ntiming slices_wall " << parallel_seconds << "\ntiming total_wall " << seconds_since(wall)
           << "\n";
  }
  return problems;
}

}  // namespace gsm::mesh
