// The Moving AI reader on the real A1 map (when the data set is present).
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "mpso_host/scenario.hpp"

TEST_CASE("Moving AI A1: map extent, voxel count and the first scenario row") {
  const std::string dir = MPSO_MOVINGAI_DIR;
  if (!std::ifstream(dir + "/A1.3dmap")) {
    MESSAGE("Moving AI data not found in " << dir << ": skipped");
    return;
  }
  mpso_host::Scenario map_only;
  REQUIRE(mpso_host::load_scenario_file(dir + "/A1.3dmap", map_only) == "");
  CHECK(map_only.extent[0] == 896);
  CHECK(map_only.extent[1] == 390);
  CHECK(map_only.extent[2] == 255);
  CHECK(map_only.cells.size() == 123236U);
  CHECK(map_only.start == mpso_host::kNoCell);

  mpso_host::Scenario s;
  double optimal = 0.0;
  REQUIRE(mpso_host::load_movingai(dir + "/A1.3dmap", dir + "/A1.3dmap.3dscen", 0, s, &optimal) == "");
  CHECK(s.start == mpso::Cell{101, 109, 191});
  CHECK(s.goal == mpso::Cell{577, 273, 142});
  CHECK(optimal == doctest::Approx(562.04094761));
  CHECK(mpso_host::load_movingai(dir + "/A1.3dmap", dir + "/A1.3dmap.3dscen", 10000, s, &optimal) != "");
}
