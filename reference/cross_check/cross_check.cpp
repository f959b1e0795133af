#include "reference/cross_check/cross_check.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

namespace gsm {

namespace {

// Exact refinement stops here: enclosures printed with up to 1000 digits are ~3300 bits wide at the finest.
constexpr int max_refinement_bits = 4096;

enum class Containment { inside, outside, unknown };

struct RationalInterval {
  Rational lo, hi;
};

std::optional<RationalInterval> exact_interval(const DecimalInterval& d) {
  Rational lo, hi;
  if (!parse_rational(d.lo, false, lo) || !parse_rational(d.hi, false, hi)) return std::nullopt;  // "inf"
  return RationalInterval{lo, hi};
}

// Maps algebraic feet (span, s) to the input's parameter, exactly: the unit span's knots, the unit frame's knot
// map, and the reversal of a clockwise input.
struct ParameterMap {
  const LoadedCurve& curve;
  std::vector<RationalSpan> unit_spans;
  Rational period;

  RationalInterval input_u(const AlgebraicFoot& f) const {
    const RationalSpan& span = unit_spans[static_cast<std::size_t>(f.span)];
    auto map = [&](const Rational& s) {
      const Rational unit_u = span.t0 + s * (span.t1 - span.t0);
      return curve.input_parameter(curve.frame.t0 + curve.frame.step * unit_u);
    };
    const Rational a = map(f.s.lo), b = map(f.s.hi);
    return a <= b ? RationalInterval{a, b} : RationalInterval{b, a};
  }
};

Containment foot_in(const RationalInterval& root, const RationalInterval& enclosure, const Rational& period) {
  bool all_outside = true;
  for (int k = -1; k <= 1; ++k) {
    const Rational shift = period * k;
    const Rational lo = root.lo + shift, hi = root.hi + shift;
    if (enclosure.lo <= lo && hi <= enclosure.hi) return Containment::inside;
    if (!(hi < enclosure.lo || lo > enclosure.hi)) all_outside = false;
  }
  return all_outside ? Containment::outside : Containment::unknown;
}

// Is the solution's exact root inside the point's foot enclosures (for some matching of the feet)? Refines the
// root until the answer is certain.
Containment solution_in(AlgebraicSolution& solution, const TransitionPoint& point, const ParameterMap& map) {
  if (!point.enclosure || point.enclosure->feet.size() != solution.feet.size()) return Containment::outside;
  std::vector<RationalInterval> enclosures;
  for (const auto& f : point.enclosure->feet) {
    const auto e = exact_interval(f.u);
    if (!e) return Containment::unknown;
    enclosures.push_back(*e);
  }
  const std::size_t k = solution.feet.size();
  for (int bits = 80;; bits *= 2) {
    bool some_unknown = false;
    for (std::size_t rotation = 0; rotation < k; ++rotation) {
      bool all_inside = true, any_outside = false;
      for (std::size_t i = 0; i < k; ++i) {
        const Containment c = foot_in(map.input_u(solution.feet[i]), enclosures[(i + rotation) % k], map.period);
        all_inside = all_inside && c == Containment::inside;
        any_outside = any_outside || c == Containment::outside;
      }
      if (all_inside) return Containment::inside;
      if (!any_outside) some_unknown = true;
    }
    if (!some_unknown) return Containment::outside;
    if (bits > max_refinement_bits) return Containment::unknown;
    solution.refine(solution.feet, bits);
  }
}

const char* type_name(PointType t) { return t == PointType::end ? "end" : "distance_critical"; }

std::vector<double> feet_u(const AlgebraicSolution& s, const ParameterMap& map) {
  std::vector<double> u;
  for (const auto& f : s.feet) {
    const RationalInterval i = map.input_u(f);
    u.push_back(to_double((i.lo + i.hi) / 2));
  }
  return u;
}
std::vector<double> feet_u(const TransitionPoint& p) {
  std::vector<double> u;
  for (const auto& f : p.feet) u.push_back(f.u);
  return u;
}

// One type's comparison; returns false on any contradiction.
bool compare_type(PointType type, const MedialResult& subdivision, std::vector<AlgebraicSolution>& solutions,
                  const std::vector<std::string>& undecided_parts, const ParameterMap& map, int& compared,
                  CrossCheckReport& report) {
  bool agree = true;
  const std::string name = type_name(type);
  std::vector<bool> matched(solutions.size(), false);
  for (const TransitionPoint& p : subdivision.points) {
    if (p.type != type || p.status != Status::certified) continue;
    ++compared;
    std::vector<std::size_t> inside;
    bool unknown = false;
    for (std::size_t i = 0; i < solutions.size(); ++i) {
      const Containment c = solution_in(solutions[i], p, map);
      if (c == Containment::inside) inside.push_back(i);
      unknown = unknown || c == Containment::unknown;
    }
    for (std::size_t i : inside) matched[i] = true;
    if (inside.empty() && unknown) {
      report.undecided.push_back({name, "certified point whose enclosure could not be compared exactly", p.id, feet_u(p)});
    } else if (inside.empty()) {
      agree = false;
      report.differences.push_back({name, "certified point without an exact solution of the equations in its enclosure",
                                    p.id, feet_u(p)});
    } else if (inside.size() > 1) {
      agree = false;
      report.differences.push_back({name, std::to_string(inside.size()) +
                                              " exact solutions in one certified enclosure (uniqueness contradicted)",
                                    p.id, feet_u(p)});
    } else if (const AlgebraicSolution& s = solutions[inside[0]]; s.verdict == AlgebraicVerdict::rejected) {
      agree = false;
      report.differences.push_back({name, "certified point that the algebraic solver rejects: " + s.reason, p.id, feet_u(p)});
    } else if (s.verdict == AlgebraicVerdict::undecided) {
      report.undecided.push_back({name, "certified point whose exact solution the algebraic solver leaves undecided: " +
                                            s.reason, p.id, feet_u(p)});
    }
  }
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    AlgebraicSolution& s = solutions[i];
    if (matched[i] || s.verdict == AlgebraicVerdict::rejected) continue;
    // Not certified by the subdivision solver: it must then be in one of its degenerate points (a degenerate
    // distance-critical cluster may have been merged into a junction-typed point).
    const TransitionPoint* explained = nullptr;
    for (const TransitionPoint& p : subdivision.points) {
      if (p.status != Status::degenerate || explained) continue;
      if (p.type != type && !(type == PointType::distance_critical && p.type == PointType::junction)) continue;
      if (p.enclosure) {
        TransitionPoint feet_of_p = p;  // a merged degenerate point may list more feet than the solution has
        for (std::size_t a = 0; a < p.enclosure->feet.size() && !explained; ++a)
          for (std::size_t b = a; b < p.enclosure->feet.size() && !explained; ++b) {
            if ((s.feet.size() == 1) != (a == b)) continue;
            feet_of_p.enclosure->feet = {p.enclosure->feet[a]};
            if (a != b) feet_of_p.enclosure->feet.push_back(p.enclosure->feet[b]);
            if (solution_in(s, feet_of_p, map) != Containment::outside) explained = &p;
          }
      }
    }
    if (explained) {
      report.undecided.push_back({name, "exact solution inside degenerate point " + explained->id +
                                            (s.verdict == AlgebraicVerdict::maximal ? " (maximal)" : " (" + s.reason + ")"),
                                  explained->id, feet_u(s, map)});
    } else if (s.verdict == AlgebraicVerdict::maximal) {
      agree = false;
      report.differences.push_back(
          {name, "maximal exact solution that the subdivision solver does not report", "", feet_u(s, map)});
    } else {
      report.undecided.push_back({name, "exact solution the algebraic solver leaves undecided and the subdivision "
                                        "solver does not report: " + s.reason, "", feet_u(s, map)});
    }
  }
  for (const auto& part : undecided_parts) report.undecided.push_back({name, part, "", {}});
  return agree;
}

}  // namespace

