#pragma once
// Registers one doctest test case per data item (corpus line, shape file) at start-up, so each item is its own
// ctest test. Fails loudly, with a test that fails, rather than silently registering no tests.
#include <doctest/doctest.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace gsm::testing {

constexpr std::size_t max_dynamic_cases = 512;

using CaseRunner = void (*)(std::size_t index);

namespace detail {
inline CaseRunner& runner() {
  static CaseRunner r = nullptr;
  return r;
}
template <std::size_t I>
void slot() {
  runner()(I);
}
template <std::size_t... I>
std::array<void (*)(), sizeof...(I)> make_slots(std::index_sequence<I...>) {
  return {&slot<I>...};
}
inline std::string& failure() {
  static std::string why;
  return why;
}
inline void fail_registration() { FAIL(failure()); }
}  // namespace detail

// `names` must outlive the test run. `empty_reason` is reported as a failing test when names is empty.
inline int register_cases(const std::vector<std::string>& names, CaseRunner run, const char* file,
                          const std::string& empty_reason) {
  static const auto slots = detail::make_slots(std::make_index_sequence<max_dynamic_cases>{});
  detail::runner() = run;
  if (names.empty() || names.size() > max_dynamic_cases) {
    detail::failure() = names.empty() ? empty_reason : "more cases than the " + std::to_string(max_dynamic_cases) + " slots";
    doctest::detail::regTest(doctest::detail::TestCase(detail::fail_registration, file, 1,
                                                       doctest_detail_test_suite_ns::getCurrentTestSuite()) *
                             "registration");
    return 0;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    doctest::detail::regTest(doctest::detail::TestCase(slots[i], file, static_cast<unsigned>(i + 1),
                                                       doctest_detail_test_suite_ns::getCurrentTestSuite()) *
                             names[i].c_str());
  return static_cast<int>(names.size());
}

}  // namespace gsm::testing
