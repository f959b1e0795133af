// The curve corpus (fixtures/curves/corpus.txt), each case registered as its own test: exact result against its
// golden file and the shape's own expectations, fast path against exact path.
#include <doctest/doctest.h>

#include <array>
#include <map>
#include <sstream>
#include <utility>

#include "oracle_tests/oracle_compare.hpp"
#include "reference/curve_input.hpp"
#include "reference/exact_medial.hpp"
#include "robust/fast_medial.hpp"

namespace {

using namespace gsm;

struct CorpusCase {
  std::string name, exercises, expectations;
};

std::vector<CorpusCase>& corpus() {
  static std::vector<CorpusCase> cases;
  return cases;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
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

void run_case(std::size_t index) {
  const CorpusCase& c = corpus().at(index);
  const std::string base = std::string(GSM_FIXTURES) + "/curves/" + c.name;
  INFO("case " << c.name << ": " << c.exercises);
  const LoadedCurve curve = load_curve_file(base + ".curve.json");
  const MedialResult exact = solve_exact(curve);
  for (const auto& p : exact.points)
    if (p.status == Status::degenerate) MESSAGE(c.name << ": degenerate " << gsm::oracle::describe(p));
  check_expectations(exact, c.expectations);
  const MedialResult golden =
      medial_result_from_json_text(gsm::oracle::read_file(base + ".expected.json"), base + ".expected.json");
  gsm::oracle::check_against_golden(exact, golden);
  const MedialResult fast = solve_fast(curve);
  gsm::oracle::check_fast_against_exact(fast, exact);
}

// doctest takes plain function pointers: one instantiation per corpus slot.
constexpr std::size_t max_cases = 64;
template <std::size_t I>
void run_slot() {
  run_case(I);
}
template <std::size_t... I>
constexpr std::array<void (*)(), sizeof...(I)> make_slots(std::index_sequence<I...>) {
  return {&run_slot<I>...};
}

void corpus_is_missing() { FAIL("fixtures/curves/corpus.txt is missing, empty or too long: no corpus case ran"); }

int register_corpus() {
  std::ifstream in(std::string(GSM_FIXTURES) + "/curves/corpus.txt");
  for (std::string line; std::getline(in, line);) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, exercises, expectations;
    std::getline(fields, name, '|');
    std::getline(fields, exercises, '|');
    std::getline(fields, expectations);
    corpus().push_back({trim(name), trim(exercises), trim(expectations)});
  }
  static const auto slots = make_slots(std::make_index_sequence<max_cases>{});
  // Fail loudly rather than silently registering no tests.
  if (corpus().empty() || corpus().size() > max_cases) {
    doctest::detail::regTest(doctest::detail::TestCase(corpus_is_missing, __FILE__, 1, doctest_detail_test_suite_ns::getCurrentTestSuite()) * "corpus");
    return 0;
  }
  for (std::size_t i = 0; i < corpus().size(); ++i)
    doctest::detail::regTest(doctest::detail::TestCase(slots[i], __FILE__, static_cast<unsigned>(i + 1),
                                                       doctest_detail_test_suite_ns::getCurrentTestSuite()) *
                             corpus()[i].name.c_str());
  return static_cast<int>(corpus().size());
}

const int registered_cases = register_corpus();

}  // namespace
