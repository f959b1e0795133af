// gsm bench CURVE... [--repeat N]: in-process median times of the fast and exact paths (used by scripts/bench).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "reference/curve_input.hpp"
#include "reference/exact_medial.hpp"
#include "robust/cli/command.hpp"
#include "robust/fast_medial.hpp"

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
    std::printf("%-44s %6s %6s %12s %12s\n", "curve", "spans", "points", "fast ms", "exact ms");
    for (const auto& path : args->curves) {
      const gsm::LoadedCurve curve = gsm::load_curve_file(path);
      std::size_t points = 0;
      const double fast = median_ms(args->repeat, [&] { points = gsm::solve_fast(curve).points.size(); });
      const double exact = median_ms(args->repeat, [&] { gsm::solve_exact(curve); });
      const std::string name = path.substr(path.find_last_of('/') + 1);
      std::printf("%-44s %6zu %6zu %12.3f %12.1f\n", name.c_str(), curve.spans.size(), points, fast, exact);
    }
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(bench, "Median run times of the fast and exact paths per curve", setup_bench);
