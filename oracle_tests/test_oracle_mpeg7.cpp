// Real silhouettes: MPEG-7 CE-Shape-1 contours fitted by a periodic cubic, then exact and fast transition points.
// Each shape is its own test: the five bundled in fixtures/shapes/mpeg7 always, the 400 of ../shared/shapes/mpeg7
// when that folder is present (the test "shared corpus present" says plainly when it is not).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "oracle_tests/corpus_cases.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/fit/shape_fit.hpp"

namespace {

using namespace gsm;
namespace fs = std::filesystem;

const fs::path bundled = fs::path(GSM_FIXTURES) / "shapes" / "mpeg7";
const fs::path shared = fs::path(GSM_SHARED) / "shapes" / "mpeg7";

void run_shape(const fs::path& file) {
  INFO("shape " << file.string());
  const fit::FitResult fitted = fit_shape(file.string()).fit.outer;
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
