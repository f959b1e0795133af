#include "reference/checker/checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace gsm {

const char* to_string(EdgeVerdict::Kind k) {
  switch (k) {
    case EdgeVerdict::Kind::matched: return "matched";
    case EdgeVerdict::Kind::geometry_error: return "geometry_error";
    case EdgeVerdict::Kind::missing: return "missing";
    case EdgeVerdict::Kind::extra: return "extra";
  }
  return "";
}

const char* to_string(PointVerdict::Kind k) {
  switch (k) {
    case PointVerdict::Kind::matched: return "matched";
    case PointVerdict::Kind::missing: return "missing";
    case PointVerdict::Kind::extra: return "extra";
    case PointVerdict::Kind::wrong_type: return "wrong_type";
    case PointVerdict::Kind::wrong_kind: return "wrong_kind";
    case PointVerdict::Kind::wrong_role: return "wrong_role";
    case PointVerdict::Kind::radius_error: return "radius_error";
    case PointVerdict::Kind::feet_error: return "feet_error";
    case PointVerdict::Kind::degenerate: return "degenerate";
    case PointVerdict::Kind::unverified: return "unverified";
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

double cyclic_distance(double a, double b, double period) {
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

std::size_t feet_of(PointType t) { return t == PointType::end ? 1 : t == PointType::distance_critical ? 2 : 3; }

// A degenerate exact point's center is an estimate somewhere in an undecided region (a cluster of boxes); a
// candidate point this close to it is reported, not judged. The same radius the project's own oracle tests use.
constexpr double undecided_region = 1e-2;

// An approximate degenerate point's enclosure is its undecided box: every candidate disk there has its centre in it.
bool inside_centre_box(const TransitionPoint& e, const Vec2& c, double widen) {
  if (!e.approximate || !e.enclosure) return false;
  for (int a = 0; a < 2; ++a) {
    const double lo = std::strtod(e.enclosure->center[a].lo.c_str(), nullptr);
    const double hi = std::strtod(e.enclosure->center[a].hi.c_str(), nullptr);
    if (!(lo - widen <= c[a] && c[a] <= hi + widen)) return false;
  }
  return true;
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string where(const TransitionPoint& p) {
  std::string s = std::string(to_string(p.type)) + ", center (" + number(p.center[0]) + ", " + number(p.center[1]) +
                  "), radius " + number(p.radius);
  if (!p.feet.empty()) {
    s += ", feet";
    for (std::size_t k = 0; k < p.feet.size(); ++k)
      s += std::string(k ? "," : "") + " u " + number(p.feet[k].u) +
           (p.feet[k].curve ? " on curve " + std::to_string(p.feet[k].curve) : "") + " at (" +
           number(p.feet[k].point[0]) + ", " + number(p.feet[k].point[1]) + ")";
  }
  return s;
}

void add_problem(PointVerdict& v, PointVerdict::Kind kind, const std::string& what) {
  if (v.kind == PointVerdict::Kind::matched) v.kind = kind;
  v.detail += (v.detail.empty() ? "" : "; ") + what;
}

// Feet of a matched pair: the count the type demands, then each exact foot paired (optimal assignment) with a
// candidate foot on the same curve within T in space and in parameter (modulo that curve's period).
void compare_feet(const TransitionPoint& e, const TransitionPoint& k, const CheckReport& r, const CheckOptions& options,
                  PointVerdict& v) {
  if (k.feet.empty()) return;
  const std::size_t want = feet_of(e.type);
  if (k.feet.size() != want) {
    add_problem(v, PointVerdict::Kind::feet_error, std::to_string(k.feet.size()) + " feet; a " + to_string(e.type) +
                                                       " point has " + std::to_string(want));
    return;
  }
  const std::size_t curves = 1 + options.hole_periods.size();
  for (const Foot& f : k.feet)
    if (f.curve < 0 || static_cast<std::size_t>(f.curve) >= curves) {
      add_problem(v, PointVerdict::Kind::feet_error, "a foot on curve " + std::to_string(f.curve) + " of a region of " +
                                                         std::to_string(curves) + " curves");
      return;
    }
  auto parameter_tolerance = [&](int curve) {
    return curve == 0 ? r.parameter_tolerance : r.hole_parameter_tolerances[static_cast<std::size_t>(curve - 1)];
  };
  // Feet on different curves never pair: far beyond any pair on the same curve.
  constexpr double other_curve = 1e30;
  std::vector<std::vector<double>> cost(e.feet.size(), std::vector<double>(k.feet.size()));
  for (std::size_t a = 0; a < e.feet.size(); ++a)
    for (std::size_t b = 0; b < k.feet.size(); ++b)
      cost[a][b] = e.feet[a].curve != k.feet[b].curve
                       ? other_curve
                       : std::max(distance(e.feet[a].point, k.feet[b].point) / r.tolerance,
                                  cyclic_distance(e.feet[a].u, k.feet[b].u, options.curve_period(e.feet[a].curve)) /
                                      parameter_tolerance(e.feet[a].curve));
  const auto pairing = optimal_assignment(cost);
  double worst_point = 0, worst_u = 0;
  for (std::size_t a = 0; a < e.feet.size(); ++a) {
    if (pairing[a] < 0) continue;
    const Foot& ef = e.feet[a];
    const Foot& kf = k.feet[pairing[a]];
    if (ef.curve != kf.curve) {
      add_problem(v, PointVerdict::Kind::feet_error,
                  "foot u " + number(kf.u) + " on curve " + std::to_string(kf.curve) + " vs exact u " + number(ef.u) +
                      " on curve " + std::to_string(ef.curve) + ": no candidate foot on the exact foot's curve");
      continue;
    }
    const double dp = distance(ef.point, kf.point), du = cyclic_distance(ef.u, kf.u, options.curve_period(ef.curve));
    worst_point = std::max(worst_point, dp);
    worst_u = std::max(worst_u, du);
    if (dp > r.tolerance || du > parameter_tolerance(ef.curve))
      add_problem(v, PointVerdict::Kind::feet_error,
                  "foot u " + number(kf.u) + " at (" + number(kf.point[0]) + ", " + number(kf.point[1]) +
                      ") vs exact u " + number(ef.u) + " at (" + number(ef.point[0]) + ", " + number(ef.point[1]) +
                      "): parameter error " + number(du) + ", point error " + number(dp));
  }
  v.foot_point_error = worst_point;
  v.foot_parameter_error = worst_u;
}

std::pair<std::string, std::string> edge_key(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(q[0] - a[0] - t * dx, q[1] - a[1] - t * dy);
}

// A sampled edge as a polyline, with a bound on how far the medial curve strays from each chord: an arc of chord L
// turning by an angle θ has sagitta about Lθ/8; twice that, with θ the larger turning angle at the chord's ends.
struct Polyline {
  std::vector<Vec2> points;
  std::vector<double> chord_error;  // per segment
};

Polyline polyline(const std::vector<std::array<double, 5>>& samples) {
  Polyline l;
  for (const auto& s : samples) l.points.push_back({s[0], s[1]});
  const std::size_t n = l.points.size();
  std::vector<double> turn(n, 0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2& a = l.points[i - 1];
    const Vec2& b = l.points[i];
    const Vec2& c = l.points[i + 1];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    turn[i] = std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
    l.chord_error.push_back(distance(l.points[i], l.points[i + 1]) * std::max(turn[i], turn[i + 1]) / 4);
  return l;
}

struct EdgeDistance {
  bool compared = false;
  double excess = 0;     // two-sided Hausdorff distance over the samples, less the chord error where it is attained
  double hausdorff = 0;  // the plain two-sided Hausdorff distance of the two polylines' vertices
  Vec2 worst_at{};       // the sample attaining `excess`
};

void one_sided(const Polyline& from, const Polyline& to, EdgeDistance& d) {
  for (const Vec2& q : from.points) {
    double plain = std::numeric_limits<double>::infinity(), excess = plain;
    for (std::size_t i = 0; i + 1 < to.points.size(); ++i) {
      const double e = segment_distance(q, to.points[i], to.points[i + 1]);
      plain = std::min(plain, e);
      excess = std::min(excess, std::max(0.0, e - to.chord_error[i]));
    }
    d.hausdorff = std::max(d.hausdorff, plain);
    if (excess > d.excess) {
      d.excess = excess;
      d.worst_at = q;
    }
  }
}

EdgeDistance edge_distance(const std::vector<std::array<double, 5>>& a, const std::vector<std::array<double, 5>>& b) {
  EdgeDistance d;
  d.compared = true;
  const Polyline pa = polyline(a), pb = polyline(b);
  one_sided(pa, pb, d);
  one_sided(pb, pa, d);
  return d;
}

}  // namespace

CheckReport check_candidate(const MedialResult& all_exact, const TourTopology& topology,
                            const MedialResult& all_candidate, const CheckOptions& options) {
  const auto checked = [&](const TransitionPoint& p) { return options.types[static_cast<int>(p.type)]; };
  const bool every_type = std::all_of(options.types.begin(), options.types.end(), [](bool b) { return b; });
  MedialResult exact = all_exact, candidate = all_candidate;
  std::erase_if(exact.points, [&](const auto& p) { return !checked(p); });
  std::erase_if(candidate.points, [&](const auto& p) { return !checked(p); });
  // The exact topology indexes the full point list: it is used only when no point was left out.
  CheckReport report;
  report.tolerance = options.relative_tolerance * exact.diagonal;
  report.parameter_tolerance = options.relative_tolerance * options.period;
  for (double period : options.hole_periods) report.hole_parameter_tolerances.push_back(options.relative_tolerance * period);
  const double tol = report.tolerance;
  std::vector<int> exact_to_candidate(exact.points.size(), -1), candidate_to_exact(candidate.points.size(), -1);

  // Per type: optimal assignment of certified exact points on center distance, pairs farther than T broken up.
  // Radius, kind, role and feet are judged on the pairs, so a wrong radius is a radius_error, not a miss. Then the
  // same for degenerate exact points and the candidate points left, within the undecided region: such a pair is
  // not judged (unverified), but it names the candidate point for the topology comparison.
  const double region = std::max(tol, undecided_region * exact.diagonal);
  for (Status status : {Status::certified, Status::degenerate})
    for (PointType type : {PointType::end, PointType::distance_critical, PointType::junction}) {
      std::vector<int> rows, cols;
      for (std::size_t i = 0; i < exact.points.size(); ++i)
        if (exact.points[i].type == type && exact.points[i].status == status) rows.push_back(static_cast<int>(i));
      for (std::size_t j = 0; j < candidate.points.size(); ++j)
        if (candidate.points[j].type == type && candidate_to_exact[j] < 0) cols.push_back(static_cast<int>(j));
      std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(cols.size()));
      for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t c = 0; c < cols.size(); ++c)
          cost[r][c] = distance(exact.points[rows[r]].center, candidate.points[cols[c]].center);
      const auto assignment = optimal_assignment(cost);
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const int c = assignment[r];
        if (c < 0 || cost[r][c] > (status == Status::certified ? tol : region)) continue;
        exact_to_candidate[rows[r]] = cols[c];
        candidate_to_exact[cols[c]] = rows[r];
      }
    }

  std::size_t without_feet = 0;
  for (std::size_t i = 0; i < exact.points.size(); ++i) {
    const auto& e = exact.points[i];
    PointVerdict v;
    v.exact = e;
    if (e.status != Status::certified) {
      v.kind = PointVerdict::Kind::degenerate;
      v.detail = "the exact path left this undecided (" + e.reason + "): not required";
      report.points.push_back(v);
      continue;
    }
    const int j = exact_to_candidate[i];
    if (j < 0) {
      v.kind = PointVerdict::Kind::missing;
      // A candidate point of another type at the same place is a misclassification, not a miss plus an extra.
      for (std::size_t c = 0; c < candidate.points.size(); ++c)
        if (candidate_to_exact[c] < 0 && distance(e.center, candidate.points[c].center) <= tol) {
          v.kind = PointVerdict::Kind::wrong_type;
          v.candidate = candidate.points[c];
          v.center_error = distance(e.center, candidate.points[c].center);
          v.radius_error = std::abs(e.radius - candidate.points[c].radius);
          v.detail = std::string("candidate says ") + to_string(candidate.points[c].type) + ", exact says " +
                     to_string(e.type);
          candidate_to_exact[c] = static_cast<int>(i);
          break;
        }
      // The nearest candidate point of the same type tells a user whether T, not the point, is the problem.
      const TransitionPoint* nearest = nullptr;
      for (const auto& k : candidate.points)
        if (k.type == e.type && (!nearest || distance(e.center, k.center) < distance(e.center, nearest->center)))
          nearest = &k;
      if (v.kind == PointVerdict::Kind::missing && nearest)
        v.detail = "nearest candidate " + std::string(to_string(e.type)) + " " + nearest->id + " at " +
                   number(distance(e.center, nearest->center)) + ", beyond T";
      report.points.push_back(v);
      continue;
    }
    const auto& k = candidate.points[j];
    v.candidate = k;
    v.center_error = distance(e.center, k.center);
    v.radius_error = std::abs(e.radius - k.radius);
    if (e.kind && k.kind != e.kind)
      add_problem(v, PointVerdict::Kind::wrong_kind,
                  std::string("candidate kind ") + (k.kind ? to_string(*k.kind) : "(none)") + ", exact " + to_string(*e.kind));
    if (e.role && k.role != e.role)
      add_problem(v, PointVerdict::Kind::wrong_role,
                  std::string("candidate role ") + (k.role ? to_string(*k.role) : "(none)") + ", exact " + to_string(*e.role));
    if (v.radius_error > tol)
      add_problem(v, PointVerdict::Kind::radius_error,
                  "radius " + number(k.radius) + ", exact " + number(e.radius) + ": error " + number(v.radius_error));
    compare_feet(e, k, report, options, v);
    without_feet += k.feet.empty();
    report.points.push_back(v);
  }
  for (std::size_t c = 0; c < candidate.points.size(); ++c) {
    const int bound = candidate_to_exact[c];
    if (bound >= 0 && exact.points[bound].status == Status::certified) continue;
    const auto& k = candidate.points[c];
    PointVerdict v;
    v.kind = PointVerdict::Kind::extra;
    v.candidate = k;
    const TransitionPoint* region_of = bound >= 0 ? &exact.points[bound] : nullptr;
    // Any degenerate exact point's region counts, also one of a type left out: its type is a guess as well.
    for (const auto& e : all_exact.points)
      if (!region_of && e.status != Status::certified &&
          (distance(e.center, k.center) <= region || inside_centre_box(e, k.center, tol)))
        region_of = &e;
    if (region_of) {
      v.kind = PointVerdict::Kind::unverified;
      v.exact = *region_of;
      v.center_error = distance(region_of->center, k.center);
      v.radius_error = std::abs(region_of->radius - k.radius);
      v.detail = "in the region the exact path left undecided around " + region_of->id;
    }
    report.points.push_back(v);
  }
  if (without_feet) report.skipped.push_back("feet: " + std::to_string(without_feet) + " matched candidate points list none");

  // Topology under the matching.
  if (!every_type) {
    report.skipped.push_back("topology: only some types are checked");
  } else if (candidate.edges.empty()) {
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
    // The exact edges add_medial_edges gives are the walk's, in its order: a region's two points joined by two
    // edges (around a hole) have each its own samples. Edges from elsewhere are found by their points.
    std::map<std::pair<std::string, std::string>, const MedialEdge*> by_points;
    for (const auto& e : exact.edges) by_points[edge_key(e.from, e.to)] = &e;
    const bool in_walk_order =
        exact.edges.size() == topology.edges.size() &&
        std::equal(exact.edges.begin(), exact.edges.end(), topology.edges.begin(), [&](const MedialEdge& e, const TourEdge& t) {
          return edge_key(e.from, e.to) == edge_key(exact.points[t.from].id, exact.points[t.to].id);
        });
    // Each exact edge takes a candidate edge between the same (matched) points, the closest one when several are.
    std::vector<char> used(candidate.edges.size(), false);
    std::map<std::string, int> want_degree, have_degree;
    std::size_t unsampled = 0;
    for (std::size_t t = 0; t < topology.edges.size(); ++t) {
      const TourEdge& te = topology.edges[t];
      const std::string& from = exact.points[te.from].id;
      const std::string& to = exact.points[te.to].id;
      ++want_degree[from];
      ++want_degree[to];
      const auto key = edge_key(from, to);
      const auto found = by_points.find(key);
      const MedialEdge* sampled = in_walk_order ? &exact.edges[t] : found == by_points.end() ? nullptr : found->second;
      EdgeVerdict v;
      v.exact = key;
      int best = -1;
      EdgeDistance best_distance;
      for (std::size_t c = 0; c < candidate.edges.size(); ++c) {
        const auto& k = candidate.edges[c];
        if (used[c] || edge_key(exact_name(k.from), exact_name(k.to)) != key) continue;
        EdgeDistance d;
        if (sampled && sampled->samples.size() >= 2 && k.samples.size() >= 2) d = edge_distance(sampled->samples, k.samples);
        if (best < 0 || (d.compared && d.excess < best_distance.excess)) {
          best = static_cast<int>(c);
          best_distance = d;
        }
      }
      if (best < 0) {
        v.kind = EdgeVerdict::Kind::missing;
        v.detail = "no candidate edge between the candidate points matched to " + from + " and " + to;
      } else {
        used[best] = true;
        v.candidate = {candidate.edges[best].from, candidate.edges[best].to};
        if (!best_distance.compared) {
          ++unsampled;
        } else {
          v.distance = best_distance.excess;
          v.hausdorff = best_distance.hausdorff;
          v.worst_at = best_distance.worst_at;
          if (best_distance.excess > tol) {
            v.kind = EdgeVerdict::Kind::geometry_error;
            v.detail = "the polylines are " + number(best_distance.excess) + " apart beyond their chord error near (" +
                       number(v.worst_at[0]) + ", " + number(v.worst_at[1]) + ")";
          }
          // A region's edge sweeps one arc on each of two curves: the candidate's feet must run on the same two.
          const auto& ke = candidate.edges[best].curves;
          const auto& ee = sampled->curves;
          if (!options.hole_periods.empty() && std::minmax(ke[0], ke[1]) != std::minmax(ee[0], ee[1])) {
            v.kind = EdgeVerdict::Kind::geometry_error;
            v.detail += (v.detail.empty() ? "" : "; ") + std::string("feet on curves ") + std::to_string(ke[0]) +
                        " and " + std::to_string(ke[1]) + ", exact " + std::to_string(ee[0]) + " and " +
                        std::to_string(ee[1]);
          }
        }
      }
      report.edges.push_back(v);
    }
    for (std::size_t c = 0; c < candidate.edges.size(); ++c) {
      const auto& k = candidate.edges[c];
      ++have_degree[exact_name(k.from)];
      ++have_degree[exact_name(k.to)];
      if (used[c]) continue;
      EdgeVerdict v;
      v.kind = EdgeVerdict::Kind::extra;
      v.candidate = {k.from, k.to};
      v.detail = "between " + exact_name(k.from) + " and " + exact_name(k.to) + ": no such exact edge";
      report.edges.push_back(v);
    }
    if (unsampled)
      report.skipped.push_back("edge geometry: " + std::to_string(unsampled) +
                               " matched edges lack samples on the candidate's or the exact side");
    std::set<std::string> names;
    for (const auto& [n, d] : want_degree) names.insert(n);
    for (const auto& [n, d] : have_degree) names.insert(n);
    for (const auto& n : names)
      if (want_degree[n] != have_degree[n])
        report.degree_differences.push_back(n + ": degree " + std::to_string(have_degree[n]) + ", exact " +
                                            std::to_string(want_degree[n]));
  }

  report.agree = report.degree_differences.empty() &&
                 std::none_of(report.edges.begin(), report.edges.end(), [](const auto& e) { return e.disagrees(); }) &&
                 std::none_of(report.points.begin(), report.points.end(), [](const auto& v) { return v.disagrees(); });
  return report;
}

namespace {

nlohmann::ordered_json location(const TransitionPoint& p, bool region) {
  nlohmann::ordered_json j;
  j["id"] = p.id;
  j["type"] = to_string(p.type);
  j["center"] = {p.center[0], p.center[1]};
  j["radius"] = p.radius;
  j["feet"] = nlohmann::ordered_json::array();
  for (const auto& f : p.feet) {
    nlohmann::ordered_json foot;
    if (region) foot["curve"] = f.curve;
    foot["u"] = f.u;
    foot["point"] = {f.point[0], f.point[1]};
    j["feet"].push_back(foot);
  }
  return j;
}

}  // namespace

std::string report_json_text(const CheckReport& r) {
  nlohmann::ordered_json j;
  j["schema"] = "gsm.check/1";
  j["agree"] = r.agree;
  j["tolerance"] = r.tolerance;
  j["parameter_tolerance"] = r.parameter_tolerance;
  const bool region = !r.hole_parameter_tolerances.empty();
  if (region) j["hole_parameter_tolerances"] = r.hole_parameter_tolerances;
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& v : r.points) {
    nlohmann::ordered_json p;
    p["verdict"] = to_string(v.kind);
    p["disagrees"] = v.disagrees();
    if (v.exact) p["exact"] = location(*v.exact, region);
    if (v.candidate) p["candidate"] = location(*v.candidate, region);
    if (v.exact && v.candidate) {
      p["center_error"] = v.center_error;
      p["radius_error"] = v.radius_error;
    }
    if (v.foot_point_error) p["foot_point_error"] = *v.foot_point_error;
    if (v.foot_parameter_error) p["foot_parameter_error"] = *v.foot_parameter_error;
    if (!v.detail.empty()) p["detail"] = v.detail;
    j["points"].push_back(p);
  }
  j["edges"] = nlohmann::ordered_json::array();
  for (const auto& v : r.edges) {
    nlohmann::ordered_json e;
    e["verdict"] = to_string(v.kind);
    e["disagrees"] = v.disagrees();
    if (v.exact) e["exact"] = {v.exact->first, v.exact->second};
    if (v.candidate) e["candidate"] = {v.candidate->first, v.candidate->second};
    if (v.distance) {
      e["distance"] = *v.distance;
      e["hausdorff"] = *v.hausdorff;
      e["worst_at"] = {v.worst_at[0], v.worst_at[1]};
    }
    if (!v.detail.empty()) e["detail"] = v.detail;
    j["edges"].push_back(e);
  }
  j["degree_differences"] = r.degree_differences;
  j["skipped"] = r.skipped;
  if (!r.topology_note.empty()) j["topology_note"] = r.topology_note;
  return j.dump(1) + "\n";
}

