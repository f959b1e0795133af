#include "reference/checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace gsm {

const char* to_string(PointVerdict::Kind k) {
  switch (k) {
    case PointVerdict::Kind::matched: return "matched";
    case PointVerdict::Kind::missing: return "missing";
    case PointVerdict::Kind::extra: return "extra";
    case PointVerdict::Kind::wrong_type: return "wrong_type";
    case PointVerdict::Kind::wrong_kind: return "wrong_kind";
    case PointVerdict::Kind::wrong_role: return "wrong_role";
  }
  return "";
}

std::vector<int> optimal_assignment(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  const int cols = rows ? static_cast<int>(cost[0].size()) : 0;
  const int n = std::max(rows, cols);
  std::vector<int> result(rows, -1);
  if (n == 0) return result;
  // Square the matrix with zero-cost dummies, then the O(n^3) potentials method (1-based arrays).
  auto at = [&](int i, int j) { return i < rows && j < cols ? cost[i][j] : 0.0; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j)
        if (!used[j]) {
          const double cur = at(i0 - 1, j - 1) - u[i0] - v[j];
          if (cur < minv[j]) {
            minv[j] = cur;
            way[j] = j0;
          }
          if (minv[j] < delta) {
            delta = minv[j];
            j1 = j;
          }
        }
      for (int j = 0; j <= n; ++j)
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= n; ++j)
    if (p[j] - 1 < rows && j - 1 < cols) result[p[j] - 1] = j - 1;
  return result;
}

namespace {

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

double decimal(const std::string& s) {
  Rational q;
  return parse_rational(s, false, q) ? to_double(q) : std::nan("");
}

bool inside(const DecimalInterval& i, double value, double widen) {
  return decimal(i.lo) - widen <= value && value <= decimal(i.hi) + widen;
}

}  // namespace

CheckReport check_candidate(const MedialResult& exact, const TourTopology& topology, const MedialResult& candidate,
                            double relative_tolerance) {
  CheckReport report;
  report.tolerance = relative_tolerance * exact.diagonal;
  const double tol = report.tolerance;
  std::vector<int> exact_to_candidate(exact.points.size(), -1), candidate_to_exact(candidate.points.size(), -1);

  // Per type: optimal assignment on center distance, pairs farther than the tolerance broken up again.
  for (PointType type : {PointType::end, PointType::distance_critical, PointType::junction}) {
    std::vector<int> rows, cols;
    for (std::size_t i = 0; i < exact.points.size(); ++i)
      if (exact.points[i].type == type) rows.push_back(static_cast<int>(i));
    for (std::size_t j = 0; j < candidate.points.size(); ++j)
      if (candidate.points[j].type == type) cols.push_back(static_cast<int>(j));
    std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(cols.size()));
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < cols.size(); ++c)
        cost[r][c] = distance(exact.points[rows[r]].center, candidate.points[cols[c]].center);
    const auto assignment = optimal_assignment(cost);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const int c = assignment[r];
      if (c < 0) continue;
      const auto& e = exact.points[rows[r]];
      const auto& k = candidate.points[cols[c]];
      if (distance(e.center, k.center) > tol || std::abs(e.radius - k.radius) > tol) continue;
      exact_to_candidate[rows[r]] = cols[c];
      candidate_to_exact[cols[c]] = rows[r];
    }
  }

  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    const auto& e = exact.points[i];
    PointVerdict v;
    v.exact_id = e.id;
    v.counts = e.status == Status::certified;
    if (!v.counts) v.detail = "exact point is degenerate (" + e.reason + "): not required";
    const int j = exact_to_candidate[i];
    if (j < 0) {
      v.kind = PointVerdict::Kind::missing;
      // A candidate point of another type at the same place is a misclassification, not a miss plus an extra.
      for (std::size_t c = 0; c < candidate.points.size(); ++c)
        if (candidate_to_exact[c] < 0 && distance(e.center, candidate.points[c].center) <= tol) {
          v.kind = PointVerdict::Kind::wrong_type;
          v.candidate_id = candidate.points[c].id;
          v.detail = std::string("candidate says ") + to_string(candidate.points[c].type) + ", exact says " +
                     to_string(e.type);
          candidate_to_exact[c] = static_cast<int>(i);
          break;
        }
      report.points.push_back(v);
      continue;
    }
    const auto& k = candidate.points[j];
    v.candidate_id = k.id;
    v.center_error = distance(e.center, k.center);
    v.radius_error = std::abs(e.radius - k.radius);
    v.inside_enclosure = !e.enclosure || (inside(e.enclosure->center[0], k.center[0], tol) &&
                                          inside(e.enclosure->center[1], k.center[1], tol) &&
                                          inside(e.enclosure->radius, k.radius, tol));
    if (e.kind && k.kind != e.kind) {
      v.kind = PointVerdict::Kind::wrong_kind;
      v.detail = std::string("candidate kind ") + (k.kind ? to_string(*k.kind) : "(none)") + ", exact " + to_string(*e.kind);
    } else if (e.role && k.role != e.role) {
      v.kind = PointVerdict::Kind::wrong_role;
      v.detail = std::string("candidate role ") + (k.role ? to_string(*k.role) : "(none)") + ", exact " + to_string(*e.role);
    }
    report.points.push_back(v);
  }
  for (std::size_t c = 0; c < candidate.points.size(); ++c) {
    if (candidate_to_exact[c] >= 0) continue;
    PointVerdict v;
    v.kind = PointVerdict::Kind::extra;
    v.candidate_id = candidate.points[c].id;
    report.points.push_back(v);
  }
  if (std::any_of(candidate.points.begin(), candidate.points.end(), [](const auto& p) { return p.feet.empty(); }))
    report.skipped.push_back("feet: some candidate points list none");

  // Topology under the matching.
  if (candidate.edges.empty()) {
    report.skipped.push_back("topology: the candidate has no edges");
  } else if (!topology.valid) {
    report.topology_note = "exact topology unavailable: " + topology.reason;
  } else {
    std::map<std::string, int> candidate_index;
    for (std::size_t c = 0; c < candidate.points.size(); ++c) candidate_index[candidate.points[c].id] = static_cast<int>(c);
    auto exact_name = [&](const std::string& candidate_id) {
      const auto it = candidate_index.find(candidate_id);
      if (it == candidate_index.end()) return "unknown candidate point " + candidate_id;
      const int e = candidate_to_exact[it->second];
      return e >= 0 ? exact.points[e].id : "unmatched candidate " + candidate_id;
    };
    auto key = [](std::string a, std::string b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
    std::multiset<std::pair<std::string, std::string>> want, have;
    std::map<std::string, int> want_degree, have_degree;
    for (const auto& e : topology.edges) {
      want.insert(key(exact.points[e.from].id, exact.points[e.to].id));
      ++want_degree[exact.points[e.from].id];
      ++want_degree[exact.points[e.to].id];
    }
    for (const auto& e : candidate.edges) {
      const auto a = exact_name(e.from), b = exact_name(e.to);
      have.insert(key(a, b));
      ++have_degree[a];
      ++have_degree[b];
    }
    std::set_difference(want.begin(), want.end(), have.begin(), have.end(), std::back_inserter(report.missing_edges));
    std::set_difference(have.begin(), have.end(), want.begin(), want.end(), std::back_inserter(report.extra_edges));
    std::set<std::string> names;
    for (const auto& [n, d] : want_degree) names.insert(n);
    for (const auto& [n, d] : have_degree) names.insert(n);
    for (const auto& n : names)
      if (want_degree[n] != have_degree[n])
        report.degree_differences.push_back(n + ": degree " + std::to_string(have_degree[n]) + ", exact " +
                                            std::to_string(want_degree[n]));
  }

  report.agree = report.missing_edges.empty() && report.extra_edges.empty() && report.degree_differences.empty();
  for (const auto& v : report.points)
    if (v.counts && (v.kind != PointVerdict::Kind::matched || !v.inside_enclosure)) report.agree = false;
  return report;
}

