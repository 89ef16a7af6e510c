// The Moving AI readers: as strict as the JSON one (header, version, field
// counts, whole numbers, the map name of the rows), and the real A1 map. The
// A1 data must be present: a missing directory fails the test unless the
// build was configured with MPSO_ALLOW_MISSING_MOVINGAI_DATA=ON.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "mpso_host/scenario.hpp"
#include "support/movingai_data.hpp"
#include "support/refusals.hpp"

namespace {

using mpso_test::mentions;

std::string map_error(const std::string& text) {
  mpso_host::Scenario s;
  s.name = "untouched";
  const std::string e = mpso_host::parse_movingai_map(text, "dir/m.3dmap", s);
  if (!e.empty()) CHECK(s.name == "untouched");
  CHECK(e.find('\n') == std::string::npos);
  return e;
}

const int kExtent[3] = {4, 3, 2};

std::string rows_error(const std::string& text, const std::string& map_path = "maps/m.3dmap") {
  std::vector<mpso_host::MovingAiRow> rows(1);
  const std::string e = mpso_host::parse_movingai_rows(text, "m.3dscen", map_path, kExtent, rows);
  if (!e.empty()) CHECK(rows.size() == 1U);
  CHECK(e.find('\n') == std::string::npos);
  return e;
}

}  // namespace

TEST_CASE("Moving AI map: exact header, field counts and whole numbers, with line numbers") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_movingai_map("voxel 4 3 2\n0 0 0\n3 2 1\n", "dir/m.3dmap", s) == "");
  CHECK(s.name == "m.3dmap");
  CHECK(s.extent[0] == 4);
  CHECK(s.cells.size() == 2U);
  CHECK(s.start == mpso_host::kNoCell);
  // Only whitespace is free: tabs and runs of spaces, CRLF, blank lines, no final newline.
  CHECK(map_error("voxel\t4  3 2 \r\n\n  0\t0 0\r\n\n3 2 1") == "");
  CHECK(map_error("voxel 4 3 2\n") == "");

  CHECK(mentions(map_error(""), "dir/m.3dmap: empty file"));
  CHECK(mentions(map_error("voxel 10 10 10 junk\n"), "dir/m.3dmap:1: expected the header"));
  CHECK(mentions(map_error("voxel 10 10\n"), ":1: expected the header"));
  CHECK(mentions(map_error("Voxel 10 10 10\n"), ":1: expected the header"));
  CHECK(mentions(map_error("\nvoxel 10 10 10\n"), ":2: expected the header \"voxel X Y Z\" on the first line"));
  CHECK(mentions(map_error("voxel 10 10 10x\n"), ":1: map extent \"10x\" is not an integer"));
  CHECK(mentions(map_error("voxel +10 10 10\n"), ":1: map extent \"+10\" is not an integer"));
  CHECK(mentions(map_error("voxel 0 10 10\n"), ":1: map extent \"0\" is out of range [1, 8192]"));
  CHECK(mentions(map_error("voxel 8193 1 1\n"), "out of range"));
  CHECK(mentions(map_error("voxel 99999999999999999999 1 1\n"), "out of range"));
  CHECK(mentions(map_error("voxel 4 3 2\n0 0 0\n1 1 1 1\n"), "dir/m.3dmap:3: expected \"x y z\", got 4 fields"));
  CHECK(mentions(map_error("voxel 4 3 2\n0 0\n"), ":2: expected \"x y z\", got 2 fields"));
  CHECK(mentions(map_error("voxel 4 3 2\n\n0 0 0.5\n"), ":3: voxel z \"0.5\" is not an integer"));
  CHECK(mentions(map_error("voxel 4 3 2\n0 3 0\n"), ":2: voxel y \"3\" is out of range [0, 2] (outside the map [4, 3, 2])"));
  CHECK(mentions(map_error("voxel 4 3 2\n-1 0 0\n"), "voxel x \"-1\" is out of range"));
  CHECK(mentions(map_error("voxel 4 3 2\n0 0 0\r\r\n"), "is not an integer"));  // one CR, not two
  CHECK(mentions(map_error("voxel 4 3 2\n0 0 \x1b[2J\n"), "\"\\x1b[2J\""));    // control characters shown escaped
}

