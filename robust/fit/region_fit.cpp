#include "robust/fit/region_fit.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "reference/core/output_file.hpp"

namespace gsm::fit {
namespace {

// Crossing number of a horizontal ray from p.
bool inside(const Vec2& p, const std::vector<Vec2>& loop) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 &a = loop[i], &b = loop[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
  }
  return in;
}

// The same cubic curve run backwards over the same [t_0, t_n]: the control points reversed, the knots mirrored and
// shifted by the three spans that puts P_{n-1} first (on uniform knots 0, 1, ..., n they stay what they were).
void run_clockwise(BSplineCurve<double>& curve) {
  const BSplineCurve<double> forward = curve;
  const long n = static_cast<long>(forward.span_count());
  std::reverse(curve.control_points.begin(), curve.control_points.end());
  for (long k = 0; k <= n; ++k) curve.knots[k] = forward.knots[0] + (forward.knot(n + 3) - forward.knot(n + 3 - k));
}

}  // namespace

std::string region_layout_problem(const std::vector<std::vector<Vec2>>& loops, const std::vector<std::string>& names) {
  if (const auto crossing = first_crossing(loops)) {
    const int e = (*crossing)[0].loop, f = (*crossing)[1].loop;
    if (e == f) return names[e] + " crosses itself";
    const auto [first, second] = std::minmax(e, f);
    return names[first] + " and " + names[second] + " cross";
  }
  for (std::size_t k = 1; k < loops.size(); ++k) {
    if (!inside(loops[k][0], loops[0])) return names[k] + " lies outside " + names[0];
    for (std::size_t j = 1; j < loops.size(); ++j)
      if (j != k && inside(loops[k][0], loops[j])) return names[k] + " lies inside " + names[j];
  }
  return "";
}

RegionFit fit_region(const std::vector<std::vector<Vec2>>& loops, const std::vector<std::string>& names,
                     const FitOptions& options) {
  RegionFit region;
  auto fit_loop = [&](std::size_t k, const FitOptions& loop_options) {
    try {
      return fit_periodic_cubic(loops[k], loop_options);
    } catch (const UnfittablePolyline& e) {
      if (k == 0) throw;  // the caller names the outer loop with the file or component
      throw UnfittablePolyline(names[k] + ": " + e.what());
    }
  };
  region.outer = fit_loop(0, options);
  FitOptions hole_options = options;
  hole_options.tolerance = region.outer.tolerance;
  for (std::size_t k = 1; k < loops.size(); ++k) {
    region.holes.push_back(fit_loop(k, hole_options));
    run_clockwise(region.holes.back().curve);
  }
  auto unconverged = [&](const FitResult& fit, std::size_t k) {
    return names[k] + ": no simple fit within tolerance " + std::to_string(fit.tolerance) + " up to " +
           std::to_string(fit.control_points) + " control points (max error " + std::to_string(fit.max_error) + ")";
  };
  if (!region.outer.converged) {
    region.problem = unconverged(region.outer, 0);
    return region;
  }
  for (std::size_t k = 0; k < region.holes.size(); ++k)
    if (!region.holes[k].converged) {
      region.problem = unconverged(region.holes[k], k + 1);
      return region;
    }
  if (region.holes.empty()) return region;
  const double spacing = region.outer.tolerance / 4;
  std::vector<std::vector<Vec2>> sampled{sample_curve_polygon(region.outer.curve, spacing)};
  std::vector<std::string> fitted_names{"the fitted curve of " + names[0]};
  for (std::size_t k = 0; k < region.holes.size(); ++k) {
    sampled.push_back(sample_curve_polygon(region.holes[k].curve, spacing));
    fitted_names.push_back("the fitted curve of " + names[k + 1]);
  }
  region.problem = region_layout_problem(sampled, fitted_names);
  return region;
}

std::string region_json_text(const RegionFit& region) {
  nlohmann::json j;
  j["schema"] = "gsm.region/1";
  j["outer"] = curve_json(region.outer);
  j["holes"] = nlohmann::json::array();
  for (const auto& hole : region.holes) j["holes"].push_back(curve_json(hole));
  // nlohmann writes doubles in the shortest form that reads back to the same value.
  return j.dump() + "\n";
}

void write_region_json(const std::string& path, const RegionFit& region) { write_file_atomically(path, region_json_text(region)); }

}  // namespace gsm::fit
