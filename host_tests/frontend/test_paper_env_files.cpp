// The committed scenario files and the compiled-in constants are the same worlds.
#include <doctest/doctest.h>

#include <string>

#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"
#include "support/grid_compare.hpp"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;

void check_same_world(const std::string& file, const mpso::EnvironmentSpec& env) {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::load_scenario_file(std::string(MPSO_SCENARIO_DIR) + "/" + file, s) == "");
  CHECK(s.name == env.name);
  CHECK(s.start == env.start);
  CHECK(s.goal == env.goal);
  static Grid from_file, compiled;
  REQUIRE(mpso_host::fill_grid(s, from_file) == mpso::Status::kOk);
  REQUIRE(mpso::load_environment(env, compiled) == mpso::Status::kOk);
  CHECK(mpso_test::differing_cells(from_file, compiled) == 0);
  CHECK(from_file.occupied_count() > 0U);
}

}  // namespace

TEST_CASE("bench/scenarios/paper-env1.json is mpso::kPaperEnv1") { check_same_world("paper-env1.json", mpso::kPaperEnv1); }
TEST_CASE("bench/scenarios/paper-env2.json is mpso::kPaperEnv2") { check_same_world("paper-env2.json", mpso::kPaperEnv2); }