std::string report_json_text(const CheckReport& r) {
  nlohmann::ordered_json j;
  j["schema"] = "gsm.check/1";
  j["agree"] = r.agree;
  j["tolerance"] = r.tolerance;
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& v : r.points) {
    nlohmann::ordered_json p;
    p["verdict"] = to_string(v.kind);
    if (!v.exact_id.empty()) p["exact"] = v.exact_id;
    if (!v.candidate_id.empty()) p["candidate"] = v.candidate_id;
    if (v.kind != PointVerdict::Kind::missing && v.kind != PointVerdict::Kind::extra && !v.exact_id.empty() &&
        v.kind != PointVerdict::Kind::wrong_type) {
      p["center_error"] = v.center_error;
      p["radius_error"] = v.radius_error;
      p["inside_enclosure"] = v.inside_enclosure;
    }
    p["counts"] = v.counts;
    if (!v.detail.empty()) p["detail"] = v.detail;
    j["points"].push_back(p);
  }
  auto edges = [](const auto& list) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& [x, y] : list) a.push_back({x, y});
    return a;
  };
  j["missing_edges"] = edges(r.missing_edges);
  j["extra_edges"] = edges(r.extra_edges);
  j["degree_differences"] = r.degree_differences;
  j["skipped"] = r.skipped;
  if (!r.topology_note.empty()) j["topology_note"] = r.topology_note;
  return j.dump(1) + "\n";
}

std::string report_summary(const CheckReport& r) {
  std::ostringstream s;
  s.precision(3);
  int matched = 0;
  for (const auto& v : r.points) {
    if (v.kind == PointVerdict::Kind::matched && v.inside_enclosure) {
      ++matched;
      continue;
    }
    s << "  " << to_string(v.kind);
    if (!v.exact_id.empty()) s << " exact " << v.exact_id;
    if (!v.candidate_id.empty()) s << " candidate " << v.candidate_id;
    if (v.kind == PointVerdict::Kind::matched) s << " outside the enclosure: center error " << v.center_error;
    if (!v.detail.empty()) s << ": " << v.detail;
    s << "\n";
  }
  for (const auto& [a, b] : r.missing_edges) s << "  missing edge " << a << " - " << b << "\n";
  for (const auto& [a, b] : r.extra_edges) s << "  extra edge " << a << " - " << b << "\n";
  for (const auto& d : r.degree_differences) s << "  " << d << "\n";
  for (const auto& k : r.skipped) s << "  skipped " << k << "\n";
  if (!r.topology_note.empty()) s << "  " << r.topology_note << "\n";
  std::ostringstream head;
  head << (r.agree ? "agree" : "disagree") << ": " << matched << " of " << r.points.size()
       << " points matched within " << r.tolerance << "\n";
  return head.str() + s.str();
}

}  // namespace gsm
