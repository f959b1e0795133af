#include "robust/sweep/gsm_output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "reference/input_error.hpp"

namespace gsm::sweep {
namespace {

using Json = nlohmann::ordered_json;

void write_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError(path + ": cannot write output file");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot write output file");
  }
}

// Every edge of the complex once: the faces' edges and the curve segments.
std::vector<std::array<int, 2>> complex_edges(const GsmResult& gsm) {
  std::set<std::array<int, 2>> edges;
  auto add = [&](int a, int b) { edges.insert({std::min(a, b), std::max(a, b)}); };
  for (const auto& f : gsm.faces)
    for (int k = 0; k < 3; ++k) add(f.vertices[k], f.vertices[(k + 1) % 3]);
  for (const auto& c : gsm.curves)
    for (const auto& s : c.segments) add(s[0], s[1]);
  return {edges.begin(), edges.end()};
}

std::ostringstream precise() {
  std::ostringstream s;
  s << std::setprecision(17);
  return s;
}

}  // namespace

std::array<int, 3> sheet_colour(int sheet) {
  const double h = std::fmod(sheet * 0.618033988749895, 1.0) * 6, s = 0.65, v = 0.95;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  return {static_cast<int>(255 * rgb[i % 6][0]), static_cast<int>(255 * rgb[i % 6][1]), static_cast<int>(255 * rgb[i % 6][2])};
}

std::string gsm_json(const GsmResult& gsm) {
  Json j;
  j["schema"] = "gsm.gsm/1";
  j["input"] = gsm.input;
  j["slices_dir"] = gsm.slices_dir;
  j["counts"] = {{"vertices", gsm.vertices.size()},
                 {"faces", gsm.faces.size()},
                 {"sheets", gsm.sheets.size()},
                 {"curves", gsm.curves.size()},
                 {"euler_characteristic", euler_characteristic(gsm)},
                 {"transitions", gsm.transitions.size()},
                 {"unresolved", gsm.unresolved.size()}};
  j["diagonal"] = gsm.diagonal;
  j["reconstruction_error"] = gsm.reconstruction_error;
  j["reconstruction_error_definition"] =
      "max over surface vertices (evenly strided sample) of the distance to the union of the balls (vertex, radius), "
      "/ bounding-box diagonal";
  j["reconstruction_samples"] = gsm.reconstruction_samples;
  j["feet"] = {{"carried", gsm.feet_carried}, {"stalled", gsm.feet_stalled}};
  auto level = [&](int slice) { return gsm.slices[slice].value; };
  j["sheets"] = Json::array();
  for (const auto& s : gsm.sheets)
    j["sheets"].push_back({{"id", s.id},
                           {"slices", {s.first_slice, s.last_slice}},
                           {"levels", {level(s.first_slice), level(s.last_slice)}},
                           {"area", s.area},
                           {"faces", s.faces},
                           {"neighbours", s.neighbours},
                           {"curves", s.curves}});
  j["curves"] = Json::array();
  for (const auto& c : gsm.curves) {
    Json segments = Json::array();
    for (const auto& s : c.segments) segments.push_back({s[0], s[1]});
    j["curves"].push_back({{"id", c.id},
                           {"slices", {c.first_slice, c.last_slice}},
                           {"levels", {level(c.first_slice), level(c.last_slice)}},
                           {"length", c.length},
                           {"segments", segments}});
  }
  j["transitions"] = Json::array();
  for (const auto& t : gsm.transitions) {
    Json e = {{"kind", t.kind},
              {"between", {t.slice, t.slice + 1}},
              {"levels", {level(t.slice), level(t.slice + 1)}},
              {"below", t.below},
              {"above", t.above}};
    if (!t.detail.empty()) e["detail"] = t.detail;
    j["transitions"].push_back(e);
  }
  j["unresolved"] = Json::array();
  for (const auto& u : gsm.unresolved)
    j["unresolved"].push_back({{"between", {u.slice, u.slice + 1}},
                               {"below", u.below},
                               {"above", u.above},
                               {"edges_below", u.edges_below},
                               {"edges_above", u.edges_above}});
  j["gaps"] = Json::array();
  j["slices"] = Json::array();
  for (const auto& s : gsm.slices) {
    Json comps = Json::array();
    for (const auto& c : s.components) {
      Json e = {{"id", c.id}, {"status", c.status}, {"nodes", c.nodes}, {"edges", c.edges}, {"epsilon", c.epsilon}};
      if (!c.note.empty()) e["note"] = c.note;
      comps.push_back(e);
      if (c.status != "sheet" && c.status != "curve") {
        Json g = {{"slice", s.index}, {"component", c.id}, {"status", c.status}};
        if (!c.note.empty()) g["note"] = c.note;
        j["gaps"].push_back(g);
      }
    }
    j["slices"].push_back({{"index", s.index}, {"value", s.value}, {"components", comps}});
  }
  j["timings"] = Json::object();
  for (const auto& [stage, seconds] : gsm.timings) j["timings"][stage] = seconds;
  return j.dump(1) + "\n";
}

