// The curve corpus (fixtures/curves/corpus.txt), each case registered as its own test: exact result against its
// golden file, the shape's own expectations and dense sampling, fast path against exact path.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "oracle_tests/corpus_cases.hpp"
#include "oracle_tests/disk_sampling.hpp"
#include "oracle_tests/oracle_compare.hpp"
#include "reference/checker/checker.hpp"
#include "reference/input/curve_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "robust/medial/fast_medial.hpp"
#include "robust/cli/medial_edges.hpp"

namespace {

using namespace gsm;

struct CorpusCase {
  std::string name, exercises, expectations;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The corpus line of one case: "name | what it exercises | expectations".
CorpusCase corpus_case(const std::string& wanted) {
  std::ifstream in(std::string(GSM_FIXTURES) + "/curves/corpus.txt");
  for (std::string line; std::getline(in, line);) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, exercises, expectations;
    std::getline(fields, name, '|');
    std::getline(fields, exercises, '|');
    std::getline(fields, expectations);
    if (trim(name) == wanted) return {trim(name), trim(exercises), trim(expectations)};
  }
  FAIL("fixtures/curves/corpus.txt has no case " << wanted);
  return {};
}

void check_expectations(const MedialResult& r, const std::string& expectations) {
  std::map<std::string, int> count{{"end", 0}, {"junction", 0}, {"source", 0}, {"sink", 0}, {"degenerate", 0}};
  for (const auto& p : r.points) {
    count[to_string(p.type) == std::string("distance_critical") ? (p.role == Role::source ? "source" : "sink")
                                                                : to_string(p.type)]++;
    if (p.status == Status::degenerate) count["degenerate"]++;
  }
  std::istringstream words(expectations);
  for (std::string word; words >> word;) {
    if (word == "tree") {
      gsm::oracle::check_tree_count(r);
      continue;
    }
    if (word == "reversed") {
      CHECK(r.reversed);
      continue;
    }
    const bool at_least = word.find(">=") != std::string::npos;
    const auto op = word.find(at_least ? ">=" : "=");
    REQUIRE_MESSAGE(op != std::string::npos, "corpus expectation '" << word << "' is not NAME=N or NAME>=N");
    const std::string key = word.substr(0, op);
    REQUIRE_MESSAGE(count.count(key), "corpus expectation names unknown kind '" << key << "'");
    const int wanted = std::stoi(word.substr(op + (at_least ? 2 : 1)));
    INFO("expectation " << word);
    if (at_least) CHECK(count[key] >= wanted);
    else CHECK(count[key] == wanted);
  }
}

void run_case(const std::string& name) {
  const CorpusCase c = corpus_case(name);
  const std::string base = std::string(GSM_FIXTURES) + "/curves/" + c.name;
  INFO("case " << c.name << ": " << c.exercises);
  const LoadedCurve curve = load_curve_file(base + ".curve.json");
  const MedialResult exact = solve_exact(curve);
  for (const auto& p : exact.points)
    if (p.status == Status::degenerate) MESSAGE(c.name << ": degenerate " << gsm::oracle::describe(p));
  check_expectations(exact, c.expectations);
  gsm::oracle::check_certified_disks_by_sampling(curve, exact);
  const MedialResult golden =
      medial_result_from_json_text(gsm::oracle::read_file(base + ".expected.json"), base + ".expected.json");
  gsm::oracle::check_against_golden(exact, golden);
  if (curve.frame.offset_ratio() > max_fast_offset_ratio) {  // doubles cannot resolve its points in place
    CHECK_THROWS_AS(solve_fast(curve.fast_view()), InputError);
    return;
  }
  MedialResult fast = solve_fast(curve.fast_view());
  gsm::oracle::check_fast_against_exact(fast, exact);
  // What a user of gsm check sees: the fast result with its edges agrees (points in degenerate regions unverified,
  // not failed; edges compared in geometry when the exact topology exists, as gsm check does).
  const TourTopology topology = tour_topology(exact, curve.exact.period());
  MedialResult exact_with_edges = exact;
  if (topology.valid) add_medial_edges(curve, exact_with_edges);
  add_medial_edges(curve, fast);
  CheckOptions options;
  options.period = to_double(curve.exact.period());
  const CheckReport report = check_candidate(exact_with_edges, topology, fast, options);
  CHECK_MESSAGE(report.agree, report_summary(report));
}

}  // namespace

#include "test_oracle_corpus.cases"
