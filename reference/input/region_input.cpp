#include "reference/input/region_input.hpp"

#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "reference/core/input_error.hpp"
#include "reference/input/region_checks.hpp"

namespace gsm {

namespace {

[[noreturn]] void refuse(const std::string& origin, const std::string& what) { throw InputError(origin + ": " + what); }

RationalCurve parse_member_curve(const JsonValue& v, const std::string& origin, const std::string& field) {
  if (!v.is_object()) refuse(origin, field + ": not a JSON object (expected a curve: degree, control_points, knots)");
  if (const JsonValue* schema = v.find("schema"))
    if (!schema->is_string() || schema->text != "gsm.curve/1")
      refuse(origin, field + ": schema: expected \"gsm.curve/1\" (or no schema), found " +
                         (schema->is_string() ? "\"" + schema->text + "\"" : "a non-string"));
  return parse_curve_fields(v, origin + ": " + field);
}

// The input parameter of curve `c` at a unit-frame parameter of its oriented curve, for messages.
std::string input_parameter_text(const LoadedCurve& c, double unit_u) {
  const double u = c.frame.parameter_to_input(unit_u);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", c.reversed ? to_double(c.reversal_sum) - u : u);
  return buf;
}

// An exact point of the curve off the horizontal lines of `other`'s spans, with the winding number of `other`
// around it (curves known to be disjoint: a ray along a horizontal span is the only way to get none).
int winding_around(const LoadedCurve& other, const LoadedCurve& curve, const std::string& origin,
                   const std::string& name) {
  for (std::size_t j = 0; j < curve.spans.size(); ++j)
    for (const Rational& s : {Rational(1, 2), Rational(1, 3), Rational(0)})
      if (const std::optional<int> w = winding_number(other.spans, point_on(curve.spans, j, s))) return *w;
  refuse(origin, name + ": cannot decide on which side of another curve it lies (every test ray runs along a span)");
}

}  // namespace

std::string LoadedRegion::curve_name(std::size_t k) {
  return k == 0 ? std::string("outer") : "holes[" + std::to_string(k - 1) + "]";
}

FastRegion LoadedRegion::fast_view() const {
  FastRegion f;
  f.origin = origin;
  for (const LoadedCurve& c : curves) f.curves.push_back(c.fast_view());
  return f;
}

LoadedRegion load_region(const JsonValue& doc, const std::string& origin) {
  if (!doc.is_object()) refuse(origin, "not a JSON object (expected a gsm.curve/1 or gsm.region/1 document)");
  LoadedRegion region;
  region.origin = origin;
  const JsonValue* schema = doc.find("schema");
  if (!schema || !schema->is_string() || schema->text != "gsm.region/1") {
    region.curves.push_back(load_curve(doc, origin));  // gsm.curve/1, or its own refusal of the schema
    return region;
  }
  region.region_schema = true;
  const JsonValue* outer = doc.find("outer");
  if (!outer) refuse(origin, "outer: missing (the outer boundary curve)");
  const JsonValue* holes = doc.find("holes");
  if (!holes) refuse(origin, "holes: missing (an array of curves; [] for none)");
  if (!holes->is_array()) refuse(origin, "holes: not an array");

  RationalCurve outer_input = parse_member_curve(*outer, origin, "outer");
  std::vector<RationalCurve> hole_inputs;
  for (std::size_t i = 0; i < holes->items.size(); ++i)
    hole_inputs.push_back(parse_member_curve(holes->items[i], origin, LoadedRegion::curve_name(i + 1)));

  const UnitFrame frame = UnitFrame::of(outer_input);
  region.curves.push_back(load_curve(std::move(outer_input), origin + ": outer", {frame.centre, frame.scale, false}));
  for (std::size_t i = 0; i < hole_inputs.size(); ++i)
    region.curves.push_back(
        load_curve(std::move(hole_inputs[i]), origin + ": " + LoadedRegion::curve_name(i + 1), {frame.centre, frame.scale, true}));

  // Certified disjointness of every pair, in the common unit frame; then sides by exact winding numbers (disjoint
  // closed curves: all of one lies on one side of the other).
  const std::size_t m = region.curves.size();
  for (std::size_t b = 1; b < m; ++b)
    for (std::size_t a = 0; a < b; ++a) {
      const LoadedCurve &ca = region.curves[a], &cb = region.curves[b];
      const Contact contact = find_contact(cb.unit_spans, ca.unit_spans);
      if (contact.kind == Contact::none) continue;
      const std::string what = contact.kind == Contact::crossing ? "intersects " : "touches or nearly touches ";
      const std::string other = a == 0 ? "the outer curve" : LoadedRegion::curve_name(a);
      refuse(origin, LoadedRegion::curve_name(b) + ": " + what + other + " near u = " + input_parameter_text(cb, contact.u_a) +
                         " (" + LoadedRegion::curve_name(b) + ") and u = " + input_parameter_text(ca, contact.u_b) + " (" +
                         LoadedRegion::curve_name(a) + ")");
    }
  for (std::size_t k = 1; k < m; ++k)
    if (winding_around(region.curves[0], region.curves[k], origin, LoadedRegion::curve_name(k)) == 0)
      refuse(origin, LoadedRegion::curve_name(k) + ": lies outside the outer curve (a hole must lie inside it)");
  for (std::size_t a = 1; a < m; ++a)
    for (std::size_t b = 1; b < m; ++b)
      if (a != b && winding_around(region.curves[b], region.curves[a], origin, LoadedRegion::curve_name(a)) != 0)
        refuse(origin, LoadedRegion::curve_name(a) + ": lies inside " + LoadedRegion::curve_name(b) + " (holes must not be nested)");
  return region;
}

namespace {

struct KeptRegion {
  std::string text;  // the file's text it was loaded from
  LoadedRegion region;
};
std::mutex kept_mutex;
std::map<std::string, KeptRegion>* kept = nullptr;  // by path, while a KeptRegions exists

}  // namespace

KeptRegions::KeptRegions() {
  std::lock_guard lock(kept_mutex);
  if (kept) throw std::logic_error("KeptRegions: one exists already");
  kept = new std::map<std::string, KeptRegion>;
}

KeptRegions::~KeptRegions() {
  std::lock_guard lock(kept_mutex);
  delete kept;
  kept = nullptr;
}

LoadedRegion load_region_file(const std::string& path) { return load_region_text(read_text_file(path), path); }

LoadedRegion load_region_text(const std::string& text, const std::string& path) {
  {
    std::lock_guard lock(kept_mutex);
    if (kept)
      if (const auto it = kept->find(path); it != kept->end() && it->second.text == text) {
        LoadedRegion region = std::move(it->second.region);
        kept->erase(it);
        return region;
      }
  }
  return load_region(parse_json_text(text, path), path);
}

void load_and_keep_region_file(const std::string& path) {
  std::string text = read_text_file(path);
  LoadedRegion region = load_region(parse_json_text(text, path), path);
  std::lock_guard lock(kept_mutex);
  if (kept) (*kept)[path] = {std::move(text), std::move(region)};
}

}  // namespace gsm
