#pragma once
// The checker: any implementation's gsm.medial/1 result against the exact one. Certified exact points are matched
// to candidate points per type by an optimal assignment on center distance (pairs farther apart than T broken up);
// each matched pair is then compared on kind, role, radius and feet. Topology is compared under that matching, and
// edges in geometry when both sides have samples (the exact side's come from add_medial_edges). A region's result
// (with holes): feet are matched only within the same curve, their parameters modulo that curve's period; an
// edge's feet must run on the same two curves as the exact edge's.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reference/core/medial_result.hpp"
#include "reference/topology/medial_topology.hpp"

namespace gsm {

struct PointVerdict {
  // Per exact point: matched .. feet_error, or degenerate (the exact path left it undecided: not required).
  // Per unmatched candidate point: extra, or unverified (it lies in a region the exact path left degenerate).
  enum class Kind { matched, missing, wrong_type, wrong_kind, wrong_role, radius_error, feet_error, degenerate, extra, unverified };
  Kind kind = Kind::matched;
  std::optional<TransitionPoint> exact, candidate;
  double center_error = 0, radius_error = 0;  // absolute; when both points are present
  std::optional<double> foot_point_error, foot_parameter_error;  // worst over the matched feet, when compared
  std::string detail;  // every problem found, "; "-separated
  bool disagrees() const { return kind != Kind::matched && kind != Kind::degenerate && kind != Kind::unverified; }
};

// Per exact edge: matched (also in geometry when both sides have samples), geometry_error (two-sided Hausdorff
// distance of the sampled polylines, less their own chord error, above T) or missing; per candidate edge left over:
// extra. Edges are named by the exact ids of their end points (the candidate's ids in `candidate`).
struct EdgeVerdict {
  enum class Kind { matched, geometry_error, missing, extra };
  Kind kind = Kind::matched;
  std::optional<std::pair<std::string, std::string>> exact, candidate;
  std::optional<double> distance, hausdorff;  // when both sides have samples
  Vec2 worst_at{};                            // where `distance` is attained
  std::string detail;
  bool disagrees() const { return kind != Kind::matched; }
};

struct CheckOptions {
  double relative_tolerance = 1e-9;  // T = relative_tolerance x diagonal in space, x period for foot parameters
  double period = 0;                 // the curve's parameter period t_n - t_0 (required: feet are compared modulo it)
  std::vector<double> hole_periods;  // a region's: holes[i]'s period, for feet on curve 1 + i
  double curve_period(int curve) const { return curve == 0 ? period : hole_periods.at(static_cast<std::size_t>(curve - 1)); }
  // The types the candidate computes: exact points of other types are neither required nor reported, candidate
  // points of other types are left out (the CLI refuses them unless told to ignore them), topology is skipped.
  std::array<bool, 3> types{true, true, true};  // indexed by PointType
};

struct CheckReport {
  double tolerance = 0, parameter_tolerance = 0;  // absolute T in space and in the (outer) curve's parameter
  std::vector<double> hole_parameter_tolerances;   // a region's: T in holes[i]'s parameter
  std::vector<PointVerdict> points;
  std::vector<EdgeVerdict> edges;
  std::vector<std::string> degree_differences;
  std::vector<std::string> skipped;  // what the candidate lacks and was therefore not compared
  std::string topology_note;         // e.g. the exact topology could not be built, and why
  bool agree = false;
};

const char* to_string(PointVerdict::Kind k);
const char* to_string(EdgeVerdict::Kind k);

CheckReport check_candidate(const MedialResult& exact, const TourTopology& exact_topology,
                            const MedialResult& candidate, const CheckOptions& options);

std::string report_json_text(const CheckReport& report);
std::string report_summary(const CheckReport& report);  // a summary line, then one line per disagreement
// JUnit XML: one test case per exact point, per candidate point left over and per edge; a disagreement is a
// failure carrying the verdict and its detail, a degenerate or unverified point is skipped.
std::string report_junit_xml(const CheckReport& report);

// Minimum-cost assignment (Hungarian method) of rows to columns of a rectangular cost matrix; result[row] is the
// column or -1 when there are more rows than columns.
std::vector<int> optimal_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace gsm
