#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>

#include "mpso/occupancy_grid.hpp"
#include "mpso/reachability.hpp"
#include "mpso/xorshift.hpp"

using Grid = mpso::OccupancyGrid<9, 9, 9>;

TEST_CASE("reachability: open, walled with a hole, sealed, edge-only contact") {
  Grid g;
  mpso::ReachScratch<Grid> scratch;
  const mpso::Cell s{1, 1, 1}, d{7, 7, 7};
  CHECK(mpso::check_reachable(g, s, d, scratch) == mpso::Status::kOk);

  g.fill_box({{4, 0, 0}, {4, 8, 8}});  // a wall across x = 4
  CHECK(mpso::check_reachable(g, s, d, scratch) == mpso::Status::kUnreachable);
  g.set(4, 8, 8, false);  // one hole in the far corner: reachable
  CHECK(mpso::check_reachable(g, s, d, scratch) == mpso::Status::kOk);

  // Two free cells that touch only along an edge, or at a corner, do not
  // connect: a segment between them touches the occupied cells beside it.
  Grid solid;
  solid.fill_box({{0, 0, 0}, {8, 8, 8}});
  solid.set(1, 1, 1, false);
  solid.set(2, 2, 1, false);  // edge contact with (1,1,1)
  CHECK(mpso::check_reachable(solid, {1, 1, 1}, {2, 2, 1}, scratch) == mpso::Status::kUnreachable);
  solid.set(3, 3, 2, false);  // corner contact with (2,2,1)
  CHECK(mpso::check_reachable(solid, {2, 2, 1}, {3, 3, 2}, scratch) == mpso::Status::kUnreachable);
  solid.set(2, 1, 1, false);  // a face-connected cell joins the first two
  CHECK(mpso::check_reachable(solid, {1, 1, 1}, {2, 2, 1}, scratch) == mpso::Status::kOk);

  g.clear();
  g.fill_box({{6, 6, 6}, {8, 8, 8}});
  g.set(7, 7, 7, false);  // goal sealed inside a shell
  CHECK(mpso::check_reachable(g, s, d, scratch) == mpso::Status::kUnreachable);
}

TEST_CASE("reachability validates its end points") {
  Grid g;
  mpso::ReachScratch<Grid> scratch;
  g.set(2, 2, 2);
  CHECK(mpso::check_reachable(g, {-1, 0, 0}, {3, 3, 3}, scratch) == mpso::Status::kStartOutsideGrid);
  CHECK(mpso::check_reachable(g, {0, 0, 0}, {3, 9, 3}, scratch) == mpso::Status::kGoalOutsideGrid);
  CHECK(mpso::check_reachable(g, {2, 2, 2}, {3, 3, 3}, scratch) == mpso::Status::kStartBlocked);
  CHECK(mpso::check_reachable(g, {3, 3, 3}, {2, 2, 2}, scratch) == mpso::Status::kGoalBlocked);
}

namespace {

// Rows of three words, and an extent below the capacity in every axis.
using Wide = mpso::OccupancyGrid<70, 6, 5>;
Wide g_wide;
mpso::ReachScratch<Wide> g_wide_scratch;

// Plain 6-connected breadth-first search over the extent (small statics:
// the suite also runs on a 128 KiB microcontroller).
bool flood(const Wide& g, const mpso::Cell& s, const mpso::Cell& d) {
  static std::uint16_t queue[Wide::kCellCount];
  static bool seen[Wide::kCellCount];
  for (bool& b : seen) b = false;
  const auto index = [](const mpso::Cell& c) {
    return (static_cast<std::size_t>(c.z) * 6U + static_cast<std::size_t>(c.y)) * 70U + static_cast<std::size_t>(c.x);
  };
  const auto cell = [](std::size_t i) {
    return mpso::Cell{static_cast<int>(i % 70U), static_cast<int>((i / 70U) % 6U), static_cast<int>(i / 420U)};
  };
  std::size_t head = 0, tail = 0;
  queue[tail++] = static_cast<std::uint16_t>(index(s));
  seen[index(s)] = true;
  while (head < tail) {
    const mpso::Cell c = cell(queue[head++]);
    if (c == d) return true;
    const mpso::Cell n[6] = {{c.x - 1, c.y, c.z}, {c.x + 1, c.y, c.z}, {c.x, c.y - 1, c.z},
                             {c.x, c.y + 1, c.z}, {c.x, c.y, c.z - 1}, {c.x, c.y, c.z + 1}};
    for (const mpso::Cell& q : n) {
      if (g.blocked(q) || seen[index(q)]) continue;
      seen[index(q)] = true;
      queue[tail++] = static_cast<std::uint16_t>(index(q));
    }
  }
  return false;
}

}  // namespace

TEST_CASE("reachability agrees with a breadth-first search on random worlds, rows of several words") {
  mpso::Xorshift32 rng(1212U);
  int reachable = 0, unreachable = 0, across = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Extents that end inside a word, on a word boundary (32, 64) and at the capacity.
    const int exs[] = {70, 64, 65, 33, 32, 31, 5};
    const int ex = exs[rng.below(7U)];
    const int ey = 1 + static_cast<int>(rng.below(6U));
    const int ez = 1 + static_cast<int>(rng.below(5U));
    REQUIRE(g_wide.reset(ex, ey, ez) == mpso::Status::kOk);
    const std::uint32_t density = 20U + rng.below(50U);  // percent
    for (int z = 0; z < ez; ++z)
      for (int y = 0; y < ey; ++y)
        for (int x = 0; x < ex; ++x)
          if (rng.below(100U) < density) g_wide.set(x, y, z);
    const mpso::Cell s{static_cast<int>(rng.below(static_cast<std::uint32_t>(ex))),
                       static_cast<int>(rng.below(static_cast<std::uint32_t>(ey))),
                       static_cast<int>(rng.below(static_cast<std::uint32_t>(ez)))};
    const mpso::Cell d{static_cast<int>(rng.below(static_cast<std::uint32_t>(ex))),
                       static_cast<int>(rng.below(static_cast<std::uint32_t>(ey))),
                       static_cast<int>(rng.below(static_cast<std::uint32_t>(ez)))};
    g_wide.set(s, false);
    g_wide.set(d, false);
    const bool expected = flood(g_wide, s, d);
    std::uint64_t work = 0U;
    CAPTURE(trial);
    CHECK(mpso::check_reachable(g_wide, s, d, g_wide_scratch, &work) ==
          (expected ? mpso::Status::kOk : mpso::Status::kUnreachable));
    const std::uint64_t words = static_cast<std::uint64_t>((ex + 31) / 32) * static_cast<std::uint64_t>(ey * ez);
    CHECK(work <= 16U * words + 1U);
    (expected ? reachable : unreachable) += 1;
    across += expected && s.x / 32 != d.x / 32 ? 1 : 0;
  }
  CHECK(reachable > 50);
  CHECK(unreachable > 50);
  CHECK(across > 10);
}
