#pragma once
// Regions with holes: every boundary loop fitted by the periodic fit, and the fitted curves checked (in doubles)
// to be laid out as a region: simple, pairwise disjoint, every hole inside the outer curve and outside the others.
// The exact certification of a written region is the gsm.region/1 loader's (reference/input).
#include <string>
#include <vector>

#include "robust/fit/periodic_fit.hpp"

namespace gsm::fit {

// What is wrong with loops[0] (the outer boundary) and loops[1..] (holes) as a region, or "" when nothing: a loop
// crossing itself, two loops crossing, a hole outside the outer loop or inside another hole. Decided on the
// closed polygons in doubles: proper crossings of their edges, then one vertex of each hole for containment (with
// no crossings, one vertex decides the whole loop). `names[k]` names loops[k] in the answer.
std::string region_layout_problem(const std::vector<std::vector<Vec2>>& loops, const std::vector<std::string>& names);

struct RegionFit {
  FitResult outer;               // counter-clockwise
  std::vector<FitResult> holes;  // clockwise (fitted counter-clockwise, then reversed)
  std::string problem;           // "" when every fit converged and the curves are laid out as a region
};

// Fits loops[0] with `options` and every hole at the outer fit's absolute tolerance (one tolerance for the whole
// region), then checks the layout of the fitted curves on polygons of their samples with chords <= tolerance / 4.
// `names[k]` names loops[k] in `problem`. Throws UnfittablePolyline as fit_periodic_cubic does (for a hole, its
// what() starts with the hole's name).
RegionFit fit_region(const std::vector<std::vector<Vec2>>& loops, const std::vector<std::string>& names,
                     const FitOptions& options);

// The gsm.region/1 document of a fit: {"schema":"gsm.region/1","outer":CURVE,"holes":[CURVE,...]}, each CURVE with
// the fields of gsm.curve/1 and its "fit_error"; outer counter-clockwise, holes clockwise.
std::string region_json_text(const RegionFit& region);
// That document, written atomically. IoError when it cannot be written.
void write_region_json(const std::string& path, const RegionFit& region);

}  // namespace gsm::fit