std::string report_summary(const CheckReport& r) {
  std::ostringstream s;
  s.precision(3);
  int certified = 0, degenerate = 0, candidates = 0;
  std::map<PointVerdict::Kind, int> count;
  double worst = -1;
  std::string worst_id;
  for (const auto& v : r.points) {
    ++count[v.kind];
    if (v.kind == PointVerdict::Kind::degenerate) ++degenerate;
    else if (v.exact && v.kind != PointVerdict::Kind::unverified) ++certified;
    if (v.candidate) ++candidates;
    if (v.kind == PointVerdict::Kind::matched && v.center_error > worst) {
      worst = v.center_error;
      worst_id = v.exact->id;
    }
    if (!v.disagrees()) continue;
    s << "  " << to_string(v.kind);
    if (v.exact) s << " exact " << v.exact->id;
    if (v.candidate) s << " candidate " << v.candidate->id;
    if (v.kind == PointVerdict::Kind::missing) s << " (" << where(*v.exact) << ")";
    if (v.kind == PointVerdict::Kind::extra) s << " (" << where(*v.candidate) << ")";
    if (!v.detail.empty()) s << ": " << v.detail;
    s << "\n";
  }
  for (const auto& v : r.points)
    if (v.kind == PointVerdict::Kind::unverified)
      s << "  unverified candidate " << v.candidate->id << " (" << where(*v.candidate) << "): " << v.detail << "\n";
  for (const auto& e : r.edges) {
    if (!e.disagrees()) continue;
    s << "  " << to_string(e.kind) << " edge";
    if (e.exact) s << " exact " << e.exact->first << " - " << e.exact->second;
    if (e.candidate) s << " candidate " << e.candidate->first << " - " << e.candidate->second;
    s << ": " << e.detail << "\n";
  }
  for (const auto& d : r.degree_differences) s << "  " << d << "\n";
  for (const auto& k : r.skipped) s << "  skipped " << k << "\n";
  if (!r.topology_note.empty()) s << "  " << r.topology_note << "\n";
  std::ostringstream head;
  head.precision(3);
  head << (r.agree ? "agree" : "disagree") << ": exact: " << certified << " certified, " << degenerate
       << " degenerate; " << count[PointVerdict::Kind::matched] << " matched, " << count[PointVerdict::Kind::missing]
       << " missing";
  for (auto k : {PointVerdict::Kind::wrong_type, PointVerdict::Kind::wrong_kind, PointVerdict::Kind::wrong_role,
                 PointVerdict::Kind::radius_error, PointVerdict::Kind::feet_error})
    if (count[k]) head << ", " << count[k] << " " << to_string(k);
  head << "; candidate: " << candidates << " points, " << count[PointVerdict::Kind::extra] << " extra, "
       << count[PointVerdict::Kind::unverified] << " unverified";
  if (worst >= 0) head << "; worst center error " << worst << " (" << worst_id << ")";
  head << "; T " << r.tolerance << "\n";
  return head.str() + s.str();
}

