#include "reference/core/medial_result.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "reference/core/decimal_text.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"

namespace gsm {

const char* to_string(PointType t) {
  switch (t) {
    case PointType::end: return "end";
    case PointType::distance_critical: return "distance_critical";
    case PointType::junction: return "junction";
  }
  return "";
}
const char* to_string(EndKind k) { return k == EndKind::smooth ? "smooth" : "knot"; }
const char* to_string(Role r) { return r == Role::source ? "source" : "sink"; }
const char* to_string(Status s) {
  switch (s) {
    case Status::certified: return "certified";
    case Status::converged: return "converged";
    case Status::degenerate: return "degenerate";
  }
  return "";
}

void canonicalize(MedialResult& result) {
  auto key = [](const TransitionPoint& p) {
    std::vector<std::pair<int, double>> us;
    for (const auto& f : p.feet) us.push_back({f.curve, f.u});
    return std::make_tuple(static_cast<int>(p.type), us, p.center[0], p.center[1]);
  };
  for (auto& p : result.points)
    std::sort(p.feet.begin(), p.feet.end(),
              [](const Foot& a, const Foot& b) { return std::make_pair(a.curve, a.u) < std::make_pair(b.curve, b.u); });
  std::stable_sort(result.points.begin(), result.points.end(),
                   [&](const TransitionPoint& a, const TransitionPoint& b) { return key(a) < key(b); });
  int counts[3] = {0, 0, 0};
  const char prefix[3] = {'E', 'D', 'J'};
  for (auto& p : result.points) {
    const int t = static_cast<int>(p.type);
    p.id = prefix[t];  // then appended: GCC 12 warns falsely (-Wrestrict, bug 105329) on std::string&& + std::string&&
    p.id += std::to_string(counts[t]++);
  }
}

namespace {
using nlohmann::ordered_json;

ordered_json interval_json(const DecimalInterval& i) { return ordered_json::array({i.lo, i.hi}); }

ordered_json point_json(const TransitionPoint& p, bool region) {
  ordered_json j;
  j["id"] = p.id;
  j["type"] = to_string(p.type);
  if (p.kind) j["kind"] = to_string(*p.kind);
  if (p.role) j["role"] = to_string(*p.role);
  j["center"] = {p.center[0], p.center[1]};
  j["radius"] = p.radius;
  j["feet"] = ordered_json::array();
  for (const auto& f : p.feet) {
    ordered_json foot;
    if (region) foot["curve"] = f.curve;
    foot["u"] = f.u;
    foot["point"] = {f.point[0], f.point[1]};
    j["feet"].push_back(foot);
  }
  if (p.enclosure) {
    ordered_json e;
    // explicit arrays: nlohmann would read a braced list of [string, x] pairs as an object
    e["center"] = ordered_json::array({interval_json(p.enclosure->center[0]), interval_json(p.enclosure->center[1])});
    e["radius"] = interval_json(p.enclosure->radius);
    e["feet"] = ordered_json::array();
    for (const auto& f : p.enclosure->feet)
      e["feet"].push_back(
          {{"u", interval_json(f.u)}, {"point", ordered_json::array({interval_json(f.point[0]), interval_json(f.point[1])})}});
    j["enclosure"] = e;
  }
  j["status"] = to_string(p.status);
  if (p.status == Status::degenerate) j["reason"] = p.reason;
  if (p.approximate) j["approximate"] = true;
  return j;
}

[[noreturn]] void bad(const std::string& origin, const std::string& field, const std::string& what) {
  throw InputError(origin + ": " + field + ": " + what);
}

const nlohmann::ordered_json& require(const nlohmann::ordered_json& j, const char* key, const std::string& origin,
                              const std::string& where) {
  if (!j.is_object() || !j.contains(key)) bad(origin, where + key, "missing");
  return j.at(key);
}

double number(const nlohmann::ordered_json& j, const std::string& origin, const std::string& field) {
  if (!j.is_number()) bad(origin, field, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(origin, field, "not finite");
  return v;
}

Vec2 pair(const nlohmann::ordered_json& j, const std::string& origin, const std::string& field) {
  if (!j.is_array() || j.size() != 2) bad(origin, field, "not a pair [x, y]");
  return {number(j[0], origin, field + "[0]"), number(j[1], origin, field + "[1]")};
}

// An enclosure bound is a decimal string (the exact path rounds outward to decimals), lo <= hi.
DecimalInterval interval(const nlohmann::ordered_json& j, const std::string& origin, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_string() || !j[1].is_string())
    bad(origin, field, "not an interval [\"lo\", \"hi\"]");
  const DecimalInterval i{j[0].get<std::string>(), j[1].get<std::string>()};
  const auto lo = parse_decimal_text(i.lo), hi = parse_decimal_text(i.hi);
  if (!lo) bad(origin, field + "[0]", "\"" + i.lo + "\" is not a decimal number");
  if (!hi) bad(origin, field + "[1]", "\"" + i.hi + "\" is not a decimal number");
  if (compare_decimals(*lo, *hi) > 0) bad(origin, field, "lower bound " + i.lo + " above upper bound " + i.hi);
  return i;
}
}  // namespace

std::string to_json_text(const MedialResult& result) {
  ordered_json j;
  j["schema"] = "gsm.medial/1";
  j["mode"] = result.mode;
  j["reversed"] = result.reversed;
  if (!result.holes_reversed.empty()) j["holes_reversed"] = result.holes_reversed;
  j["diagonal"] = result.diagonal;
  if (!result.limits.empty()) {
    ordered_json limits = ordered_json::object();
    for (const auto& [name, value] : result.limits)
      if (value == std::floor(value) && std::fabs(value) < 1e15) limits[name] = static_cast<long long>(value);
      else limits[name] = value;
    j["limits"] = limits;
  }
  j["points"] = ordered_json::array();
  for (const auto& p : result.points) j["points"].push_back(point_json(p, !result.holes_reversed.empty()));
  if (!result.notes.empty()) j["notes"] = result.notes;
  if (!result.edges.empty()) {
    j["edges"] = ordered_json::array();
    for (const auto& e : result.edges) {
      ordered_json samples = ordered_json::array();
      for (const auto& s : e.samples) samples.push_back(s);
      ordered_json edge = {{"from", e.from}, {"to", e.to}};
      if (!result.holes_reversed.empty()) edge["curves"] = e.curves;
      edge["samples"] = samples;
      j["edges"].push_back(edge);
    }
  }
  return j.dump(1) + "\n";
}

MedialResult medial_result_from_json_text(const std::string& text, const std::string& origin) {
  check_json_depth(text, origin);
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(origin + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(origin + ": not a JSON object");
  const auto& schema = require(j, "schema", origin, "");
  if (!schema.is_string() || schema.get<std::string>() != "gsm.medial/1")
    bad(origin, "schema", "expected \"gsm.medial/1\", found " + schema.dump());
  MedialResult r;
  if (j.contains("mode")) {
    const auto m = j["mode"].is_string() ? j["mode"].get<std::string>() : "";
    if (m != "exact" && m != "fast" && m != "external")
      bad(origin, "mode", "expected \"exact\", \"fast\" or \"external\", found " + j["mode"].dump());
    r.mode = m;
  }
  if (j.contains("reversed")) {
    if (!j["reversed"].is_boolean()) bad(origin, "reversed", "not a boolean");
    r.reversed = j["reversed"].get<bool>();
  }
  if (j.contains("holes_reversed")) {
    if (!j["holes_reversed"].is_array()) bad(origin, "holes_reversed", "not an array");
    for (std::size_t k = 0; k < j["holes_reversed"].size(); ++k) {
      if (!j["holes_reversed"][k].is_boolean()) bad(origin, "holes_reversed[" + std::to_string(k) + "]", "not a boolean");
      r.holes_reversed.push_back(j["holes_reversed"][k].get<bool>());
    }
  }
  if (j.contains("diagonal")) r.diagonal = number(j["diagonal"], origin, "diagonal");
  if (j.contains("limits")) {
    if (!j["limits"].is_object()) bad(origin, "limits", "not an object of numbers");
    for (const auto& [name, value] : j["limits"].items()) r.limits.push_back({name, number(value, origin, "limits." + name)});
  }
  const auto& points = require(j, "points", origin, "");
  if (!points.is_array()) bad(origin, "points", "not an array");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "].";
    const auto& pj = points[i];
    if (!pj.is_object()) bad(origin, "points[" + std::to_string(i) + "]", "not an object");
    TransitionPoint p;
    if (pj.contains("id")) {
      if (!pj["id"].is_string()) bad(origin, where + "id", "not a string");
      p.id = pj["id"].get<std::string>();
    }
    const auto& type = require(pj, "type", origin, where);
    const std::string t = type.is_string() ? type.get<std::string>() : type.dump();
    if (t == "end") p.type = PointType::end;
    else if (t == "distance_critical") p.type = PointType::distance_critical;
    else if (t == "junction") p.type = PointType::junction;
    else bad(origin, where + "type", "unknown type " + type.dump());
    if (pj.contains("kind")) {
      if (p.type != PointType::end) bad(origin, where + "kind", "only end points have a kind");
      const auto k = pj["kind"].is_string() ? pj["kind"].get<std::string>() : "";
      if (k == "smooth") p.kind = EndKind::smooth;
      else if (k == "knot") p.kind = EndKind::knot;
      else bad(origin, where + "kind", "expected \"smooth\" or \"knot\", found " + pj["kind"].dump());
    }
    if (pj.contains("role")) {
      if (p.type != PointType::distance_critical) bad(origin, where + "role", "only distance_critical points have a role");
      const auto k = pj["role"].is_string() ? pj["role"].get<std::string>() : "";
      if (k == "source") p.role = Role::source;
      else if (k == "sink") p.role = Role::sink;
      else bad(origin, where + "role", "expected \"source\" or \"sink\", found " + pj["role"].dump());
    }
    p.center = pair(require(pj, "center", origin, where), origin, where + "center");
    p.radius = number(require(pj, "radius", origin, where), origin, where + "radius");
    if (pj.contains("feet")) {
      if (!pj["feet"].is_array()) bad(origin, where + "feet", "not an array");
      for (std::size_t k = 0; k < pj["feet"].size(); ++k) {
        const std::string fw = where + "feet[" + std::to_string(k) + "].";
        const auto& fj = pj["feet"][k];
        Foot f;
        if (fj.contains("curve")) {
          if (!fj["curve"].is_number_integer() || fj["curve"].get<long long>() < 0 ||
              fj["curve"].get<long long>() > static_cast<long long>(r.holes_reversed.size()))
            bad(origin, fw + "curve", "expected 0 (the outer curve) or 1 + i (holes[i]) of this region");
          f.curve = fj["curve"].get<int>();
        }
        f.u = number(require(fj, "u", origin, fw), origin, fw + "u");
        f.point = pair(require(fj, "point", origin, fw), origin, fw + "point");
        p.feet.push_back(f);
      }
    }
    if (pj.contains("enclosure")) {
      const auto& ej = pj["enclosure"];
      const std::string ew = where + "enclosure.";
      Enclosure e;
      const auto& c = require(ej, "center", origin, ew);
      if (!c.is_array() || c.size() != 2) bad(origin, ew + "center", "not a pair of intervals");
      e.center = {interval(c[0], origin, ew + "center[0]"), interval(c[1], origin, ew + "center[1]")};
      e.radius = interval(require(ej, "radius", origin, ew), origin, ew + "radius");
      if (ej.contains("feet") && !ej["feet"].is_array()) bad(origin, ew + "feet", "not an array");
      if (ej.contains("feet") && !ej["feet"].empty() && ej["feet"].size() != p.feet.size())
        bad(origin, ew + "feet", std::to_string(ej["feet"].size()) + " foot enclosures for " +
                                     std::to_string(p.feet.size()) + " feet");
      if (ej.contains("feet"))
        for (std::size_t k = 0; k < ej["feet"].size(); ++k) {
          const std::string fw = ew + "feet[" + std::to_string(k) + "].";
          const auto& fj = ej["feet"][k];
          FootEnclosure f;
          f.u = interval(require(fj, "u", origin, fw), origin, fw + "u");
          const auto& pt = require(fj, "point", origin, fw);
          if (!pt.is_array() || pt.size() != 2) bad(origin, fw + "point", "not a pair of intervals");
          f.point = {interval(pt[0], origin, fw + "point[0]"), interval(pt[1], origin, fw + "point[1]")};
          e.feet.push_back(f);
        }
      p.enclosure = e;
    }
    if (pj.contains("status")) {
      const auto s = pj["status"].is_string() ? pj["status"].get<std::string>() : "";
      if (s == "certified") p.status = Status::certified;
      else if (s == "converged") p.status = Status::converged;
      else if (s == "degenerate") p.status = Status::degenerate;
      else bad(origin, where + "status", "expected \"certified\", \"converged\" or \"degenerate\", found " + pj["status"].dump());
    }
    if (pj.contains("reason")) {
      if (!pj["reason"].is_string()) bad(origin, where + "reason", "not a string");
      p.reason = pj["reason"].get<std::string>();
    }
    for (std::size_t k = 0; k < i && !p.id.empty(); ++k)
      if (r.points[k].id == p.id)
        bad(origin, where + "id", "\"" + p.id + "\" repeats points[" + std::to_string(k) + "].id");
    if (pj.contains("approximate")) {
      if (!pj["approximate"].is_boolean()) bad(origin, where + "approximate", "not a boolean");
      p.approximate = pj["approximate"].get<bool>();
    }
    r.points.push_back(std::move(p));
  }
  if (j.contains("notes")) {
    if (!j["notes"].is_array()) bad(origin, "notes", "not an array of strings");
    for (std::size_t k = 0; k < j["notes"].size(); ++k) {
      if (!j["notes"][k].is_string()) bad(origin, "notes[" + std::to_string(k) + "]", "not a string");
      r.notes.push_back(j["notes"][k].get<std::string>());
    }
  }
  if (j.contains("edges")) {
    if (!j["edges"].is_array()) bad(origin, "edges", "not an array");
    for (std::size_t i = 0; i < j["edges"].size(); ++i) {
      const std::string where = "edges[" + std::to_string(i) + "].";
      const auto& ej = j["edges"][i];
      MedialEdge e;
      const auto& from = require(ej, "from", origin, where);
      const auto& to = require(ej, "to", origin, where);
      if (!from.is_string()) bad(origin, where + "from", "not a point id");
      if (!to.is_string()) bad(origin, where + "to", "not a point id");
      e.from = from.get<std::string>();
      e.to = to.get<std::string>();
      auto named = [&](const std::string& id) {
        return std::any_of(r.points.begin(), r.points.end(), [&](const TransitionPoint& p) { return p.id == id; });
      };
      if (!named(e.from)) bad(origin, where + "from", "no point has id \"" + e.from + "\"");
      if (!named(e.to)) bad(origin, where + "to", "no point has id \"" + e.to + "\"");
      if (ej.contains("curves")) {
        const auto& cj = ej["curves"];
        const auto curve_index = [&](const nlohmann::ordered_json& c) {
          return c.is_number_integer() && c.get<long long>() >= 0 &&
                 c.get<long long>() <= static_cast<long long>(r.holes_reversed.size());
        };
        if (!cj.is_array() || cj.size() != 2 || !curve_index(cj[0]) || !curve_index(cj[1]))
          bad(origin, where + "curves", "expected [c1, c2], the curves of u1 and u2: 0 (the outer curve) or 1 + i "
                                        "(holes[i]) of this region");
        e.curves = {cj[0].get<int>(), cj[1].get<int>()};
      } else if (!r.holes_reversed.empty() && ej.contains("samples") && !ej["samples"].empty()) {
        bad(origin, where + "curves", "missing: a region's sampled edge names the curves of u1 and u2");
      }
      if (ej.contains("samples")) {
        if (!ej["samples"].is_array()) bad(origin, where + "samples", "not an array");
        for (std::size_t k = 0; k < ej["samples"].size(); ++k) {
          const auto& sj = ej["samples"][k];
          const std::string sw = where + "samples[" + std::to_string(k) + "]";
          if (!sj.is_array() || sj.size() != 5) bad(origin, sw, "not [x, y, r, u1, u2]");
          std::array<double, 5> sample{};
          for (int c = 0; c < 5; ++c) sample[c] = number(sj[c], origin, sw + "[" + std::to_string(c) + "]");
          e.samples.push_back(sample);
        }
      }
      r.edges.push_back(std::move(e));
    }
  }
  return r;
}

}  // namespace gsm
