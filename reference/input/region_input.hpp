#pragma once
// Reading and validating gsm.region/1: {"schema":"gsm.region/1","outer":CURVE,"holes":[CURVE,...]}, each CURVE
// with the fields of gsm.curve/1 ("schema" optional there). A gsm.curve/1 document is the region of one curve.
// Every refusal is an InputError naming the file and the curve (outer, holes[i]) with the field or value.
#include <string>
#include <vector>

#include "reference/input/curve_input.hpp"

namespace gsm {

struct LoadedRegion {
  std::string origin;       // file name, for messages
  bool region_schema = false;  // the input was gsm.region/1 (else one gsm.curve/1 curve)
  // curves[0]: the outer curve, counter-clockwise; curves[1 + i]: holes[i], clockwise; each `reversed` when its
  // input ran the other way. All in one unit frame: the outer curve's centre and scale (each keeps its own knot
  // map), so the region on the left of every curve is one shape in one frame.
  std::vector<LoadedCurve> curves;

  const LoadedCurve& outer() const { return curves.front(); }
  std::size_t hole_count() const { return curves.size() - 1; }
  // Its doubles, every curve in the shared unit frame: what the fast path is handed.
  FastRegion fast_view() const;
  // "outer" or "holes[i]" for curve index k, as messages and the result name it.
  static std::string curve_name(std::size_t k);
};

// Each curve as load_curve checks it (zero speed, zero area, simplicity), then, certified: no two curves meet,
// every hole lies inside the outer curve and outside every other hole.
LoadedRegion load_region(const JsonValue& document, const std::string& origin);
// gsm.region/1, or gsm.curve/1 as a region without holes (loaded exactly as load_curve_file does). While a
// KeptRegions exists, a region load_and_keep_region_file kept for `path` is handed over instead when the file still
// holds the text it was loaded from.
LoadedRegion load_region_file(const std::string& path);
// load_region_file on `text`, read from `path` already.
LoadedRegion load_region_text(const std::string& text, const std::string& path);

// Regions loaded once and handed to the next load of the same file in the same process: gsm run's slicing loads
// every curve it writes to check it, and its sweep loads each one again (about a fifth of the sweep's mid-structure
// time on rockerarm). The loader is a function of the file's text, so the region handed over is the one a fresh
// load would give. One at a time; its methods and the loads are thread-safe.
class KeptRegions {
 public:
  KeptRegions();
  ~KeptRegions();
  KeptRegions(const KeptRegions&) = delete;
  KeptRegions& operator=(const KeptRegions&) = delete;
};
// load_region_file, keeping the region for the next load_region_file of `path` while a KeptRegions exists.
void load_and_keep_region_file(const std::string& path);

}  // namespace gsm
