// gsm bench CURVE... [--repeat N]: in-process median times of the fast and exact paths, tracing, the boundary
// walk and the checker (used by scripts/bench).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "reference/checker/checker.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/topology/medial_topology.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "robust/cli/command.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/medial/medial_trace.hpp"

namespace {

template <class F>
double median_ms(int repeat, F&& run) {
  std::vector<double> times;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

struct BenchArgs {
  std::vector<std::string> curves;
  int repeat = 9;
};

gsm::cli::Action setup_bench(CLI::App& sub) {
  auto args = std::make_shared<BenchArgs>();
  sub.add_option("curves", args->curves, "curves in gsm.curve/1")->required();
  sub.add_option("--repeat", args->repeat, "runs per curve and path (the median is printed)")->check(CLI::Range(1, 1000));
  return [args]() {
    std::printf("%-40s %5s %6s %9s %9s %9s %9s %9s\n", "curve", "spans", "points", "fast ms", "exact ms", "trace ms",
                "walk ms", "check ms");
    for (const auto& path : args->curves) {
      const gsm::LoadedCurve curve = gsm::load_curve_file(path);
      const gsm::FastCurve fast_curve = curve.fast_view();
      gsm::MedialResult fast, exact;
      const double fast_ms = median_ms(args->repeat, [&] { fast = gsm::solve_fast(fast_curve); });
      const double exact_ms = median_ms(args->repeat, [&] { exact = gsm::solve_exact(curve); });
      const double trace_ms = median_ms(args->repeat, [&] {
        gsm::MedialResult traced = fast;
        gsm::trace_medial_edges(fast_curve, traced);
      });
      gsm::TourTopology walk;
      const double walk_ms = median_ms(args->repeat, [&] { walk = gsm::tour_topology(exact, curve.exact.period()); });
      gsm::trace_medial_edges(fast_curve, fast);
      // The checker's own work, the exact solve it starts with excluded (that is the exact column).
      gsm::CheckOptions check_options;
      check_options.period = gsm::to_double(curve.exact.period());
      const double check_ms = median_ms(args->repeat, [&] { gsm::check_candidate(exact, walk, fast, check_options); });
      const std::string name = path.substr(path.find_last_of('/') + 1);
      std::printf("%-40s %5zu %6zu %9.3f %9.1f %9.3f %9.3f %9.3f\n", name.c_str(), curve.spans.size(),
                  exact.points.size(), fast_ms, exact_ms, trace_ms, walk_ms, check_ms);
    }
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(bench, "Median run times of the fast and exact paths per curve", setup_bench);
