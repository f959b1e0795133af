#pragma once
// Candidate log of the exact solver for the slice debugger (`gsm explain`): what the solver tried near a point
// and why each candidate was kept (certified), rejected (which exclusion test) or declared degenerate.
// Records are appended only when an ExplainLog is handed in (ExactOptions::explain); with none the cost is one
// pointer test per candidate.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "reference/core/vec2.hpp"

namespace gsm {

enum class ExplainOutcome { certified, rejected, degenerate, undecided };
const char* to_string(ExplainOutcome o);

struct ExplainRecord {
  std::string stage;    // "distance-critical", "junction", "end point" (final candidates) or "... search" (boxes)
  ExplainOutcome outcome = ExplainOutcome::rejected;
  std::string reason;   // the exclusion test, the certificate or the degeneracy reason
  Vec2 center{};   // approximate center (midpoint of its enclosure)
  double center_halfwidth = 0;      // half the larger side of the center enclosure (0: a point)
  double radius = 0;
  std::vector<double> feet;         // foot parameters: global span parameter w (search) or input u (final)
};

struct ExplainLog {
  // Only candidates whose center enclosure comes within `radius` of `at` are recorded (radius < 0: all;
  // 0: solve_exact sets 2% of the curve's diagonal).
  Vec2 at{};
  double radius = 0;
  std::size_t max_per_reason = 40;  // search boxes: further records of the same (stage, outcome, reason) are counted
  std::vector<ExplainRecord> records;
  std::map<std::string, long> omitted;  // "stage / outcome / reason" -> records not kept
  // Search events counted over the whole curve, near `at` or not: "stage: event" -> count (e.g. boxes the double
  // filter could not decide, handed to MPFI, and what MPFI made of them).
  std::map<std::string, long> counters;

  bool near(double cx, double cy, double halfwidth) const {
    if (radius < 0) return true;
    if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(halfwidth)) return false;
    return std::hypot(cx - at[0], cy - at[1]) <= radius + halfwidth;
  }
  // Appends when near; search records (bounded = true) are capped per reason.
  void add(ExplainRecord r, bool bounded = false);
};

// Human-readable lines, one per record, then the omitted counts.
std::string format_explain(const ExplainLog& log);

}  // namespace gsm
