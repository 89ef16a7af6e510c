// Sample suite for the Unity reporter's own test: one passing, one failing
// and one skipped test case. check_unity_output.cmake runs it with
// --reporters=unity and checks every line of the output.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "unity_reporter.hpp"

TEST_CASE("unity sample passes") {
  CHECK(1 + 1 == 2);
  REQUIRE(2 * 2 == 4);
}

TEST_CASE("unity sample fails") {
  const int got = 3;
  CHECK(got == 4);  // the first failure is the one reported
  CHECK(got == 5);
}

TEST_CASE("unity sample is skipped" * doctest::skip()) { CHECK(false); }

TEST_CASE("unity: sample with a colon") { CHECK(true); }
