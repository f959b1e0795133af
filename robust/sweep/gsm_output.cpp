#include "robust/sweep/gsm_output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <thread>
#include <type_traits>

#include "reference/core/input_error.hpp"
#include "reference/core/output_file.hpp"
#include "robust/sweep/png_canvas.hpp"

namespace gsm::sweep {
namespace {

using Json = nlohmann::ordered_json;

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

// Text with numbers as an ostream at precision 17 writes them (append_number: gsm.ply, .obj and .ma hold some 250k
// numbers on rockerarm, and the ostream took most of their time).
class PreciseText {
 public:
  PreciseText& operator<<(double v) {
    append_number(text_, v);
    return *this;
  }
  template <class Int, class = std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, char>>>
  PreciseText& operator<<(Int v) {
    append_number(text_, v);
    return *this;
  }
  PreciseText& operator<<(char c) {
    text_ += c;
    return *this;
  }
  PreciseText& operator<<(std::string_view text) {
    text_ += text;
    return *this;
  }
  std::string str() && { return std::move(text_); }

 private:
  std::string text_;
};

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
                 {"unresolved", gsm.unresolved.size()},
                 {"near_circle_axes", gsm.near_circle_axes},
                 {"near_circle_points", gsm.near_circle_points},
                 {"near_circle_runs", gsm.near_circle_runs}};
  j["diagonal"] = gsm.diagonal;
  j["reconstruction_error"] = gsm.reconstruction_error;
  j["reconstruction_error_definition"] =
      "max over surface vertices (evenly strided sample) of the distance to the union of the balls (vertex, radius), "
      "/ bounding-box diagonal";
  j["reconstruction_samples"] = gsm.reconstruction_samples;
  j["feet"] = {{"carried", gsm.feet_carried}, {"stalled", gsm.feet_stalled}};
  j["mode"] = gsm.exact ? "exact" : "fast";
  j["leaf_measure"] = to_string(gsm.leaf_measure);
  // --exact: every point the exact path left undecided, with the command that shows why.
  j["degenerate_points"] = Json::array();
  for (const auto& s : gsm.slices)
    for (const auto& c : s.components)
      for (const auto& p : c.degenerate) {
        PreciseText at;
        at << p.center[0] << "," << p.center[1];
        j["degenerate_points"].push_back({{"slice", s.index},
                                          {"component", c.id},
                                          {"curve", c.curve},
                                          {"id", p.id},
                                          {"type", p.type},
                                          {"center", {p.center[0], p.center[1]}},
                                          {"reason", p.reason},
                                          {"explain", "gsm explain " + c.curve + " --at " + std::move(at).str()}});
      }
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
  j["refinements"] = Json::array();
  for (const auto& r : gsm.refinements)
    j["refinements"].push_back({{"round", r.round}, {"between_levels", {r.below, r.above}}, {"level", r.level}});
  j["gaps"] = Json::array();
  j["slices"] = Json::array();
  for (const auto& s : gsm.slices) {
    Json comps = Json::array();
    for (const auto& c : s.components) {
      Json e = {{"id", c.id}, {"status", c.status}, {"nodes", c.nodes}, {"edges", c.edges}, {"epsilon", c.epsilon}, {"mode", c.mode}};
      if (!c.note.empty()) e["note"] = c.note;
      if (!c.curve.empty()) e["curve"] = c.curve;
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
  PreciseText s;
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
  return std::move(s).str();
}

std::string gsm_obj(const GsmResult& gsm) {
  PreciseText s;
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
  return std::move(s).str();
}

std::string gsm_ma(const GsmResult& gsm) {
  PreciseText s;
  const auto edges = complex_edges(gsm);
  s << gsm.vertices.size() << ' ' << edges.size() << ' ' << gsm.faces.size() << '\n';
  for (const auto& v : gsm.vertices) s << "v " << v.point[0] << ' ' << v.point[1] << ' ' << v.point[2] << ' ' << v.radius << '\n';
  for (const auto& e : edges) s << "e " << e[0] << ' ' << e[1] << '\n';
  for (const auto& f : gsm.faces) s << "f " << f.vertices[0] << ' ' << f.vertices[1] << ' ' << f.vertices[2] << '\n';
  return std::move(s).str();
}

std::vector<PictureShape> gsm_picture(const GsmResult& gsm) {
  using P = std::array<double, 3>;
  const auto& S = gsm.surface;
  P lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& p : S.points)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  int thin = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] < hi[thin] - lo[thin]) thin = a;
  // View mostly along the thinnest axis, tilted so sheets seen edge-on still show.
  P view{0.25, 0.35, 0.25};
  view[thin] = 1;
  auto normalize = [](P v) {
    const double n = std::hypot(v[0], v[1], v[2]);
    return P{v[0] / n, v[1] / n, v[2] / n};
  };
  auto dot = [](const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const P& a, const P& b) {
    return P{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  view = normalize(view);
  P up{0, 0, 0};
  up[(thin + 2) % 3] = 1;
  const P right = normalize(cross(up, view));
  up = cross(view, right);
  const P centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const double half = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2, size = picture_size;
  auto screen = [&](const P& p) {
    const P d{p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    return std::array<double, 3>{size / 2 + size / 2.1 * dot(d, right) / half, size / 2 - size / 2.1 * dot(d, up) / half,
                                 dot(d, view)};
  };
  auto flat = [](const std::array<double, 3>& q) { return ScreenPoint{q[0], q[1]}; };
  std::vector<PictureShape> shapes;
  // At most 40000 surface triangles (strided): the surface is only a faint context.
  const std::size_t stride = std::max<std::size_t>(1, S.triangles.size() / 40000);
  for (std::size_t k = 0; k < S.triangles.size(); k += stride) {
    const auto& t = S.triangles[k];
    const auto A = screen(S.points[t[0]]), B = screen(S.points[t[1]]), C = screen(S.points[t[2]]);
    shapes.push_back({-(A[2] + B[2] + C[2]) / 3, PictureShape::surface, {flat(A), flat(B), flat(C)}, {}});
  }
  // At most max_picture_faces elements for the sheets: runs of consecutive faces of one sheet (neighbours in their
  // strip) become one path, shaded by their area-weighted mean and sorted by their mean depth. An SVG renderer's time
  // grows faster than the element count (rsvg-convert on armadillo's 352k faces: 53 s; on a ninth of them: 2 s).
  const std::size_t group = std::max<std::size_t>(1, (gsm.faces.size() + max_picture_faces - 1) / max_picture_faces);
  for (std::size_t first = 0; first < gsm.faces.size();) {
    const int sheet = gsm.faces[first].sheet;
    std::size_t end = first + 1;
    while (end < gsm.faces.size() && end - first < group && gsm.faces[end].sheet == sheet) ++end;
    double lit = 0, area = 0, depth = 0;
    PictureShape shape{0, PictureShape::sheet, {}, {}};
    for (std::size_t k = first; k < end; ++k) {
      const auto& f = gsm.faces[k];
      const P &a = gsm.vertices[f.vertices[0]].point, &b = gsm.vertices[f.vertices[1]].point, &c = gsm.vertices[f.vertices[2]].point;
      const P n = cross(P{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, P{c[0] - a[0], c[1] - a[1], c[2] - a[2]});
      const double len = std::hypot(n[0], n[1], n[2]);
      lit += std::fabs(dot(n, view)), area += len;
      const auto A = screen(a);
      auto B = screen(b), C = screen(c);
      depth += -(A[2] + B[2] + C[2]) / 3;
      // One winding for every triangle of a path: under the nonzero rule overlapping opposite ones would cancel.
      if (end - first > 1 && (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]) < 0) std::swap(B, C);
      shape.points.insert(shape.points.end(), {flat(A), flat(B), flat(C)});
    }
    const double shade = 0.45 + 0.55 * (area > 0 ? lit / area : 0);
    const auto col = sheet_colour(sheet);
    shape.rgb = {static_cast<int>(col[0] * shade), static_cast<int>(col[1] * shade), static_cast<int>(col[2] * shade)};
    shape.depth = depth / static_cast<double>(end - first);
    shapes.push_back(std::move(shape));
    first = end;
  }
  for (const auto& curve : gsm.curves)
    for (const auto& e : curve.segments) {
      const auto A = screen(gsm.vertices[e[0]].point), B = screen(gsm.vertices[e[1]].point);
      shapes.push_back({-(A[2] + B[2]) / 2, PictureShape::curve, {flat(A), flat(B)}, {}});
    }
  std::stable_sort(shapes.begin(), shapes.end(), [](const PictureShape& x, const PictureShape& y) { return x.depth < y.depth; });
  return shapes;
}

std::string picture_svg(const std::vector<PictureShape>& shapes) {
  const std::string size = std::to_string(picture_size);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + size + "\" height=\"" + size +
                    "\" viewBox=\"0 0 " + size + ' ' + size + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Coordinates to a tenth of a pixel, as printf's %.1f writes them, by to_chars: printf took most of the text's time.
  auto put = [&](double v) {
    char text[32];
    svg.append(text, std::to_chars(text, text + sizeof text, v, std::chars_format::fixed, 1).ptr);
  };
  auto point = [&](const ScreenPoint& p) {
    put(p[0]);
    svg += ',';
    put(p[1]);
  };
  auto triangle = [&](const ScreenPoint* p) {
    point(p[0]);
    svg += ' ';
    point(p[1]);
    svg += ' ';
    point(p[2]);
  };
  for (const auto& shape : shapes) {
    const auto& q = shape.points;
    if (shape.kind == PictureShape::surface) {
      svg += "<polygon points=\"";
      triangle(q.data());
      svg += "\" fill=\"#7a7a7a\" fill-opacity=\"0.035\"/>\n";
    } else if (shape.kind == PictureShape::curve) {
      svg += "<line x1=\"";
      put(q[0][0]);
      svg += "\" y1=\"";
      put(q[0][1]);
      svg += "\" x2=\"";
      put(q[1][0]);
      svg += "\" y2=\"";
      put(q[1][1]);
      svg += "\" stroke=\"#202020\" stroke-width=\"3\"/>\n";
    } else {
      if (q.size() == 3) {
        svg += "<polygon points=\"";
        triangle(q.data());
      } else {
        svg += "<path d=\"";
        for (std::size_t k = 0; k < q.size(); k += 3) {
          svg += k == 0 ? "M" : " M";
          point(q[k]);
          svg += 'L';
          point(q[k + 1]);
          svg += 'L';
          point(q[k + 2]);
          svg += 'Z';
        }
      }
      const std::string rgb = "rgb(" + std::to_string(shape.rgb[0]) + ',' + std::to_string(shape.rgb[1]) + ',' +
                              std::to_string(shape.rgb[2]) + ')';
      svg += "\" fill=\"" + rgb + "\" stroke=\"" + rgb + "\" stroke-width=\"0.3\"/>\n";
    }
  }
  svg += "</svg>\n";
  return svg;
}

std::string picture_png(const std::vector<PictureShape>& shapes) {
  PngCanvas canvas(picture_size);
  auto draw = [&](PixelRows rows) {
    for (const auto& shape : shapes) {
      if (shape.kind == PictureShape::surface) canvas.fill(shape.points, {0x7a, 0x7a, 0x7a}, 0.035, 0, rows);
      else if (shape.kind == PictureShape::curve) canvas.line(shape.points[0], shape.points[1], 3, {0x20, 0x20, 0x20}, rows);
      else canvas.fill(shape.points, shape.rgb, 1, 0.15, rows);  // the SVG's stroke 0.3 wide in the fill's colour
    }
  };
  // The top and bottom halves on two threads: the picture is drawn after the sweep, on the run's critical path.
  std::thread top(draw, PixelRows{0, picture_size / 2});
  draw(PixelRows{picture_size / 2, picture_size});
  top.join();
  return canvas.png();
}

void write_gsm(const std::string& directory, const GsmResult& gsm) {
  namespace fs = std::filesystem;
  write_file_atomically((fs::path(directory) / "gsm.ply").string(), gsm_ply(gsm));
  write_file_atomically((fs::path(directory) / "gsm.obj").string(), gsm_obj(gsm));
  write_file_atomically((fs::path(directory) / "gsm.ma").string(), gsm_ma(gsm));
  write_file_atomically((fs::path(directory) / "gsm.json").string(), gsm_json(gsm));
}

}  // namespace gsm::sweep
