#include "reference/core/explain_log.hpp"

#include <cstdio>

namespace gsm {

const char* to_string(ExplainOutcome o) {
  switch (o) {
    case ExplainOutcome::certified: return "certified";
    case ExplainOutcome::rejected: return "rejected";
    case ExplainOutcome::degenerate: return "degenerate";
    case ExplainOutcome::undecided: return "undecided";
  }
  return "?";
}

void ExplainLog::add(ExplainRecord r, bool bounded) {
  if (!near(r.center[0], r.center[1], r.center_halfwidth)) return;
  if (bounded) {
    const std::string key = r.stage + " / " + to_string(r.outcome) + " / " + r.reason;
    std::size_t same = 0;
    for (const auto& q : records)
      if (q.stage == r.stage && q.outcome == r.outcome && q.reason == r.reason) ++same;
    if (same >= max_per_reason) {
      ++omitted[key];
      return;
    }
  }
  records.push_back(std::move(r));
}

std::string format_explain(const ExplainLog& log) {
  std::string out;
  char buf[512];
  // Final candidates first (their outcome is the answer), then the search boxes and Krawczyk attempts.
  std::vector<const ExplainRecord*> order;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& r : log.records)
      if ((r.stage.find("search") == std::string::npos) == (pass == 0)) order.push_back(&r);
  for (const ExplainRecord* rp : order) {
    const ExplainRecord& r = *rp;
    std::snprintf(buf, sizeof buf, "%-10s %-22s center (%.9g, %.9g)%s r %.9g feet", to_string(r.outcome),
                  r.stage.c_str(), r.center[0], r.center[1], r.center_halfwidth > 0 ? " ±box" : "", r.radius);
    out += buf;
    for (double f : r.feet) {
      std::snprintf(buf, sizeof buf, " %.9g", f);
      out += buf;
    }
    out += ": " + r.reason + "\n";
  }
  for (const auto& [key, count] : log.omitted) out += "  (" + std::to_string(count) + " more: " + key + ")\n";
  for (const auto& [key, count] : log.counters) out += "  " + key + ": " + std::to_string(count) + "\n";
  return out;
}

}  // namespace gsm
