// Checks a candidate result against the exact one through the installed library: exit 0 when the bundled
// candidate agrees and the same candidate with its first point moved away is caught.
#include <cstdio>

#include "reference/checker/checker.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/json_exact.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer CURVE.json CANDIDATE.json\n");
    return 2;
  }
  const gsm::LoadedCurve curve = gsm::load_curve_file(argv[1]);
  gsm::MedialResult candidate = gsm::medial_result_from_json_text(gsm::read_text_file(argv[2]), argv[2]);
  const gsm::MedialResult exact = gsm::solve_exact(curve);
  gsm::CheckOptions options;
  options.period = gsm::to_double(curve.exact.period());
  const gsm::TourTopology topology = gsm::tour_topology(exact, curve.exact.period());
  const bool agrees = gsm::check_candidate(exact, topology, candidate, options).agree;
  if (candidate.points.empty()) return 1;
  candidate.points.front().center[0] += 0.1 * curve.diagonal;
  const bool caught = !gsm::check_candidate(exact, topology, candidate, options).agree;
  std::printf("consumer: %zu exact points; candidate %s; moved point %s\n", exact.points.size(),
              agrees ? "agrees" : "DISAGREES", caught ? "caught" : "NOT caught");
  return agrees && caught ? 0 : 1;
}