namespace {

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

struct TestCase {
  std::string classname, name;
  enum { passed, failed, skipped } outcome = passed;
  std::string message, text;
};

}  // namespace

std::string report_junit_xml(const CheckReport& r) {
  std::vector<TestCase> cases;
  for (const auto& v : r.points) {
    TestCase t;
    const bool exact_side = v.exact && v.kind != PointVerdict::Kind::unverified && v.kind != PointVerdict::Kind::extra;
    t.classname = exact_side ? "gsm.check.exact_points" : "gsm.check.candidate_points";
    t.name = exact_side ? v.exact->id + " " + to_string(v.exact->type) : v.candidate->id + " " + to_string(v.candidate->type);
    t.message = to_string(v.kind);
    if (v.kind == PointVerdict::Kind::missing) t.text = "exact " + where(*v.exact);
    else if (v.kind == PointVerdict::Kind::extra) t.text = "candidate " + where(*v.candidate);
    if (!v.detail.empty()) t.text += (t.text.empty() ? "" : ": ") + v.detail;
    if (v.disagrees()) t.outcome = TestCase::failed;
    else if (v.kind != PointVerdict::Kind::matched) t.outcome = TestCase::skipped;
    else t.text = "center error " + number(v.center_error) + ", radius error " + number(v.radius_error);
    cases.push_back(t);
  }
  for (const auto& e : r.edges) {
    TestCase t;
    t.classname = "gsm.check.edges";
    t.name = e.exact ? "exact " + e.exact->first + " - " + e.exact->second
                     : "candidate " + e.candidate->first + " - " + e.candidate->second;
    t.message = to_string(e.kind);
    t.text = e.detail;
    if (e.disagrees()) t.outcome = TestCase::failed;
    else if (e.distance) t.text = "distance " + number(*e.distance);
    cases.push_back(t);
  }
  if (!r.degree_differences.empty()) {
    TestCase t{"gsm.check.topology", "degrees", TestCase::failed, "degree_difference", ""};
    for (const auto& d : r.degree_differences) t.text += (t.text.empty() ? "" : "; ") + d;
    cases.push_back(t);
  }
  const auto count = [&](auto outcome) {
    return std::count_if(cases.begin(), cases.end(), [&](const TestCase& t) { return t.outcome == outcome; });
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"gsm check\" tests=\""
    << cases.size() << "\" failures=\"" << count(TestCase::failed) << "\" errors=\"0\" skipped=\""
    << count(TestCase::skipped) << "\">\n";
  for (const auto& t : cases) {
    x << " <testcase classname=\"" << t.classname << "\" name=\"" << xml_escaped(t.name) << "\"";
    if (t.outcome == TestCase::passed && t.text.empty()) {
      x << "/>\n";
      continue;
    }
    x << ">";
    if (t.outcome == TestCase::failed)
      x << "<failure message=\"" << t.message << "\" type=\"" << t.message << "\">" << xml_escaped(t.text) << "</failure>";
    else if (t.outcome == TestCase::skipped)
      x << "<skipped message=\"" << xml_escaped(t.message + (t.text.empty() ? "" : ": " + t.text)) << "\"/>";
    else
      x << "<system-out>" << xml_escaped(t.text) << "</system-out>";
    x << "</testcase>\n";
  }
  x << "</testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace gsm