TEST_CASE("Moving AI scenario: exact version, the map's name, eight fields, line and row numbers") {
  std::vector<mpso_host::MovingAiRow> rows;
  const std::string good = "version 1\nm.3dmap\n0 0 0 3 2 1 4.5 1.0\n\n1 1 1 2 2 1 1.5e0 1\n";
  REQUIRE(mpso_host::parse_movingai_rows(good, "m.3dscen", "maps/m.3dmap", kExtent, rows) == "");
  REQUIRE(rows.size() == 2U);
  CHECK(rows[0].goal == mpso::Cell{3, 2, 1});
  CHECK(rows[0].optimal == 4.5);
  CHECK(rows[1].optimal == 1.5);
  // The map name is compared by its last path component, either separator.
  CHECK(rows_error("version 1\nsome/dir/m.3dmap\n") == "");
  CHECK(rows_error("version 1\nC:\\maps\\m.3dmap\r\n") == "");
  CHECK(rows_error("version 1\nm.3dmap\n", "m.3dmap") == "");

  // A scenario file's text and what its error says.
  const mpso_test::Refusal refused[] = {
      {"", "m.3dscen:1: expected \"version 1\""},
      {"version 2\nm.3dmap\n", "m.3dscen:1: expected \"version 1\""},
      {"version 1.0\nm.3dmap\n", ":1: expected \"version 1\""},
      {"version 1 junk\nm.3dmap\n", ":1: expected \"version 1\""},
      {"versionX\nm.3dmap\n", ":1: expected \"version 1\""},
      {"version 1\n", "m.3dscen:2: expected the map's name"},
      {"version 1\nm.3dmap extra\n", ":2: expected the map's name"},
      {"version 1\nA1.3dmap\n", "m.3dscen:2: the rows are for map \"A1.3dmap\", not \"m.3dmap\""},
      {"version 1\nM.3dmap\n", "not \"m.3dmap\""},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4.5 1.0 7\n", "m.3dscen:3: row 0: expected 8 fields \"sx sy sz gx gy gz optimal ratio\", got 9"},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4.5\n", ":3: row 0: expected 8 fields"},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4.5 1\n\n0 0 0 4 2 1 4.5 1\n", "m.3dscen:5: row 1: goal x \"4\" is out of range [0, 3] (outside the map [4, 3, 2])"},
      {"version 1\nm.3dmap\n0 0 2 3 2 1 4.5 1\n", "row 0: start z \"2\" is out of range"},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4.5x 1\n", "row 0: optimal length \"4.5x\" is not a finite"},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 1e999 1\n", "optimal length \"1e999\""},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 nan 1\n", "optimal length \"nan\""},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4 -1\n", "heuristic ratio \"-1\""},
      {"version 1\nm.3dmap\n0 0 0 3 2 1 4 inf\n", "heuristic ratio \"inf\""},
  };
  mpso_test::check_refusals(refused, [](const char* text) { return rows_error(text); });
}

TEST_CASE("Moving AI A1: map extent, voxel count and the first scenario row") {
  const std::string dir = MPSO_MOVINGAI_DIR;
  if (!mpso_test::movingai_a1_present(dir)) return;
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
  std::vector<mpso_host::MovingAiRow> rows;
  REQUIRE(mpso_host::load_movingai_rows(dir + "/A1.3dmap.3dscen", dir + "/A1.3dmap", map_only.extent, rows) == "");
  CHECK(rows.size() == 10000U);
  // The A1 rows belong to A1 and to no other map file.
  CHECK(mentions(mpso_host::load_movingai_rows(dir + "/A1.3dmap.3dscen", dir + "/A2.3dmap", map_only.extent, rows),
                 "the rows are for map \"A1.3dmap\", not \"A2.3dmap\""));
}
