// gsm explain CURVE.json --at X,Y [--radius R]: what the exact solver found near a point — candidates (final
// transition-point candidates, search boxes, Krawczyk attempts) whose center enclosure comes within R of (X, Y),
// and why each was kept (certified), rejected (which exclusion test) or declared degenerate.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/explain_log.hpp"
#include "reference/core/input_error.hpp"
#include "robust/cli/command.hpp"

namespace {

struct ExplainArgs {
  std::string curve, at;
  double radius = 0;
  std::vector<std::string> limits;
};

// "X,Y" with two finite numbers; anything else is an InputError naming the value.
gsm::Vec2 parse_point(const std::string& text) {
  const auto comma = text.find(',');
  auto number = [&](const std::string& part, double& out) {
    if (part.empty()) return false;
    char* end = nullptr;
    out = std::strtod(part.c_str(), &end);
    return end == part.c_str() + part.size() && std::isfinite(out);
  };
  gsm::Vec2 p{};
  if (comma == std::string::npos || !number(text.substr(0, comma), p[0]) || !number(text.substr(comma + 1), p[1]))
    throw gsm::InputError("--at: '" + text + "' is not a point X,Y (two finite numbers separated by a comma)");
  return p;
}

gsm::cli::Action setup_explain(CLI::App& sub) {
  auto args = std::make_shared<ExplainArgs>();
  sub.add_option("curve", args->curve, "closed B-spline in gsm.curve/1, or a region with holes in gsm.region/1")->required();
  sub.add_option("--at", args->at, "the point X,Y to explain (coordinates of the curve)")->required();
  sub.add_option("--radius", args->radius, "report candidates whose center comes within this distance (default: 2% of the diagonal)")
      ->check(gsm::cli::finite_non_negative);
  gsm::cli::add_limit_option(sub, args->limits);
  return [args]() {
    const gsm::Vec2 at = parse_point(args->at);
    const gsm::LoadedRegion region = gsm::load_region_file(args->curve);
    const gsm::LoadedCurve& curve = region.outer();
    gsm::ExplainLog log;
    log.at = at;
    log.radius = args->radius > 0 ? args->radius : 0.02 * curve.diagonal;
    gsm::ExactOptions options;
    options.explain = &log;
    options.limits = gsm::cli::exact_limits(args->limits);
    const gsm::MedialResult result = gsm::solve_exact(region, options);
    std::printf("explain %s at (%.9g, %.9g), radius %.6g%s\n", args->curve.c_str(), at[0], at[1], log.radius,
                curve.reversed ? " (clockwise input reversed; feet u in the input's parameters)" : "");
    std::printf("transition points near it:\n");
    int near = 0;
    for (const auto& p : result.points)
      if (std::hypot(p.center[0] - at[0], p.center[1] - at[1]) <= log.radius) {
        ++near;
        std::printf("  %s %s %s center (%.9g, %.9g) r %.9g%s%s\n", p.id.c_str(), gsm::to_string(p.type),
                    gsm::to_string(p.status), p.center[0], p.center[1], p.radius, p.reason.empty() ? "" : ": ",
                    p.reason.c_str());
      }
    if (near == 0) std::printf("  (none)\n");
    std::printf("candidates (search feet in the span parameter w, final feet in u):\n%s",
                log.records.empty() ? "  (none)\n" : gsm::format_explain(log).c_str());
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(explain, "What the exact solver found near a point, and why (candidate log)", setup_explain);
