// Generated worlds: deterministic, valid scenarios, and the promised
// reachability (urban and walls reachable, sealed not).
#include <doctest/doctest.h>

#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_worldgen/worldgen.hpp"

namespace {

using Grid = mpso::OccupancyGrid<64, 64, 64>;

mpso::Status reachability(const mpso_host::Scenario& s) {
  static Grid grid, scratch;
  if (mpso_host::fill_grid(s, grid) != mpso::Status::kOk) return mpso::Status::kInvalidExtent;
  return mpso::check_reachable(grid, s.start, s.goal, scratch);
}

// The JSON form of a generated world is accepted by the strict reader.
void check_valid(const mpso_host::Scenario& s) {
  mpso_host::Scenario back;
  REQUIRE(mpso_host::parse_scenario_json(mpso_host::scenario_to_json(s), back) == "");
  CHECK(back.boxes.size() == s.boxes.size());
  CHECK(s.start != s.goal);
}

}  // namespace

TEST_CASE("generators are deterministic in the seed") {
  for (const int edge : {25, 64}) {
    CHECK(mpso_host::scenario_to_json(mpso_worldgen::generate_urban(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_worldgen::generate_urban(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_worldgen::generate_urban(edge, 5U)) !=
          mpso_host::scenario_to_json(mpso_worldgen::generate_urban(edge, 6U)));
    CHECK(mpso_host::scenario_to_json(mpso_worldgen::generate_walls(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_worldgen::generate_walls(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_worldgen::generate_sealed(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_worldgen::generate_sealed(edge, 5U)));
  }
}

TEST_CASE("urban and walls worlds are valid and reachable; sealed worlds are not") {
  for (const int edge : {25, 64}) {
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      CAPTURE(edge);
      CAPTURE(seed);
      const auto urban = mpso_worldgen::generate_urban(edge, seed);
      const auto walls = mpso_worldgen::generate_walls(edge, seed);
      const auto sealed = mpso_worldgen::generate_sealed(edge, seed);
      check_valid(urban);
      check_valid(walls);
      check_valid(sealed);
      CHECK(urban.extent[0] == edge);
      CHECK(reachability(urban) == mpso::Status::kOk);
      CHECK(reachability(walls) == mpso::Status::kOk);
      CHECK(reachability(sealed) == mpso::Status::kUnreachable);
    }
  }
}

TEST_CASE("urban worlds block the straight line often enough to be a test") {
  static Grid grid;
  int blocked = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const auto s = mpso_worldgen::generate_urban(25, seed);
    REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
    blocked += mpso::segment_free(grid, mpso::cell_centre(s.start), mpso::cell_centre(s.goal)) ? 0 : 1;
  }
  CHECK(blocked >= 10);
}

TEST_CASE("every wall is a full plane with exactly one square window") {
  static Grid grid;
  for (const int edge : {25, 64}) {
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      const auto s = mpso_worldgen::generate_walls(edge, seed);
      REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
      const int window = edge / 8 > 2 ? edge / 8 : 2;
      int walls = 0;
      for (int x = 0; x < edge; ++x) {
        int occupied = 0, y0 = edge, y1 = -1, z0 = edge, z1 = -1;
        for (int z = 0; z < edge; ++z)
          for (int y = 0; y < edge; ++y) {
            if (grid.blocked(x, y, z)) {
              ++occupied;
            } else {
              y0 = y < y0 ? y : y0;
              y1 = y > y1 ? y : y1;
              z0 = z < z0 ? z : z0;
              z1 = z > z1 ? z : z1;
            }
          }
        if (occupied == 0) continue;
        ++walls;
        CAPTURE(edge);
        CAPTURE(seed);
        CAPTURE(x);
        CHECK(edge * edge - occupied == window * window);
        CHECK(y1 - y0 + 1 == window);
        CHECK(z1 - z0 + 1 == window);
      }
      CHECK(walls >= 3);
    }
  }
}
