#include "robust/sweep/slices_dir.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "reference/core/input_error.hpp"
#include "robust/mesh/tet.hpp"

namespace gsm::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw InputError(where + ": " + what); }

const Json& field(const Json& object, const std::string& name, const std::string& where) {
  if (!object.is_object()) fail(where, "expected an object");
  const auto it = object.find(name);
  if (it == object.end()) fail(where + "." + name, "missing");
  return *it;
}

double number(const Json& value, const std::string& where) {
  if (!value.is_number()) fail(where, "expected a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(where, "not a finite number");
  return x;
}

int integer(const Json& value, const std::string& where, int lo = 0) {
  if (!value.is_number_integer()) fail(where, "expected an integer");
  const auto x = value.get<long long>();
  if (x < lo || x > 1'000'000'000) fail(where, "out of range (" + std::to_string(x) + ")");
  return static_cast<int>(x);
}

std::string text(const Json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "expected a string");
  return value.get<std::string>();
}

std::vector<int> id_list(const Json& value, const std::string& where) {
  if (!value.is_array()) fail(where, "expected an array of component ids");
  std::vector<int> out;
  for (std::size_t k = 0; k < value.size(); ++k) out.push_back(integer(value[k], where + "[" + std::to_string(k) + "]"));
  return out;
}

// A file name inside the directory: no absolute path and no "..", so a manifest cannot point the sweep elsewhere.
std::string relative_file(const Json& value, const std::string& where) {
  const std::string name = text(value, where);
  const fs::path p(name);
  if (name.empty() || p.is_absolute() || std::any_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; }))
    fail(where, "'" + name + "' is not a file name inside the slices directory");
  return name;
}

// A minimal ASCII PLY reader: the header's elements in order, each row as numbers (lists flattened after their
// count). Enough for the two PLY kinds gsm slices writes; anything else is refused with the line it failed on.
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<std::string> properties;  // "list:NAME" for a list property
  std::vector<std::vector<double>> rows;
};

// The next number of `rest`, past blanks, which is then advanced past it; false when there is none. from_chars, not
// a stream: the tet mesh of a large solid has millions of numbers (rockerarm's took 0.4 s through istringstream).
bool next_number(std::string_view& rest, double& x) {
  std::size_t i = 0;
  while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t' || rest[i] == '\r')) ++i;
  if (i < rest.size() && rest[i] == '+') ++i;  // a stream takes a leading '+', from_chars does not
  const auto [end, error] = std::from_chars(rest.data() + i, rest.data() + rest.size(), x);
  if (error != std::errc()) return false;
  rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
  return true;
}

std::vector<PlyElement> read_ascii_ply(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read (" + ec.message() + ")");
  std::ifstream in(path);
  if (!in) fail(path, "cannot read");
  std::string line;
  if (!std::getline(in, line) || line != "ply") fail(path, "not a PLY file (first line is not 'ply')");
  std::vector<PlyElement> elements;
  bool ascii = false;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string kind;
      words >> kind;
      ascii = kind == "ascii";
    } else if (key == "element") {
      PlyElement e;
      long long count = -1;
      words >> e.name >> count;
      // Each row needs at least two bytes: a header claiming more cannot be honest and must not be allocated.
      if (!words || count < 0 || static_cast<unsigned long long>(count) > size / 2)
        fail(path, "line " + std::to_string(line_number) + ": bad element count");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) fail(path, "line " + std::to_string(line_number) + ": property before any element");
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        name = "list:" + name;
      } else {
        words >> name;
      }
      elements.back().properties.push_back(name);
    } else if (key == "end_header") {
      break;
    } else if (key != "comment" && key != "obj_info") {
      fail(path, "line " + std::to_string(line_number) + ": unexpected header line '" + line + "'");
    }
  }
  if (!ascii) fail(path, "only ASCII PLY is read (the format gsm slices writes)");
  for (auto& e : elements) {
    e.rows.reserve(e.count);
    for (std::size_t r = 0; r < e.count; ++r) {
      ++line_number;
      if (!std::getline(in, line)) fail(path, "ends before element " + e.name + " row " + std::to_string(r));
      std::string_view words(line);
      std::vector<double> row;
      row.reserve(e.properties.size() + 3);  // one allocation per row (a triangle's list is 1 + 3 numbers)
      for (const auto& p : e.properties) {
        double x = 0;
        if (!next_number(words, x) || !std::isfinite(x))
          fail(path, "line " + std::to_string(line_number) + ": property " + p + " is not a finite number");
        if (p.rfind("list:", 0) == 0) {
          if (x < 0 || x > 64 || x != std::floor(x)) fail(path, "line " + std::to_string(line_number) + ": bad list length");
          row.push_back(x);
          for (int k = 0; k < static_cast<int>(x); ++k) {
            double y = 0;
            if (!next_number(words, y) || !std::isfinite(y)) fail(path, "line " + std::to_string(line_number) + ": list entry missing");
            row.push_back(y);
          }
        } else {
          row.push_back(x);
        }
      }
      e.rows.push_back(std::move(row));
    }
  }
  return elements;
}

