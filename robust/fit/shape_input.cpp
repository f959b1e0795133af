#include "robust/fit/shape_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"

namespace gsm {

namespace {

// Value of attribute `name` inside the tag text, or "" when absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto start = at + key.size(), end = tag.find('"', start);
  return end == std::string::npos ? "" : tag.substr(start, end - start);
}

std::vector<std::string> tags(const std::string& xml, const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t at = xml.find("<" + name + " "); at != std::string::npos; at = xml.find("<" + name + " ", at + 1))
    out.push_back(xml.substr(at, xml.find('>', at) - at));
  return out;
}

// A JSON array of at least 3 finite [x, y] pairs; `field` names it in messages ("FILE: holes[2]").
std::vector<Vec2> read_points(const nlohmann::json& points, const std::string& field) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2) throw InputError(at + ": not a pair [x, y]");
    if (!p[0].is_number() || !p[1].is_number()) throw InputError(at + ": not numeric");
    const Vec2 q{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(q[0]) || !std::isfinite(q[1])) throw InputError(at + ": not finite");
    out.push_back(q);
  }
  if (out.size() < 3) throw InputError(field + ": fewer than 3 points");
  return out;
}

}  // namespace

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q[0] * r[1] - q[1] * r[0];
  }
  return a / 2;
}

