// The strict scenario reader: what it accepts, and that every kind of bad
// input gets one message naming the problem (and leaves the output alone).
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "mpso/occupancy_grid.hpp"
#include "mpso_host/scenario.hpp"
#include "support/refusals.hpp"

namespace {

const char* kGood = R"({ "name": "t", "grid": [25, 20, 15], "start": [2, 2, 2], "goal": [20, 18, 12],
  "obstacles": [ {"min": [10, 10, 0], "max": [14, 14, 10]} ], "cells": [ [3, 4, 5], [0, 0, 0] ] })";

// Parses `text` and returns the error (empty on success).
std::string error_of(const std::string& text) {
  mpso_host::Scenario s;
  return mpso_host::parse_scenario_json(text, s);
}

using mpso_test::mentions;

}  // namespace

TEST_CASE("a well-formed scenario is read completely") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(kGood, s) == "");
  CHECK(s.name == "t");
  CHECK(s.extent[0] == 25);
  CHECK(s.extent[1] == 20);
  CHECK(s.extent[2] == 15);
  CHECK(s.start == mpso::Cell{2, 2, 2});
  CHECK(s.goal == mpso::Cell{20, 18, 12});
  REQUIRE(s.boxes.size() == 1);
  CHECK(s.boxes[0].min == mpso::Cell{10, 10, 0});
  CHECK(s.boxes[0].max == mpso::Cell{14, 14, 10});
  REQUIRE(s.cells.size() == 2);
  CHECK(s.cells[0] == mpso::Cell{3, 4, 5});
}

TEST_CASE("cells are optional and obstacles may be empty") {
  mpso_host::Scenario s;
  CHECK(mpso_host::parse_scenario_json(
            R"({"name": "e", "grid": [5, 5, 5], "start": [0, 0, 0], "goal": [4, 4, 4], "obstacles": []})", s) == "");
  CHECK(s.boxes.empty());
  CHECK(s.cells.empty());
}

TEST_CASE("scenario_to_json reads back to the same scenario") {
  mpso_host::Scenario a, b;
  REQUIRE(mpso_host::parse_scenario_json(kGood, a) == "");
  REQUIRE(mpso_host::parse_scenario_json(mpso_host::scenario_to_json(a), b) == "");
  CHECK(b.name == a.name);
  CHECK(b.start == a.start);
  CHECK(b.goal == a.goal);
  REQUIRE(b.boxes.size() == a.boxes.size());
  CHECK(b.boxes[0].max == a.boxes[0].max);
  REQUIRE(b.cells.size() == a.cells.size());
  CHECK(b.cells[1] == a.cells[1]);
}

TEST_CASE("malformed JSON is reported with its position") {
  const std::string e = error_of(R"({"name": "t", "grid": [25, 25, 25],)");
  CHECK(mentions(e, "malformed JSON"));
  CHECK(mentions(e, "line 1"));
  CHECK(mentions(error_of(""), "malformed JSON"));
  CHECK(mentions(error_of("[1, 2, 3]"), "object"));
}

TEST_CASE("unknown, missing and duplicate keys are errors naming the key") {
  const std::string head = R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [])";
  CHECK(mentions(error_of(head + R"(, "obstacle": []})"), "unknown key \"obstacle\""));
  CHECK(mentions(error_of(R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "obstacles": []})"),
                 "missing key \"goal\""));
  CHECK(mentions(error_of(head + R"(, "name": "u"})"), "duplicate key \"name\""));
  const std::string extra_in_box =
      R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7],
          "obstacles": [{"min": [2, 2, 2], "max": [3, 3, 3], "colour": "red"}]})";
  CHECK(mentions(error_of(extra_in_box), "obstacles[0]: unknown key \"colour\""));
}

