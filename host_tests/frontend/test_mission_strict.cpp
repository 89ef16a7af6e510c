// The mission readers hold to the strictness of the other readers (issue 12):
// whole numbers read in full (no spaces, '+', hex, inf/nan), every field's
// domain, duplicate JSON keys refused, JSON errors with line and column.
#include <doctest/doctest.h>

#include <string>

#include "mpso_host/mission.hpp"
#include "support/refusals.hpp"

namespace {

const std::string kHome = "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47\t8\t400\t1\n";

std::string wpl_error(const std::string& item_row) {
  mpso_host::Mission m;
  const std::string e = mpso_host::parse_wpl(kHome + item_row, m);
  CHECK(e.find('\n') == std::string::npos);
  return e;
}

using mpso_test::mentions;

const char* const kPlan = R"({"fileType": "Plan", "version": 1, "mission": {"version": 2, "firmwareType": 12,
  "vehicleType": 2, "cruiseSpeed": 15, "hoverSpeed": 5, "plannedHomePosition": [47, 8, 400], "items": []}})";

}  // namespace

TEST_CASE("mission: the WPL reader reads every number whole and every field in its domain") {
  CHECK(wpl_error("1\t0\t3\t16\t0\t0\t0\t0\t47.001\t8\t10\t1\n") == "");
  // An item row (after the home row) and what its error says.
  const mpso_test::Refusal refused[] = {
      {"1\t0\t3\t16\t0\t0\t0\t0\t 47\t8\t10\t1\n", "line 3: field 9 is not a finite number"},
      {"1\t0\t3\t16\t0\t0\t0\t0\t+47\t8\t10\t1\n", "field 9 is not a finite number"},
      {"1\t0\t3\t16\t0\t0\t0\t0\t0x2f\t8\t10\t1\n", "field 9 is not a finite number"},
      {"1\t0\t3\t16\t0\t0\t0\tnan\t47\t8\t10\t1\n", "field 8 is not a finite number"},
      {"1\t0\t3\t16\t0\t0\t0\t0\t47\t8\tinf\t1\n", "field 11 is not a finite number"},
      {"1\t0\t3\t16\t0\t0\t0\t0\t47\t8\t1e999\t1\n", "field 11 is not a finite number"},
      {" 1\t0\t3\t16\t0\t0\t0\t0\t47\t8\t10\t1\n", "field 1 is not an integer"},
      {"+1\t0\t3\t16\t0\t0\t0\t0\t47\t8\t10\t1\n", "field 1 is not an integer"},
      {"1\t2\t3\t16\t0\t0\t0\t0\t47\t8\t10\t1\n", "line 3: CURRENT WP is not 0 or 1"},
      {"1\t0\t3\t16\t0\t0\t0\t0\t47\t8\t10\t1\t\n", "13 tab-separated fields, not 12"},
  };
  mpso_test::check_refusals(refused, wpl_error);
  mpso_host::Mission m;
  CHECK(mentions(mpso_host::parse_wpl("QGC WPL 110 \n", m), "first line is not \"QGC WPL 110\""));
}

TEST_CASE("mission: the .plan reader refuses duplicate keys and names the place of a syntax error") {
  mpso_host::Mission m;
  REQUIRE(mpso_host::parse_qgc_plan(kPlan, m) == "");
  std::string twice = kPlan;
  twice.replace(twice.find("\"cruiseSpeed\": 15"), 17, "\"cruiseSpeed\": 15, \"cruiseSpeed\": 99");
  CHECK(mentions(mpso_host::parse_qgc_plan(twice, m), "duplicate key"));
  std::string version = kPlan;
  version.replace(version.find("\"version\": 1"), 12, "\"version\": 1, \"version\": 1");
  CHECK(mentions(mpso_host::parse_qgc_plan(version, m), "duplicate key"));
  const std::string e = mpso_host::parse_qgc_plan("{\n  \"fileType\": \"Plan\",\n  \"version\": 1x\n}", m);
  CHECK(mentions(e, "plan: malformed JSON: parse error at line 3, column"));
  CHECK(e.find('\n') == std::string::npos);
  CHECK(mentions(mpso_host::parse_qgc_plan("{\"fileType\": \"Plan\", \"version\": 1e999}", m), "plan: malformed JSON"));
}