Shape read_ctx_shape(const std::string& path) {
  const std::string xml = read_text_file(path);
  const auto silhouettes = tags(xml, "silhouette");
  if (silhouettes.empty()) throw InputError(path + ": no <silhouette> element (not an MPEG-7 .ctx contour file)");
  std::set<std::string> outer;
  std::istringstream list(attribute(silhouettes[0], "outer-contour-list"));
  for (std::string id; list >> id;) outer.insert(id);
  struct Contour {
    std::string id, parent;
    std::vector<Vec2> polygon;
    double area;
  };
  // The contour tags and their <path> tags alternate; pair each path with the contour before it.
  std::vector<Contour> contours;
  std::size_t at = 0;
  while ((at = xml.find("<contour ", at)) != std::string::npos) {
    const std::string contour_tag = xml.substr(at, xml.find('>', at) - at);
    const std::string id = attribute(contour_tag, "id");
    const auto path_at = xml.find("<path ", at);
    if (path_at == std::string::npos) throw InputError(path + ": contour " + id + " has no <path>");
    const std::string path_tag = xml.substr(path_at, xml.find('>', path_at) - path_at);
    std::istringstream codes(attribute(path_tag, "chain"));
    long x = 0, y = 0;
    if (!(codes >> x >> y)) throw InputError(path + ": contour " + id + ": chain has no start pixel");
    static const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    std::vector<Vec2> polygon{{double(x), -double(y)}};
    for (int c; codes >> c;) {
      if (c < 0 || c > 7) throw InputError(path + ": contour " + id + ": chain code " + std::to_string(c) + " is not 0..7");
      x += dx[c];
      y += dy[c];
      polygon.push_back({double(x), -double(y)});  // image rows grow downwards; flip so the shape stands upright
    }
    if (!codes.eof()) throw InputError(path + ": contour " + id + ": chain has a non-numeric code");
    if (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
    const double area = std::abs(polygon_area(polygon));
    contours.push_back({id, attribute(contour_tag, "parent"), std::move(polygon), area});
    at = path_at;
  }
  if (contours.empty()) throw InputError(path + ": no <contour> with a <path chain=...>");
  const Contour* best = nullptr;
  int outer_count = 0;
  for (const auto& contour : contours) {
    if (!outer.empty() ? !outer.count(contour.id) : !contour.parent.empty()) continue;  // a hole
    ++outer_count;
    if (!best || contour.area > best->area) best = &contour;
  }
  if (!best) throw InputError(path + ": no outer contour (every contour has a parent)");
  Shape shape;
  shape.polygon = best->polygon;
  shape.note = "outer contour " + best->id;
  if (outer_count > 1) shape.note += " (the largest of " + std::to_string(outer_count) + " outer contours)";
  if (shape.polygon.size() < 3) throw InputError(path + ": the outer contour has fewer than 3 pixels");
  std::set<std::string> hole_ids;
  for (const auto& contour : contours)
    if (contour.parent == best->id) {
      hole_ids.insert(contour.id);
      shape.holes.push_back({contour.polygon, "contour " + contour.id, contour.area});
    }
  for (const auto& contour : contours) shape.islands += hole_ids.count(contour.parent) ? 1 : 0;
  return shape;
}

Shape read_polygon_json(const std::string& path) {
  const std::string text = read_text_file(path);
  check_json_depth(text, path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("schema")) throw InputError(path + ": schema: missing (expected \"gsm.polygon/1\")");
  if (j["schema"] != "gsm.polygon/1") throw InputError(path + ": schema: expected \"gsm.polygon/1\", found " + j["schema"].dump());
  if (!j.contains("points") || !j["points"].is_array()) throw InputError(path + ": points: missing or not an array");
  Shape shape;
  shape.polygon = read_points(j["points"], path + ": points");
  if (!j.contains("holes")) return shape;
  if (!j["holes"].is_array()) throw InputError(path + ": holes: not an array");
  for (std::size_t k = 0; k < j["holes"].size(); ++k) {
    const std::string field = "holes[" + std::to_string(k) + "]";
    if (!j["holes"][k].is_array()) throw InputError(path + ": " + field + ": not an array of points");
    auto polygon = read_points(j["holes"][k], path + ": " + field);
    const double area = std::abs(polygon_area(polygon));
    shape.holes.push_back({std::move(polygon), field, area});
  }
  return shape;
}

std::vector<Vec2> smooth_closed_polygon(const std::vector<Vec2>& p, double sigma) {
  if (sigma <= 0 || p.size() < 3) return p;
  const long n = static_cast<long>(p.size()), w = std::min<long>(static_cast<long>(std::ceil(3 * sigma)), (n - 1) / 2);
  std::vector<double> g(static_cast<std::size_t>(2 * w + 1));
  double total = 0;
  for (long k = -w; k <= w; ++k) total += g[static_cast<std::size_t>(k + w)] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<Vec2> out(p.size(), {0, 0});
  for (long i = 0; i < n; ++i)
    for (long k = -w; k <= w; ++k) {
      const auto& q = p[static_cast<std::size_t>(((i + k) % n + n) % n)];
      const double weight = g[static_cast<std::size_t>(k + w)] / total;
      out[static_cast<std::size_t>(i)][0] += weight * q[0];
      out[static_cast<std::size_t>(i)][1] += weight * q[1];
    }
  return out;
}

double max_vertex_deviation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (b.empty()) return a.empty() ? 0 : INFINITY;
  // Nearest vertex of b by a uniform grid of about one vertex per cell, searched in rings of growing Chebyshev
  // distance: after ring r every unvisited vertex is at least r cells away (linear instead of |a| |b|).
  double lo[2] = {b[0][0], b[0][1]}, hi[2] = {b[0][0], b[0][1]};
  for (const auto& q : b)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double cell = extent > 0 ? extent / std::sqrt(static_cast<double>(b.size())) : 1.0;
  const long nx = static_cast<long>((hi[0] - lo[0]) / cell) + 1, ny = static_cast<long>((hi[1] - lo[1]) / cell) + 1;
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(nx * ny));
  auto index = [&](double v, int k) { return static_cast<long>(std::floor((v - lo[k]) / cell)); };
  for (std::size_t i = 0; i < b.size(); ++i)
    grid[static_cast<std::size_t>(std::min(index(b[i][1], 1), ny - 1) * nx + std::min(index(b[i][0], 0), nx - 1))]
        .push_back(i);
  double worst = 0;
  for (const auto& p : a) {
    const long cx = index(p[0], 0), cy = index(p[1], 1);
    const long far = std::max({std::labs(cx), std::labs(cy), std::labs(cx - nx), std::labs(cy - ny)}) + 1;
    double best = INFINITY;
    for (long r = 0; r <= far && !(best <= (r - 1) * cell); ++r)
      for (long y = cy - r; y <= cy + r; ++y) {
        if (y < 0 || y >= ny) continue;
        const long step = (y == cy - r || y == cy + r) ? 1 : 2 * r;  // the ring only
        for (long x = cx - r; x <= cx + r; x += std::max(1L, step)) {
          if (x < 0 || x >= nx) continue;
          for (std::size_t i : grid[static_cast<std::size_t>(y * nx + x)])
            best = std::min(best, std::hypot(p[0] - b[i][0], p[1] - b[i][1]));
        }
      }
    worst = std::max(worst, best);
  }
  return worst;
}

Shape read_shape(const std::string& path) {
  const bool ctx = path.size() > 4 && path.compare(path.size() - 4, 4, ".ctx") == 0;
  return ctx ? read_ctx_shape(path) : read_polygon_json(path);
}

}  // namespace gsm