std::string gsm_ply(const GsmResult& gsm) {
  auto s = precise();
  std::vector<std::array<int, 2>> segments;
  for (const auto& c : gsm.curves) segments.insert(segments.end(), c.segments.begin(), c.segments.end());
  s << "ply\nformat ascii 1.0\ncomment gsm GSM: the welded complex of sheets (faces) and curve elements (edges)\n"
    << "comment radius: distance to the surface; u: f (the slice's level); v: parameter along the mid-structure edge\n"
    << "element vertex " << gsm.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nproperty double radius\nproperty double u\n"
       "property double v\nelement face "
    << gsm.faces.size()
    << "\nproperty list uchar int vertex_indices\nproperty int sheet\nproperty uchar red\nproperty uchar green\n"
       "property uchar blue\nelement edge "
    << segments.size() << "\nproperty int vertex1\nproperty int vertex2\nproperty int curve\nend_header\n";
  for (const auto& v : gsm.vertices)
    s << v.point[0] << ' ' << v.point[1] << ' ' << v.point[2] << ' ' << v.radius << ' ' << v.u << ' ' << v.v << '\n';
  for (const auto& f : gsm.faces) {
    const auto c = sheet_colour(f.sheet);
    s << "3 " << f.vertices[0] << ' ' << f.vertices[1] << ' ' << f.vertices[2] << ' ' << f.sheet << ' ' << c[0] << ' ' << c[1]
      << ' ' << c[2] << '\n';
  }
  for (const auto& c : gsm.curves)
    for (const auto& e : c.segments) s << e[0] << ' ' << e[1] << ' ' << c.id << '\n';
  return s.str();
}

std::string gsm_obj(const GsmResult& gsm) {
  auto s = precise();
  s << "# gsm GSM: one group per sheet, curve elements as lines\n";
  for (const auto& v : gsm.vertices) s << "v " << v.point[0] << ' ' << v.point[1] << ' ' << v.point[2] << '\n';
  std::vector<std::vector<std::size_t>> by_sheet(gsm.sheets.size());
  for (std::size_t k = 0; k < gsm.faces.size(); ++k) by_sheet[gsm.faces[k].sheet].push_back(k);
  for (std::size_t sheet = 0; sheet < by_sheet.size(); ++sheet) {
    s << "g sheet_" << sheet << '\n';
    for (std::size_t k : by_sheet[sheet]) {
      const auto& f = gsm.faces[k].vertices;
      s << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
    }
  }
  for (const auto& c : gsm.curves) {
    s << "g curve_" << c.id << '\n';
    for (const auto& e : c.segments) s << "l " << e[0] + 1 << ' ' << e[1] + 1 << '\n';
  }
  return s.str();
}

std::string gsm_ma(const GsmResult& gsm) {
  auto s = precise();
  const auto edges = complex_edges(gsm);
  s << gsm.vertices.size() << ' ' << edges.size() << ' ' << gsm.faces.size() << '\n';
  for (const auto& v : gsm.vertices) s << "v " << v.point[0] << ' ' << v.point[1] << ' ' << v.point[2] << ' ' << v.radius << '\n';
  for (const auto& e : edges) s << "e " << e[0] << ' ' << e[1] << '\n';
  for (const auto& f : gsm.faces) s << "f " << f.vertices[0] << ' ' << f.vertices[1] << ' ' << f.vertices[2] << '\n';
  return s.str();
}

void write_gsm(const std::string& directory, const GsmResult& gsm) {
  namespace fs = std::filesystem;
  write_atomically((fs::path(directory) / "gsm.ply").string(), gsm_ply(gsm));
  write_atomically((fs::path(directory) / "gsm.obj").string(), gsm_obj(gsm));
  write_atomically((fs::path(directory) / "gsm.ma").string(), gsm_ma(gsm));
  write_atomically((fs::path(directory) / "gsm.json").string(), gsm_json(gsm));
}

}  // namespace gsm::sweep