TEST_CASE("wrong types are errors naming the field") {
  const auto with_start = [](const std::string& start) {
    return error_of(R"({"name": "t", "grid": [9, 9, 9], "start": )" + start +
                    R"(, "goal": [7, 7, 7], "obstacles": []})");
  };
  CHECK(mentions(with_start("[1, 1, 1.5]"), "start[2]: expected an integer"));
  CHECK(mentions(with_start("[1, 1, 1.0]"), "start[2]: expected an integer"));
  CHECK(mentions(with_start("[1, 1]"), "start: expected an array of 3"));
  CHECK(mentions(with_start("\"1,1,1\""), "start: expected an array of 3"));
  CHECK(mentions(with_start("[1, true, 1]"), "start[1]: expected an integer"));
  CHECK(mentions(error_of(R"({"name": 7, "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": []})"),
                 "name: expected a string"));
  CHECK(mentions(error_of(R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": {}})"),
                 "obstacles: expected an array"));
}

TEST_CASE("extents must be positive and bounded") {
  const auto with_grid = [](const std::string& grid) {
    return error_of(R"({"name": "t", "grid": )" + grid + R"(, "start": [0, 0, 0], "goal": [1, 0, 0], "obstacles": []})");
  };
  CHECK(mentions(with_grid("[9, 0, 9]"), "grid[1]"));
  CHECK(mentions(with_grid("[-4, 9, 9]"), "grid[0]"));
  CHECK(mentions(with_grid("[9, 9, 100000]"), "grid[2]"));
  CHECK(mentions(with_grid("[9, 9, 18446744073709551615]"), "grid[2]"));
  CHECK(mentions(with_grid("[9, 9]"), "grid"));
}

TEST_CASE("start, goal, boxes and cells must lie inside the grid") {
  const std::string pre = R"({"name": "t", "grid": [9, 9, 9], )";
  CHECK(mentions(error_of(pre + R"("start": [9, 1, 1], "goal": [7, 7, 7], "obstacles": []})"), "start [9, 1, 1] is outside"));
  CHECK(mentions(error_of(pre + R"("start": [1, 1, 1], "goal": [7, -1, 7], "obstacles": []})"), "goal [7, -1, 7] is outside"));
  CHECK(mentions(error_of(pre + R"("start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [{"min": [0, 0, 0], "max": [9, 2, 2]}]})"),
                 "obstacles[0]: box"));
  CHECK(mentions(error_of(pre + R"("start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [{"min": [3, 0, 0], "max": [2, 2, 2]}]})"),
                 "is above max"));
  CHECK(mentions(error_of(pre + R"("start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [], "cells": [[1, 2, 9]]})"),
                 "cells[0] [1, 2, 9] is outside"));
}

TEST_CASE("a failed parse leaves the output untouched") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(kGood, s) == "");
  CHECK(mpso_host::parse_scenario_json("{", s) != "");
  CHECK(s.name == "t");
  CHECK(s.cells.size() == 2);
}

TEST_CASE("fill_grid marks boxes and cells and refuses a grid that is too small") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(kGood, s) == "");
  static mpso::OccupancyGrid<25, 25, 25> grid;
  REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
  CHECK(grid.extent() == mpso::Cell{25, 20, 15});
  CHECK(grid.blocked(10, 10, 0));
  CHECK(grid.blocked(14, 14, 10));
  CHECK_FALSE(grid.blocked(14, 14, 11));
  CHECK(grid.blocked(3, 4, 5));
  CHECK(grid.occupied_count() == 5U * 5U * 11U + 2U);
  static mpso::OccupancyGrid<16, 16, 16> small;
  CHECK(mpso_host::fill_grid(s, small) == mpso::Status::kInvalidExtent);
}

TEST_CASE("files: missing files and Moving AI maps without scenarios") {
  mpso_host::Scenario s;
  CHECK(mentions(mpso_host::load_scenario_file("/nonexistent/x.json", s), "cannot open"));
  CHECK(mentions(mpso_host::load_movingai("/nonexistent/a.3dmap", "/nonexistent/a.3dscen", 0, s, nullptr), "cannot open"));
}

namespace {

const std::string kHead = R"({"name": "f", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [])";

std::string with_frame(const std::string& frame) { return error_of(kHead + R"(, "frame": )" + frame + "}"); }

}  // namespace

