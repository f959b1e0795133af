#pragma once
// The checker: any implementation's gsm.medial/1 result against the exact one. Points are matched per type by an
// optimal assignment on center distance; topology is compared under that matching.
#include <string>
#include <vector>

#include "reference/medial_result.hpp"
#include "reference/medial_topology.hpp"

namespace gsm {

struct PointVerdict {
  enum class Kind { matched, missing, extra, wrong_type, wrong_kind, wrong_role };
  Kind kind = Kind::matched;
  std::string exact_id, candidate_id;
  double center_error = 0, radius_error = 0;  // absolute
  bool inside_enclosure = false;              // within the exact enclosure widened by the tolerance
  bool counts = true;                         // false for an exact degenerate point nobody is required to find
  std::string detail;
};

struct CheckReport {
  double tolerance = 0;  // absolute: relative tolerance x diagonal
  std::vector<PointVerdict> points;
  std::vector<std::pair<std::string, std::string>> missing_edges, extra_edges;  // exact ids (candidate ids if unmatched)
  std::vector<std::string> degree_differences;
  std::vector<std::string> skipped;  // what the candidate lacks and was therefore not compared
  std::string topology_note;         // e.g. the exact topology could not be built, and why
  bool agree = false;
};

const char* to_string(PointVerdict::Kind k);

// relative_tolerance x exact.diagonal is the allowed center and radius error.
CheckReport check_candidate(const MedialResult& exact, const TourTopology& exact_topology,
                            const MedialResult& candidate, double relative_tolerance);

std::string report_json_text(const CheckReport& report);
std::string report_summary(const CheckReport& report);  // human-readable, several lines

// Minimum-cost assignment (Hungarian method) of rows to columns of a rectangular cost matrix; result[row] is the
// column or -1 when there are more rows than columns.
std::vector<int> optimal_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace gsm