const PlyElement& element(const std::vector<PlyElement>& elements, const std::string& name, const std::string& path) {
  for (const auto& e : elements)
    if (e.name == name) return e;
  fail(path, "no element '" + name + "'");
}

int column(const PlyElement& e, const std::string& name, const std::string& path) {
  const auto it = std::find(e.properties.begin(), e.properties.end(), name);
  if (it == e.properties.end()) fail(path, "element " + e.name + " has no property '" + name + "'");
  return static_cast<int>(it - e.properties.begin());
}

// Vertex ids of a list row (count first), each checked against `bound`.
template <std::size_t N>
std::array<int, N> index_row(const std::vector<double>& row, std::size_t bound, const std::string& path, std::size_t r,
                             const std::string& what) {
  if (row.size() != N + 1 || row[0] != N)
    fail(path, what + " " + std::to_string(r) + ": expected " + std::to_string(N) + " vertex indices");
  std::array<int, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    const double x = row[k + 1];
    if (x < 0 || x >= static_cast<double>(bound) || x != std::floor(x))
      fail(path, what + " " + std::to_string(r) + ": vertex index " + std::to_string(x) + " out of range");
    out[k] = static_cast<int>(x);
  }
  return out;
}

}  // namespace

Manifest read_manifest(const std::string& directory) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) fail(directory, "not a directory (expected the output of gsm slices)");
  const std::string path = (fs::path(directory) / "manifest.json").string();
  std::ifstream in(path);
  if (!in) fail(path, "cannot read (is " + directory + " a gsm slices output directory?)");
  Json j;
  try {
    j = Json::parse(in);
  } catch (const std::exception&) {
    fail(path, "not valid JSON");
  }
  if (!j.is_object()) fail(path, "expected a JSON object");
  const std::string where = path;
  if (text(field(j, "schema", where), where + ".schema") != "gsm.slices/1")
    fail(where + ".schema", "expected \"gsm.slices/1\"");
  Manifest m;
  m.directory = directory;
  if (j.contains("input") && j["input"].is_string()) m.input = j["input"].get<std::string>();
  m.tet_mesh = (fs::path(directory) / relative_file(field(field(j, "tet_mesh", where), "file", where + ".tet_mesh"),
                                                    where + ".tet_mesh.file"))
                   .string();
  const Json& slices = field(j, "slices", where);
  if (!slices.is_array() || slices.empty()) fail(where + ".slices", "expected a non-empty array");
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const std::string w = where + ".slices[" + std::to_string(i) + "]";
    SliceEntry s;
    s.index = integer(field(slices[i], "index", w), w + ".index");
    if (s.index != static_cast<int>(i)) fail(w + ".index", "expected " + std::to_string(i));
    s.value = number(field(slices[i], "value", w), w + ".value");
    if (i > 0 && !(s.value > m.slices.back().value)) fail(w + ".value", "levels must increase");
    s.epsilon = number(field(slices[i], "epsilon", w), w + ".epsilon");
    if (!(s.epsilon > 0)) fail(w + ".epsilon", "must be > 0");
    const Json& placed = field(slices[i], "placed", w);
    if (!placed.is_string()) fail(w + ".placed", "expected a string");
    s.placed = placed.get<std::string>();
    if (s.placed != "regular" && s.placed != "below_critical" && s.placed != "above_critical" && s.placed != "refined")
      fail(w + ".placed", "expected regular, below_critical, above_critical or refined, not \"" + s.placed + "\"");
    const Json& comps = field(slices[i], "components", w);
    if (!comps.is_array()) fail(w + ".components", "expected an array");
    std::set<int> ids;
    for (std::size_t c = 0; c < comps.size(); ++c) {
      const std::string wc = w + ".components[" + std::to_string(c) + "]";
      ComponentEntry e;
      e.id = integer(field(comps[c], "id", wc), wc + ".id");
      if (!ids.insert(e.id).second) fail(wc + ".id", "repeated id " + std::to_string(e.id));
      e.prev = id_list(field(comps[c], "prev", wc), wc + ".prev");
      e.next = id_list(field(comps[c], "next", wc), wc + ".next");
      e.mesh = relative_file(field(comps[c], "mesh", wc), wc + ".mesh");
      const Json& curve = field(comps[c], "curve", wc);
      if (!curve.is_null()) e.curve = relative_file(curve, wc + ".curve");
      e.genus = integer(field(comps[c], "genus", wc), wc + ".genus");
      e.holes = integer(field(comps[c], "holes", wc), wc + ".holes");
      // `region` is written for components with holes only (absent before gsm.slices/1 wrote regions).
      if (const auto r = comps[c].find("region"); r != comps[c].end() && !r->is_null())
        e.region = relative_file(*r, wc + ".region");
      if (comps[c].contains("note") && comps[c]["note"].is_string()) e.note = comps[c]["note"].get<std::string>();
      s.components.push_back(std::move(e));
    }
    m.slices.push_back(std::move(s));
  }
  // Runs: a regular level with the levels above it up to the next regular one (levels below the first regular one
  // join the first run); every level of a run is simplified at the run's whole gap.
  std::vector<std::size_t> run(m.slices.size());
  std::size_t regular_seen = 0;
  for (std::size_t k = 0; k < m.slices.size(); ++k) {
    if (m.slices[k].placed == "regular") ++regular_seen;
    run[k] = regular_seen == 0 ? 0 : regular_seen - 1;
  }
  std::vector<double> gap(std::max<std::size_t>(regular_seen, 1), 0.0);
  for (std::size_t k = 0; k < m.slices.size(); ++k) gap[run[k]] += m.slices[k].epsilon;
  // The last run ends at the top of the free range, not at a regular level: a remainder, not the spacing.
  if (gap.size() > 1) gap.back() = std::max(gap.back(), gap[gap.size() - 2]);
  for (std::size_t k = 0; k < m.slices.size(); ++k) m.slices[k].simplify_epsilon = gap[run[k]];
  // Links must name components of the neighbouring slices, both ways.
  auto find = [&](std::size_t slice, int id) -> const ComponentEntry* {
    for (const auto& c : m.slices[slice].components)
      if (c.id == id) return &c;
    return nullptr;
  };
  for (std::size_t i = 0; i < m.slices.size(); ++i)
    for (std::size_t c = 0; c < m.slices[i].components.size(); ++c) {
      const auto& e = m.slices[i].components[c];
      const std::string wc = where + ".slices[" + std::to_string(i) + "].components[" + std::to_string(c) + "]";
      for (int n : e.next) {
        const ComponentEntry* other = i + 1 < m.slices.size() ? find(i + 1, n) : nullptr;
        if (!other) fail(wc + ".next", "component " + std::to_string(n) + " is not on slice " + std::to_string(i + 1));
        if (std::find(other->prev.begin(), other->prev.end(), e.id) == other->prev.end())
          fail(wc + ".next", "component " + std::to_string(n) + " does not list " + std::to_string(e.id) + " in prev");
      }
      for (int p : e.prev) {
        const ComponentEntry* other = i > 0 ? find(i - 1, p) : nullptr;
        if (!other) fail(wc + ".prev", "component " + std::to_string(p) + " is not on slice " + std::to_string(i - 1));
        if (std::find(other->next.begin(), other->next.end(), e.id) == other->next.end())
          fail(wc + ".prev", "component " + std::to_string(p) + " does not list " + std::to_string(e.id) + " in next");
      }
    }
  if (j.contains("events")) {
    const Json& events = j["events"];
    if (!events.is_array()) fail(where + ".events", "expected an array");
    for (std::size_t k = 0; k < events.size(); ++k) {
      const std::string w = where + ".events[" + std::to_string(k) + "]";
      EventEntry e;
      const Json& between = field(events[k], "between", w);
      if (!between.is_array() || between.size() != 2) fail(w + ".between", "expected [i, i+1]");
      e.below_slice = integer(between[0], w + ".between[0]");
      if (integer(between[1], w + ".between[1]") != e.below_slice + 1 || e.below_slice + 1 >= static_cast<int>(m.slices.size()))
        fail(w + ".between", "expected two consecutive slice indices");
      e.kind = text(field(events[k], "kind", w), w + ".kind");
      e.below = id_list(field(events[k], "below", w), w + ".below");
      e.above = id_list(field(events[k], "above", w), w + ".above");
      e.vertices = id_list(field(events[k], "vertices", w), w + ".vertices");
      m.events.push_back(std::move(e));
    }
  }
  if (j.contains("critical")) {
    const Json& critical = j["critical"];
    if (!critical.is_array()) fail(where + ".critical", "expected an array");
    for (std::size_t k = 0; k < critical.size(); ++k) {
      const std::string w = where + ".critical[" + std::to_string(k) + "]";
      m.critical_kinds[integer(field(critical[k], "vertex", w), w + ".vertex")] = text(field(critical[k], "kind", w), w + ".kind");
    }
  }
  return m;
}