TEST_CASE("frame: cell size and geodetic origin are read") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(
              kHead + R"(, "frame": {"cell_size": 2.0, "geodetic_origin": [47.397742, 8.545594, 488.0]}})", s) == "");
  CHECK(s.frame.cell_size == 2.0);
  CHECK(s.frame.has_metres());
  REQUIRE(s.frame.has_geodetic);
  CHECK(s.frame.origin_lat_deg == 47.397742);
  CHECK(s.frame.origin_lon_deg == 8.545594);
  CHECK(s.frame.origin_alt_m == 488.0);
  for (const double o : s.frame.map_offset_m) CHECK(o == 0.0);

  REQUIRE(mpso_host::parse_scenario_json(kHead + R"(, "frame": {"cell_size": 1}})", s) == "");
  CHECK(s.frame.cell_size == 1.0);
  CHECK_FALSE(s.frame.has_geodetic);
  REQUIRE(mpso_host::parse_scenario_json(kHead + "}", s) == "");
  CHECK_FALSE(s.frame.has_metres());
  // The limits themselves are valid.
  CHECK(with_frame(R"({"cell_size": 0.25, "geodetic_origin": [-90, 180, -400.5]})") == "");
  CHECK(with_frame(R"({"cell_size": 0.25, "geodetic_origin": [90, -180, 0]})") == "");
}

TEST_CASE("frame: the writer writes it back exactly") {
  mpso_host::Scenario a, b;
  REQUIRE(mpso_host::parse_scenario_json(
              kHead + R"(, "frame": {"cell_size": 0.1, "geodetic_origin": [47.397742, 8.545594, 488.123456789012]}})",
              a) == "");
  const std::string text = mpso_host::scenario_to_json(a);
  CHECK(mentions(text, "\"frame\": {\"cell_size\": 0.1, \"geodetic_origin\": [47.397742, 8.545594, 488.123456789012]}"));
  REQUIRE(mpso_host::parse_scenario_json(text, b) == "");
  CHECK(b.frame.cell_size == a.frame.cell_size);
  CHECK(b.frame.has_geodetic);
  CHECK(b.frame.origin_lat_deg == a.frame.origin_lat_deg);
  CHECK(b.frame.origin_lon_deg == a.frame.origin_lon_deg);
  CHECK(b.frame.origin_alt_m == a.frame.origin_alt_m);
  // Doubles that need all 17 digits survive too.
  a.frame.cell_size = 0.1 + 0.2;
  a.frame.origin_lat_deg = 1.0 / 3.0;
  REQUIRE(mpso_host::parse_scenario_json(mpso_host::scenario_to_json(a), b) == "");
  CHECK(b.frame.cell_size == a.frame.cell_size);
  CHECK(b.frame.origin_lat_deg == a.frame.origin_lat_deg);
  // No frame, no key.
  mpso_host::Scenario plain;
  REQUIRE(mpso_host::parse_scenario_json(kGood, plain) == "");
  CHECK_FALSE(mentions(mpso_host::scenario_to_json(plain), "frame"));
}

TEST_CASE("frame: every bad value is one error naming the key") {
  CHECK(mentions(with_frame("2.0"), "frame: expected an object"));
  CHECK(mentions(with_frame("{}"), "frame: missing key \"cell_size\""));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "origin": [0, 0, 0]})"), "frame: unknown key \"origin\""));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "cell_size": 2})"), "duplicate key \"cell_size\""));
  CHECK(mentions(with_frame(R"({"cell_size": "2"})"), "frame.cell_size: expected a number"));
  CHECK(mentions(with_frame(R"({"cell_size": 0})"), "frame.cell_size: expected a positive number"));
  CHECK(mentions(with_frame(R"({"cell_size": -0.5})"), "frame.cell_size: expected a positive number"));
  CHECK(mentions(with_frame(R"({"cell_size": 1e400})"), "frame.cell_size"));
  CHECK(mentions(with_frame(R"({"cell_size": null})"), "frame.cell_size: expected a number"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [47, 8]})"), "frame.geodetic_origin: expected ["));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": {"lat": 47}})"), "frame.geodetic_origin: expected ["));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [47, "8", 0]})"),
                 "frame.geodetic_origin[1]: expected a number"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [90.5, 8, 0]})"),
                 "frame.geodetic_origin[0]: latitude 90.5 is outside [-90, 90]"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [-91, 8, 0]})"), "frame.geodetic_origin[0]: latitude"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [47, 180.5, 0]})"),
                 "frame.geodetic_origin[1]: longitude 180.5 is outside [-180, 180]"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [47, -181, 0]})"), "frame.geodetic_origin[1]: longitude"));
  CHECK(mentions(with_frame(R"({"cell_size": 1, "geodetic_origin": [47, 8, -1e999]})"), "frame.geodetic_origin: number overflow"));
  // A refused frame leaves the output untouched.
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(kGood, s) == "");
  CHECK(mpso_host::parse_scenario_json(kHead + R"(, "frame": {"cell_size": 0}})", s) != "");
  CHECK(s.name == "t");
  CHECK_FALSE(s.frame.has_metres());
}

