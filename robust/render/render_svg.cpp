#include "robust/render/render_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reference/core/curve_eval.hpp"

namespace gsm {

namespace {

struct Frame {
  double min_x, max_y, scale, margin;
  double x(double v) const { return margin + (v - min_x) * scale; }
  double y(double v) const { return margin + (max_y - v) * scale; }
};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

const char* color(const TransitionPoint& p) {
  if (p.type == PointType::end) return "#d62728";
  if (p.type == PointType::junction) return "#9467bd";
  return p.role == Role::source ? "#2ca02c" : "#1f77b4";
}

}  // namespace

std::string render_svg(const BSplineCurve<double>& curve, const MedialResult& result, const RenderOptions& options) {
  const CurveEvaluator eval(curve);
  std::vector<Vec2> outline;
  for (std::size_t j = 0; j < eval.span_count(); ++j)
    for (int k = 0; k < 64; ++k) outline.push_back(eval.span_jet(j, k / 64.0).p);
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  auto grow = [&](double x, double y) {
    lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x), lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
  };
  for (const auto& p : curve.control_points) grow(p[0], p[1]);
  for (const auto& p : outline) grow(p[0], p[1]);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
  const double margin = 20, legend = 24 + 16.0 * std::count_if(result.points.begin(), result.points.end(), [](const auto& p) {
                                          return p.status == Status::degenerate;
                                        });
  const Frame f{lo[0], hi[1], (options.width_px - 2 * margin) / extent, margin};
  const double height = 2 * margin + (hi[1] - lo[1]) * f.scale + legend;
  std::ostringstream s;
  s.precision(8);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width_px << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << options.width_px << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Control polygon, closed.
  s << "<polygon fill=\"none\" stroke=\"#bbbbbb\" stroke-dasharray=\"4 3\" points=\"";
  for (const auto& p : curve.control_points) s << f.x(p[0]) << "," << f.y(p[1]) << " ";
  s << "\"/>\n";
  for (const auto& p : curve.control_points)
    s << "<circle cx=\"" << f.x(p[0]) << "\" cy=\"" << f.y(p[1]) << "\" r=\"2\" fill=\"#bbbbbb\"/>\n";
  // The curve, and a region's holes cut out of its shape.
  s << "<polygon fill=\"#f4f4f4\" stroke=\"black\" stroke-width=\"1.5\" points=\"";
  for (const auto& p : outline) s << f.x(p[0]) << "," << f.y(p[1]) << " ";
  s << "\"/>\n";
  for (const auto& hole : options.holes) {
    const CurveEvaluator h(hole);
    s << "<polygon fill=\"white\" stroke=\"black\" stroke-width=\"1.5\" points=\"";
    for (std::size_t j = 0; j < h.span_count(); ++j)
      for (int k = 0; k < 64; ++k) {
        const Vec2 p = h.span_jet(j, k / 64.0).p;
        s << f.x(p[0]) << "," << f.y(p[1]) << " ";
      }
    s << "\"/>\n<polygon fill=\"none\" stroke=\"#bbbbbb\" stroke-dasharray=\"4 3\" points=\"";
    for (const auto& p : hole.control_points) s << f.x(p[0]) << "," << f.y(p[1]) << " ";
    s << "\"/>\n";
  }
  // Medial edges.
  for (const auto& e : result.edges) {
    s << "<polyline fill=\"none\" stroke=\"#ff7f0e\" stroke-width=\"2\" points=\"";
    for (const auto& sample : e.samples) s << f.x(sample[0]) << "," << f.y(sample[1]) << " ";
    s << "\"><title>" << escape(e.from + " - " + e.to) << "</title></polyline>\n";
  }
  // Transition points: maximal circle, spokes to the feet, the point itself.
  for (const auto& p : result.points) {
    const char* c = color(p);
    if (p.approximate) {
      // Not a solution: the region of candidate centres (its enclosure box), never a maximal circle.
      if (p.enclosure) {
        const auto& box = p.enclosure->center;
        const double x0 = std::stod(box[0].lo), x1 = std::stod(box[0].hi), y0 = std::stod(box[1].lo),
                     y1 = std::stod(box[1].hi);
        s << "<rect x=\"" << f.x(x0) << "\" y=\"" << f.y(y1) << "\" width=\"" << (x1 - x0) * f.scale
          << "\" height=\"" << (y1 - y0) * f.scale << "\" fill=\"#ff00ff\" fill-opacity=\"0.12\" stroke=\"#ff00ff\" "
          << "stroke-dasharray=\"4 2\"/>\n";
      }
    } else if (options.circles) {
      s << "<circle cx=\"" << f.x(p.center[0]) << "\" cy=\"" << f.y(p.center[1]) << "\" r=\"" << p.radius * f.scale
        << "\" fill=\"none\" stroke=\"" << c << "\" stroke-opacity=\"0.45\"/>\n";
    }
    for (const auto& foot : p.feet) {
      s << "<line x1=\"" << f.x(p.center[0]) << "\" y1=\"" << f.y(p.center[1]) << "\" x2=\"" << f.x(foot.point[0])
        << "\" y2=\"" << f.y(foot.point[1]) << "\" stroke=\"" << c << "\" stroke-dasharray=\"2 2\"/>\n";
      s << "<circle cx=\"" << f.x(foot.point[0]) << "\" cy=\"" << f.y(foot.point[1]) << "\" r=\"3\" fill=\"" << c << "\"/>\n";
    }
    std::string title = p.id + " " + to_string(p.type);
    if (p.kind) title += std::string(" (") + to_string(*p.kind) + ")";
    if (p.role) title += std::string(" (") + to_string(*p.role) + ")";
    if (p.status == Status::degenerate) title += ": degenerate: " + p.reason;
    if (p.status == Status::degenerate)
      s << "<circle cx=\"" << f.x(p.center[0]) << "\" cy=\"" << f.y(p.center[1])
        << "\" r=\"10\" fill=\"none\" stroke=\"#ff00ff\" stroke-width=\"2.5\"/>\n";
    s << "<circle cx=\"" << f.x(p.center[0]) << "\" cy=\"" << f.y(p.center[1]) << "\" r=\"5\" fill=\"" << c
      << "\" stroke=\"black\" stroke-width=\"0.8\"><title>" << escape(title) << "</title></circle>\n";
    s << "<text x=\"" << f.x(p.center[0]) + 7 << "\" y=\"" << f.y(p.center[1]) - 7 << "\">" << escape(p.id) << "</text>\n";
  }
  // Legend, and the reasons of degenerate points.
  double y = height - legend + 16;
  s << "<g font-size=\"12\">";
  double x = margin;
  for (const auto& [label, c] : {std::pair{"end", "#d62728"}, {"junction", "#9467bd"}, {"source", "#2ca02c"},
                                  {"sink", "#1f77b4"}, {"degenerate", "#ff00ff"}}) {
    s << "<circle cx=\"" << x + 5 << "\" cy=\"" << y - 4 << "\" r=\"5\" fill=\"" << c << "\"/><text x=\"" << x + 14
      << "\" y=\"" << y << "\">" << label << "</text>";
    x += 110;
  }
  s << "</g>\n";
  for (const auto& p : result.points)
    if (p.status == Status::degenerate) {
      y += 16;
      s << "<text x=\"" << margin << "\" y=\"" << y << "\" fill=\"#aa00aa\">" << escape(p.id + ": " + p.reason) << "</text>\n";
    }
  s << "</svg>\n";
  return s.str();
}

}  // namespace gsm