TetMeshWithF read_tet_mesh(const std::string& path) {
  const auto elements = read_ascii_ply(path);
  const PlyElement& v = element(elements, "vertex", path);
  const int cx = column(v, "x", path), cy = column(v, "y", path), cz = column(v, "z", path), cf = column(v, "f", path);
  TetMeshWithF out;
  for (const auto& row : v.rows) {
    out.mesh.points.push_back({row[cx], row[cy], row[cz]});
    out.f.push_back(row[cf]);
  }
  const PlyElement& t = element(elements, "tetrahedron", path);
  if (t.properties.size() != 1 || t.properties[0] != "list:vertex_indices")
    fail(path, "element tetrahedron must have the one property vertex_indices");
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    out.mesh.tets.push_back(index_row<4>(t.rows[r], out.mesh.points.size(), path, r, "tetrahedron"));
  if (out.mesh.tets.empty()) fail(path, "no tetrahedra");
  // Tets oriented positively and the boundary faces outward, sorted: as gsm slices made them.
  mesh::finish_tet_mesh(out.mesh, path);
  return out;
}

SlicePly read_slice_ply(const std::string& path, std::size_t tet_vertices) {
  const auto elements = read_ascii_ply(path);
  const PlyElement& v = element(elements, "vertex", path);
  const int cx = column(v, "x", path), cy = column(v, "y", path), cz = column(v, "z", path);
  const int cb = column(v, "edge_below", path), ca = column(v, "edge_above", path);
  const bool has_uv = std::find(v.properties.begin(), v.properties.end(), "u") != v.properties.end();
  const int cu = has_uv ? column(v, "u", path) : -1, cv = has_uv ? column(v, "v", path) : -1;
  SlicePly out;
  for (std::size_t r = 0; r < v.rows.size(); ++r) {
    const auto& row = v.rows[r];
    out.points.push_back({row[cx], row[cy], row[cz]});
    if (has_uv) out.uv.push_back({row[cu], row[cv]});
    for (int c : {cb, ca})
      if (row[c] < 0 || row[c] >= static_cast<double>(tet_vertices) || row[c] != std::floor(row[c]))
        fail(path, "vertex " + std::to_string(r) + ": tet edge vertex " + std::to_string(row[c]) + " out of range");
    out.tet_edge.push_back({static_cast<int>(row[cb]), static_cast<int>(row[ca])});
  }
  const PlyElement& f = element(elements, "face", path);
  if (f.properties.size() != 1) fail(path, "element face must have the one property vertex_indices");
  for (std::size_t r = 0; r < f.rows.size(); ++r)
    out.triangles.push_back(index_row<3>(f.rows[r], out.points.size(), path, r, "face"));
  if (out.triangles.empty()) fail(path, "no faces");
  return out;
}

}  // namespace gsm::sweep