TEST_CASE("scenario_from_environment is the compiled-in world") {
  const mpso_host::Scenario s = mpso_host::scenario_from_environment(mpso::kPaperEnv2);
  CHECK(s.name == mpso::kPaperEnv2.name);
  CHECK(s.extent[0] == 25);
  CHECK(s.start == mpso::kPaperEnv2.start);
  CHECK(s.goal == mpso::kPaperEnv2.goal);
  CHECK(s.boxes.size() == mpso::kPaperEnv2.box_count);
}

// --- the streaming reader (issue 12) -----------------------------------------

namespace {

// The text written to a file and read back by load_scenario_json: the same
// result as parse_scenario_json, the error prefixed with the path.
void same_from_file(const std::string& text) {
  const std::string path = "scenario-parser-stream.json";
  { std::ofstream(path.c_str(), std::ios::binary) << text; }
  mpso_host::Scenario a, b;
  const std::string from_text = mpso_host::parse_scenario_json(text, a);
  const std::string from_file = mpso_host::load_scenario_json(path, b);
  std::remove(path.c_str());
  CHECK(from_file == (from_text.empty() ? "" : path + ": " + from_text));
  CHECK(mpso_host::scenario_to_json(a) == mpso_host::scenario_to_json(b));
}

std::string many_cells(int count) {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(kGood, s) == "");
  for (int i = 0; i < count; ++i) s.cells.push_back(mpso::Cell{i % 25, (i / 25) % 20, (i / 500) % 15});
  return mpso_host::scenario_to_json(s);
}

}  // namespace

TEST_CASE("stream: a file reads as its text does, across the read buffer's ends") {
  same_from_file(kGood);
  same_from_file(kHead + R"(, "frame": {"cell_size": 1e400}})");
  same_from_file(R"({"name": "t", "grid": [25, 25, 25],)");
  same_from_file("");
  const std::string big = many_cells(20000);  // about 300 KB: several 64 KiB reads
  REQUIRE(big.size() > 200000U);
  same_from_file(big);
  same_from_file(big.substr(0, big.size() - 3));  // malformed at the very end: line and column from the file
  mpso_host::Scenario s;
  REQUIRE(mpso_host::parse_scenario_json(big, s) == "");
  CHECK(s.cells.size() == 20002U);
}

