#pragma once
// One doctest test case per data item (corpus line, shape file, mesh), so each item is its own ctest test. CMake
// lists the items at configure time (again whenever a list file or folder changes) into SUITE.cases, one
// GSM_CASE("name") line each, or one GSM_NO_CASES("why") line when it found none; a suite defines
//   void run_case(const std::string& name);
// and includes this header, then "SUITE.cases". A missing corpus is a failing test, never zero tests.
#include <doctest/doctest.h>

#include <string>

#define GSM_CASE(name) \
  TEST_CASE(name) { run_case(name); }
#define GSM_NO_CASES(why) \
  TEST_CASE("corpus present") { FAIL(why); }
