// Real silhouettes: MPEG-7 CE-Shape-1 contours fitted by a periodic cubic, then exact and fast transition points;
// shapes with holes above gsm fit's area threshold also as regions, on both paths.
// Each shape is its own test: the five bundled in fixtures/shapes/mpeg7 always, the 400 of ../shared/shapes/mpeg7
// when that folder is present (the test "shared corpus present" says plainly when it is not).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "oracle_tests/corpus_cases.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "oracle_tests/region_compare.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/fit/region_fit.hpp"
#include "robust/fit/shape_fit.hpp"

namespace {

using namespace gsm;
namespace fs = std::filesystem;

const fs::path bundled = fs::path(GSM_FIXTURES) / "shapes" / "mpeg7";
const fs::path shared = fs::path(GSM_SHARED) / "shapes" / "mpeg7";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A shape whose kept holes make it a region: the region gsm fit would write, on the exact path. Every point is
// certified or degenerate with a reason; with none degenerate the graph has h independent cycles
// (#end - #junction = 2 - 2h), and every hole is touched by some maximal disk. The fast path agrees with it
// (check_region_fast_against_exact); both solvers' times are reported.
void run_region(const ShapeFit& shape, const fs::path& file) {
  const std::string origin = file.string() + " (region)";
  const LoadedRegion region = load_region(parse_json_text(fit::region_json_text(shape.fit), origin), origin);
  const auto exact_start = std::chrono::steady_clock::now();
  const MedialResult exact = solve_exact(region);
  const double exact_seconds = seconds_since(exact_start);
  const FastRegion fast_region = region.fast_view();
  const auto fast_start = std::chrono::steady_clock::now();
  const MedialResult fast = solve_fast(fast_region);
  const double fast_seconds = seconds_since(fast_start);
  const int holes = static_cast<int>(region.hole_count());
  int ends = 0, junctions = 0, degenerate = 0;
  std::vector<bool> touched(region.curves.size(), false);
  for (const auto& p : exact.points) {
    ends += p.type == PointType::end, junctions += p.type == PointType::junction;
    if (p.status == Status::degenerate) {
      ++degenerate;
      CHECK_MESSAGE(!p.reason.empty(), "a degenerate point without a reason");
    }
    for (const auto& f : p.feet) touched.at(static_cast<std::size_t>(f.curve)) = true;
  }
  MESSAGE(file.filename().string() << ": region with " << holes << " holes: " << ends << " end, " << junctions
                                   << " junctions, " << exact.points.size() << " points, " << degenerate << " degenerate");
  if (degenerate == 0) CHECK(ends - junctions == 2 - 2 * holes);
  for (std::size_t k = 0; k < touched.size(); ++k) CHECK_MESSAGE(touched[k], "no maximal disk touches curve " << k);
  const oracle::RegionAgreement agreement = oracle::check_region_fast_against_exact(fast, exact);
  MESSAGE(file.filename().string() << ": region fast " << fast_seconds << " s, exact " << exact_seconds << " s; "
                                   << fast.points.size() << " fast points, worst centre " << agreement.center
                                   << ", foot " << agreement.foot << " x diagonal");
}

void run_shape(const fs::path& file) {
  INFO("shape " << file.string());
  const ShapeFit shape = fit_shape(file.string());
  if (!shape.fit.holes.empty()) run_region(shape, file);
  const fit::FitResult& fitted = shape.fit.outer;
  REQUIRE_MESSAGE(fitted.converged, "fit did not converge: max error " << fitted.max_error << " > " << fitted.tolerance);
  const LoadedCurve curve = load_curve(exact_copy(fitted.curve), file.string());
  const MedialResult exact = solve_exact(curve);
  const MedialResult fast = solve_fast(curve.fast_view());
  int counts[3] = {0, 0, 0}, degenerate = 0;
  for (const auto& p : exact.points) {
    ++counts[static_cast<int>(p.type)];
    if (p.status == Status::degenerate) {
      ++degenerate;
      MESSAGE(file.filename().string() << ": degenerate " << gsm::oracle::describe(p));
    }
  }
  MESSAGE(file.filename().string() << ": " << fitted.control_points << " spans, fit error " << fitted.max_error << "; "
                                   << counts[0] << " end, " << counts[1] << " distance-critical, " << counts[2]
                                   << " junctions, " << degenerate << " degenerate");
  gsm::oracle::check_fast_against_exact(fast, exact);
  gsm::oracle::check_tree_count(exact);
}

// Case names (CMake lists them): "shared corpus present" reports whether the full corpus is there; "bundled NAME"
// and "shared NAME" run fixtures/shapes/mpeg7/NAME.ctx and ../shared/shapes/mpeg7/NAME.ctx.
void run_case(const std::string& name) {
  if (name == "shared corpus present") {
    if (!fs::is_directory(shared))
      MESSAGE("../shared/shapes/mpeg7 is not present: only the bundled shapes of fixtures/shapes/mpeg7 were run");
    CHECK(fs::is_directory(bundled));
    return;
  }
  const bool is_bundled = name.rfind("bundled ", 0) == 0;
  const std::string stem = name.substr(name.find(' ') + 1);
  run_shape((is_bundled ? bundled : shared) / (stem + ".ctx"));
}

}  // namespace

#include "test_oracle_mpeg7.cases"
