// The grid references: the move rule is Moving AI's "no corner cutting", A*
// reproduces the listed A1 optima, Theta* returns valid any-angle paths.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso/segment.hpp"
#include "mpso/xorshift.hpp"
#include "mpso_bench/grid_search.hpp"
#include "mpso_bench/world.hpp"
#include "mpso_host/scenario.hpp"
#include "support/movingai_data.hpp"

using mpso::Cell;
using mpso_bench::BitGrid;

namespace {

mpso::LatticePoint lp(const Cell& c) { return mpso::LatticePoint{c.x * 256, c.y * 256, c.z * 256}; }

bool path_valid(const BitGrid& g, const std::vector<Cell>& p) {
  for (std::size_t i = 1; i < p.size(); ++i)
    if (!mpso::segment_free(g, lp(p[i - 1]), lp(p[i]))) return false;
  return true;
}

}  // namespace

TEST_CASE("a move between neighbouring centres is free iff its bounding box is free") {
  BitGrid g;
  g.reset(4, 4, 4);
  mpso::Xorshift32 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    g.reset(4, 4, 4);
    for (int i = 0; i < 12; ++i)
      g.set(static_cast<int>(rng.below(4)), static_cast<int>(rng.below(4)), static_cast<int>(rng.below(4)));
    const Cell c{1, 1, 1};
    if (g.blocked(c)) continue;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          bool box_free = true;
          for (int z = std::min(0, dz); z <= std::max(0, dz); ++z)
            for (int y = std::min(0, dy); y <= std::max(0, dy); ++y)
              for (int x = std::min(0, dx); x <= std::max(0, dx); ++x) box_free = box_free && !g.blocked(1 + x, 1 + y, 1 + z);
          CHECK(mpso::segment_free(g, lp(c), lp(Cell{1 + dx, 1 + dy, 1 + dz})) == box_free);
        }
  }
}

TEST_CASE("A* and Theta* on a small wall with a corner gap") {
  BitGrid g;
  g.reset(8, 8, 1);
  for (int y = 0; y < 7; ++y) g.set(4, y, 0);  // wall at x = 4, gap at y = 7
  const Cell s{0, 0, 0}, d{7, 0, 0};
  const auto a = mpso_bench::astar(g, s, d);
  const auto t = mpso_bench::theta_star(g, s, d);
  REQUIRE(a.found);
  REQUIRE(t.found);
  CHECK(path_valid(g, a.path));
  CHECK(path_valid(g, t.path));
  CHECK(t.length <= a.length + 1e-9);
  CHECK(t.length >= 7.0);
  // No corner cutting: the path must pass through row y = 7 at x = 4.
  bool through_gap = false;
  for (const Cell& c : a.path) through_gap = through_gap || (c.x == 4 && c.y == 7);
  CHECK(through_gap);
  // Sealed: close the gap.
  g.set(4, 7, 0);
  CHECK_FALSE(mpso_bench::astar(g, s, d).found);
  CHECK_FALSE(mpso_bench::theta_star(g, s, d).found);
}

TEST_CASE("A* reproduces the Moving AI A1 optima") {
  const std::string dir = MPSO_MOVINGAI_DIR;
  if (!mpso_test::movingai_a1_present(dir)) return;
  mpso_host::Scenario map;
  REQUIRE(mpso_host::load_movingai_map(dir + "/A1.3dmap", map) == "");
  std::vector<mpso_host::MovingAiRow> rows;
  REQUIRE(mpso_host::load_movingai_rows(dir + "/A1.3dmap.3dscen", dir + "/A1.3dmap", map.extent, rows) == "");
  REQUIRE(rows.size() == 10000U);
  BitGrid g;
  REQUIRE(mpso_host::fill_grid(map, g) == mpso::Status::kOk);
  // A small sample of short rows, so the test runs in seconds; the benchmark runs the full sample.
  int tested = 0;
  for (std::size_t i = 0; i < rows.size() && tested < 40; i += 7) {
    const auto& r = rows[i];
    if (r.optimal > 40.0 || r.heuristic_ratio < 1.05) continue;  // short and not a straight shot
    const auto a = mpso_bench::astar(g, r.start, r.goal);
    CAPTURE(i);
    REQUIRE(a.found);
    CHECK(std::fabs(a.length - r.optimal) <= 1e-6 * r.optimal);
    CHECK(path_valid(g, a.path));
    const auto t = mpso_bench::theta_star(g, r.start, r.goal);
    REQUIRE(t.found);
    CHECK(path_valid(g, t.path));
    CHECK(t.length <= a.length + 1e-6);
    ++tested;
  }
  CHECK(tested >= 20);
}
