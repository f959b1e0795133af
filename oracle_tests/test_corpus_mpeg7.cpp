// Real silhouettes: MPEG-7 CE-Shape-1 contours fitted by a periodic cubic, then exact and fast transition points.
// Each shape is its own test: the five bundled in fixtures/shapes/mpeg7 always, the 400 of ../shared/shapes/mpeg7
// when that folder is present (the test "shared corpus present" says plainly when it is not).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "oracle_tests/dynamic_cases.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "reference/curve_input.hpp"
#include "reference/exact_medial.hpp"
#include "robust/fast_medial.hpp"
#include "robust/shape_fit.hpp"

namespace {

using namespace gsm;
namespace fs = std::filesystem;

const fs::path bundled = fs::path(GSM_FIXTURES) / "shapes" / "mpeg7";
const fs::path shared = fs::path(GSM_SHARED) / "shapes" / "mpeg7";

std::vector<fs::path>& shape_files() {
  static std::vector<fs::path> files;
  return files;
}
std::vector<std::string>& case_names() {
  static std::vector<std::string> names;
  return names;
}

RationalCurve exact_copy(const BSplineCurve<double>& c) {
  RationalCurve r;
  r.degree = c.degree;
  for (const auto& p : c.control_points) r.control_points.push_back({Rational(p[0]), Rational(p[1])});
  for (double t : c.knots) r.knots.push_back(Rational(t));
  return r;
}

void run_shape(std::size_t index) {
  if (index == 0) {
    // The first case reports whether the full corpus is there.
    if (!fs::is_directory(shared))
      MESSAGE("../shared/shapes/mpeg7 is not present: only the bundled shapes of fixtures/shapes/mpeg7 were run");
    CHECK(fs::is_directory(bundled));
    return;
  }
  const fs::path& file = shape_files().at(index - 1);
  INFO("shape " << file.string());
  const fit::FitResult fitted = fit_shape(file.string()).fit;
  REQUIRE_MESSAGE(fitted.converged, "fit did not converge: max error " << fitted.max_error << " > " << fitted.tolerance);
  const LoadedCurve curve = load_curve(exact_copy(fitted.curve), file.string());
  const MedialResult exact = solve_exact(curve);
  const MedialResult fast = solve_fast(curve);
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

int register_shapes() {
  std::vector<fs::path> found;
  for (const fs::path& dir : {bundled, shared}) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().extension() == ".ctx") found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  case_names().push_back("shared corpus present");
  for (const auto& f : found) {
    shape_files().push_back(f);
    case_names().push_back((f.parent_path() == bundled ? "bundled " : "shared ") + f.stem().string());
  }
  if (found.empty()) case_names().clear();
  return gsm::testing::register_cases(case_names(), run_shape, __FILE__, "no .ctx shape found in fixtures/shapes/mpeg7");
}

const int registered_shapes = register_shapes();

}  // namespace