CrossCheckReport compare_with_algebraic(const LoadedCurve& curve, const MedialResult& subdivision,
                                        const AlgebraicSolutions& end_points, const AlgebraicSolutions& dc) {
  const ParameterMap map{curve, curve.unit_spans, curve.exact.knots.back() - curve.exact.knots.front()};
  CrossCheckReport report;
  std::vector<AlgebraicSolution> ends = end_points.solutions, dcs = dc.solutions;
  report.end_solutions = static_cast<int>(ends.size());
  report.dc_solutions = static_cast<int>(dcs.size());
  report.pairs_excluded = dc.pairs_excluded;
  report.pairs_solved = dc.pairs_solved;
  report.end_agree = compare_type(PointType::end, subdivision, ends, end_points.undecided_parts, map,
                                  report.end_compared, report);
  report.dc_agree = compare_type(PointType::distance_critical, subdivision, dcs, dc.undecided_parts, map,
                                 report.dc_compared, report);
  return report;
}

CrossCheckReport cross_check(const LoadedCurve& curve, const MedialResult& subdivision, const ExactLimits& limits) {
  const LoadedCurve unit = curve.unit_view();
  SolverContext ctx(unit.spans, unit.diagonal, limits);
  const AlgebraicSolutions ends = algebraic_end_points(unit, ctx);
  const AlgebraicSolutions dc = algebraic_distance_critical(unit, ctx);
  return compare_with_algebraic(curve, subdivision, ends, dc);
}

std::string with_cross_check(const std::string& medial_json_text, const CrossCheckReport& report) {
  using nlohmann::ordered_json;
  ordered_json j = ordered_json::parse(medial_json_text);
  auto listed = [](const std::vector<CrossCheckDifference>& items) {
    ordered_json a = ordered_json::array();
    for (const auto& d : items) {
      ordered_json e{{"type", d.type}, {"what", d.what}};
      if (!d.id.empty()) e["id"] = d.id;
      if (!d.feet_u.empty()) e["feet_u"] = d.feet_u;
      a.push_back(e);
    }
    return a;
  };
  j["cross_check"] = {
      {"end", report.end_agree ? "agree" : "disagree"},
      {"distance_critical", report.dc_agree ? "agree" : "disagree"},
      {"solver", "CGAL Algebraic_kernel_d_1 (end points), Algebraic_kernel_d_2 (distance-critical points)"},
      {"certified_compared", {{"end", report.end_compared}, {"distance_critical", report.dc_compared}}},
      {"algebraic_solutions", {{"end", report.end_solutions}, {"distance_critical", report.dc_solutions}}},
      {"span_pairs", {{"excluded", report.pairs_excluded}, {"solved", report.pairs_solved}}},
      {"differences", listed(report.differences)},
      {"undecided", listed(report.undecided)}};
  return j.dump(1) + "\n";
}

}  // namespace gsm
