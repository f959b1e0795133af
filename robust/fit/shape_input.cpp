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

double shoelace(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q[0] * r[1] - q[1] * r[0];
  }
  return a / 2;
}

}  // namespace

Shape read_ctx_outer_contour(const std::string& path) {
  const std::string xml = read_text_file(path);
  const auto silhouettes = tags(xml, "silhouette");
  if (silhouettes.empty()) throw InputError(path + ": no <silhouette> element (not an MPEG-7 .ctx contour file)");
  std::set<std::string> outer;
  std::istringstream list(attribute(silhouettes[0], "outer-contour-list"));
  for (std::string id; list >> id;) outer.insert(id);
  // The contour tags and their <path> tags alternate; pair each path with the contour before it.
  std::vector<std::pair<std::string, std::string>> contours;  // id, chain
  std::size_t at = 0;
  while ((at = xml.find("<contour ", at)) != std::string::npos) {
    const std::string contour_tag = xml.substr(at, xml.find('>', at) - at);
    const auto path_at = xml.find("<path ", at);
    if (path_at == std::string::npos) throw InputError(path + ": contour " + attribute(contour_tag, "id") + " has no <path>");
    const std::string path_tag = xml.substr(path_at, xml.find('>', path_at) - path_at);
    contours.emplace_back(attribute(contour_tag, "id"), attribute(path_tag, "chain"));
    at = path_at;
  }
  if (contours.empty()) throw InputError(path + ": no <contour> with a <path chain=...>");
  Shape best;
  double best_area = -1;
  int outer_count = 0;
  for (const auto& [id, chain] : contours) {
    if (!outer.empty() && !outer.count(id)) continue;  // a hole
    ++outer_count;
    std::istringstream codes(chain);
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
    const double area = std::abs(shoelace(polygon));
    if (area > best_area) {
      best_area = area;
      best.polygon = std::move(polygon);
      best.note = "outer contour " + id;
    }
  }
  if (outer_count > 1) best.note += " (the largest of " + std::to_string(outer_count) + " outer contours)";
  if (best.polygon.size() < 3) throw InputError(path + ": the outer contour has fewer than 3 pixels");
  return best;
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
  for (std::size_t i = 0; i < j["points"].size(); ++i) {
    const auto& p = j["points"][i];
    const std::string field = path + ": points[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2) throw InputError(field + ": not a pair [x, y]");
    if (!p[0].is_number() || !p[1].is_number()) throw InputError(field + ": not numeric");
    const Vec2 q{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(q[0]) || !std::isfinite(q[1])) throw InputError(field + ": not finite");
    shape.polygon.push_back(q);
  }
  if (shape.polygon.size() < 3) throw InputError(path + ": points: fewer than 3");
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
  return ctx ? read_ctx_outer_contour(path) : read_polygon_json(path);
}

}  // namespace gsm
