// Generated worlds: deterministic, valid scenarios, and the promised
// reachability (urban, walls and slabs reachable, sealed not).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/worldgen.hpp"

namespace {

using Grid = mpso::OccupancyGrid<64, 64, 64>;

mpso::Status reachability(const mpso_host::Scenario& s) {
  static Grid grid;
  static mpso::ReachScratch<Grid> scratch;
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
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_urban(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_host::generate_urban(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_urban(edge, 5U)) !=
          mpso_host::scenario_to_json(mpso_host::generate_urban(edge, 6U)));
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_walls(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_host::generate_walls(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_sealed(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_host::generate_sealed(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_slabs(edge, 5U)) ==
          mpso_host::scenario_to_json(mpso_host::generate_slabs(edge, 5U)));
    CHECK(mpso_host::scenario_to_json(mpso_host::generate_slabs(edge, 5U)) !=
          mpso_host::scenario_to_json(mpso_host::generate_slabs(edge, 6U)));
  }
}

TEST_CASE("generate_world knows every family by name and refuses others") {
  for (const char* family : mpso_host::kWorldFamilies) {
    mpso_host::Scenario s;
    CHECK(mpso_host::generate_world(family, 25, 3U, s) == "");
    CHECK(s.extent[0] == 25);
  }
  mpso_host::Scenario s;
  CHECK(mpso_host::generate_world("forest", 25, 3U, s).find("forest") != std::string::npos);
}

TEST_CASE("urban, walls and slabs worlds are valid and reachable; sealed worlds are not") {
  for (const int edge : {25, 64}) {
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
      CAPTURE(edge);
      CAPTURE(seed);
      const auto urban = mpso_host::generate_urban(edge, seed);
      const auto walls = mpso_host::generate_walls(edge, seed);
      const auto sealed = mpso_host::generate_sealed(edge, seed);
      const auto slabs = mpso_host::generate_slabs(edge, seed);
      check_valid(urban);
      check_valid(walls);
      check_valid(sealed);
      check_valid(slabs);
      CHECK(urban.extent[0] == edge);
      CHECK(reachability(urban) == mpso::Status::kOk);
      CHECK(reachability(walls) == mpso::Status::kOk);
      CHECK(reachability(sealed) == mpso::Status::kUnreachable);
      CHECK(reachability(slabs) == mpso::Status::kOk);
    }
  }
}

TEST_CASE("urban worlds block the straight line often enough to be a test") {
  static Grid grid;
  int blocked = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const auto s = mpso_host::generate_urban(25, seed);
    REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
    blocked += mpso::segment_free(grid, mpso::cell_centre(s.start), mpso::cell_centre(s.goal)) ? 0 : 1;
  }
  CHECK(blocked >= 10);
}

TEST_CASE("every wall is a full plane with exactly one square window") {
  static Grid grid;
  for (const int edge : {25, 64}) {
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      const auto s = mpso_host::generate_walls(edge, seed);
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

namespace {

constexpr double kPi = 3.14159265358979323846;

mpso::Vec3 centre_of(const std::array<int, 3>& c) { return mpso::cell_centre(mpso::Cell{c[0], c[1], c[2]}); }

}  // namespace

TEST_CASE("slabs float: none touches the ground or the top two layers, and there are many") {
  for (const int edge : {12, 25, 64}) {
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      const auto s = mpso_host::generate_slabs(edge, seed);
      CAPTURE(edge);
      CAPTURE(seed);
      CHECK(s.boxes.size() >= 40U);
      CHECK(s.cells.empty());
      for (const mpso::CellBox& b : s.boxes) {
        CHECK(b.min.z >= 2);
        CHECK(b.max.z <= edge - 3);
        // Horizontal slabs: thinner than wide.
        CHECK(b.max.z - b.min.z < b.max.x - b.min.x);
        CHECK(b.max.z - b.min.z < b.max.y - b.min.y);
      }
      // Start and goal at mid-height.
      CHECK(s.start.z >= edge / 3);
      CHECK(s.start.z <= (2 * edge) / 3);
      CHECK(s.goal.z >= edge / 3);
      CHECK(s.goal.z <= (2 * edge) / 3);
    }
  }
}

TEST_CASE("slabs keep a gentle route free: climbs and descents up to 24.2 degrees, turns up to 60") {
  static Grid grid;
  for (const int edge : {12, 25, 64}) {
    for (std::uint32_t seed = 1; seed <= 30; ++seed) {
      std::vector<std::array<int, 3>> route;
      const auto s = mpso_host::generate_slabs(edge, seed, &route);
      CAPTURE(edge);
      CAPTURE(seed);
      REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
      REQUIRE(route.size() >= 2U);
      CHECK(route.front() == (std::array<int, 3>{s.start.x, s.start.y, s.start.z}));
      CHECK(route.back() == (std::array<int, 3>{s.goal.x, s.goal.y, s.goal.z}));
      for (std::size_t i = 1; i < route.size(); ++i) {
        CHECK(mpso::segment_free(grid, centre_of(route[i - 1]), centre_of(route[i])));
        const double dx = route[i][0] - route[i - 1][0], dy = route[i][1] - route[i - 1][1];
        const double dz = route[i][2] - route[i - 1][2];
        CHECK(std::atan2(std::fabs(dz), std::sqrt(dx * dx + dy * dy)) <= 24.3 * kPi / 180.0);
        if (i >= 2) {
          const double px = route[i - 1][0] - route[i - 2][0], py = route[i - 1][1] - route[i - 2][1];
          const double pz = route[i - 1][2] - route[i - 2][2];
          const double c = (px * dx + py * dy + pz * dz) /
                           (std::sqrt(px * px + py * py + pz * pz) * std::sqrt(dx * dx + dy * dy + dz * dz));
          CHECK(std::acos(c < 1.0 ? c : 1.0) <= 60.01 * kPi / 180.0);
        }
      }
    }
  }
}

TEST_CASE("slabs block the straight line start-goal in most worlds") {
  static Grid grid;
  for (const int edge : {25, 64}) {
    int blocked = 0;
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
      const auto s = mpso_host::generate_slabs(edge, seed);
      REQUIRE(mpso_host::fill_grid(s, grid) == mpso::Status::kOk);
      blocked += mpso::segment_free(grid, mpso::cell_centre(s.start), mpso::cell_centre(s.goal)) ? 0 : 1;
    }
    CAPTURE(edge);
    CHECK(blocked >= 36);
  }
}