TEST_CASE("stream: the first problem reported is the one a document tree reported") {
  const std::string pre = R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], )";
  // Malformed JSON anywhere comes first, then a duplicate key anywhere.
  CHECK(mentions(error_of(pre + R"("obstacles": [], "bogus": 1, "cells": [[1, 2)"), "malformed JSON"));
  CHECK(mentions(error_of(pre + R"("bogus": {"a": 1, "a": 2}, "obstacles": []})"), "malformed scenario: duplicate key \"a\""));
  CHECK(mentions(error_of(R"({"grid": [9, 9, 9, 9], "x": {"k": 1, "k": 1}})"), "duplicate key \"k\""));
  // Unknown top-level keys in sorted order, before missing ones and values.
  CHECK(mentions(error_of(R"({"zeta": 1, "grid": 5, "alpha": 2})"), "scenario: unknown key \"alpha\""));
  CHECK(mentions(error_of(R"({"start": [1, 1, 1], "grid": "x"})"), "scenario: missing key \"goal\""));
  // The grid may come last: boxes and cells before it are still checked against it, in order.
  CHECK(mentions(error_of(R"({"obstacles": [{"min": [0, 0, 0], "max": [9, 1, 1]}, 7], "name": "t",
                              "start": [1, 1, 1], "goal": [7, 7, 7], "grid": [9, 9, 9]})"),
                 "obstacles[0]: box [0, 0, 0]..[9, 1, 1] is outside the grid [9, 9, 9]"));
  CHECK(mentions(error_of(pre + R"("obstacles": [{"min": [0, 0, 0], "max": [1, 1, 1]}, 7, {"min": [0, 0, 0]}]})"),
                 "obstacles[1]: expected an object"));
  CHECK(mentions(error_of(pre + R"("obstacles": [{"max": [1, 1, 1], "min": [0, 0, 0], "b": 1, "a": 2}]})"),
                 "obstacles[0]: unknown key \"a\""));
  CHECK(mentions(error_of(pre + R"("obstacles": [{"min": [0, 0, 0]}]})"), "obstacles[0]: missing key \"max\""));
  CHECK(mentions(error_of(pre + R"("obstacles": [{"min": [0, 0], "max": [1, 1, "x"]}]})"),
                 "obstacles[0].min: expected an array of 3 integers"));
  CHECK(mentions(error_of(pre + R"("obstacles": [], "cells": [[1, 1, 1], [1, 1, 99], [1, [2], 1]]})"),
                 "cells[1] [1, 1, 99] is outside"));
  CHECK(mentions(error_of(pre + R"("obstacles": [], "cells": [[1, 1, 1], [1, [2], 1], [1, 1, 99]]})"),
                 "cells[1][1]: expected an integer, got array"));
  CHECK(mentions(error_of(pre + R"("obstacles": [], "cells": [[1, 1, 1, 1]]})"), "cells[0]: expected an array of 3"));
  CHECK(mentions(error_of(pre + R"("obstacles": [], "cells": {"x": 1}})"), "cells: expected an array of [x, y, z] cells"));
  // The grid's errors before the start's, whatever their order in the text.
  CHECK(mentions(error_of(R"({"start": [99, 1, 1], "name": "t", "goal": [7, 7, 7], "obstacles": [], "grid": [9, 0, 9]})"),
                 "grid[1]: 0 is out of range [1, 8192] (grid extents are 1..8192)"));
  CHECK(mentions(error_of(R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [],
                              "cells": [[1, 2, 3]], "obstacles": []})"),
                 "duplicate key \"obstacles\""));
}

TEST_CASE("stream: hostile values are summarised, not stored") {
  // A name of 1 MB is kept (it is the name); a huge unknown value, a deeply
  // nested element and a long triple are read through, keeping no more than
  // their kind, their length and the stack of open brackets.
  const std::string pre = R"({"name": "t", "grid": [9, 9, 9], "start": [1, 1, 1], "goal": [7, 7, 7], "obstacles": [])";
  std::string nested(200000, '[');
  nested += std::string(200000, ']');
  CHECK(mentions(error_of(pre + R"(, "cells": [)" + nested + "]}"), "cells[0]: expected an array of 3 integers"));
  std::string longest = "[1";
  for (int i = 0; i < 100000; ++i) longest += ", 1";
  CHECK(mentions(error_of(pre + R"(, "cells": [)" + longest + "]]}"), "cells[0]: expected an array of 3 integers"));
  CHECK(mentions(error_of(pre + R"(, "zz": )" + nested + "}"), "unknown key \"zz\""));
  mpso_host::Scenario s;
  const std::string name(1 << 20, 'n');
  REQUIRE(mpso_host::parse_scenario_json(R"({"name": ")" + name + R"(", "grid": [9, 9, 9], "start": [1, 1, 1],
                                             "goal": [7, 7, 7], "obstacles": []})", s) == "");
  CHECK(s.name == name);
}
