// The guide waves on an extent that ends exactly on a word boundary below
// the capacity (x extent 32 or 64 in rows of 2 or 3 words): the words past
// the extent's last word are all outside it. A wave that labelled them went
// round every obstacle through the unused capacity, then the trace could not
// follow its own labels and the planner stopped with "proven unreachable" on
// a reachable world (found with a 32^3 serpentine maze in the 64^3 capacity).
#include <doctest/doctest.h>

#include <cstdint>

#include "mpso/guide_path.hpp"
#include "mpso/occupancy_grid.hpp"
#include "mpso/params.hpp"
#include "mpso/planner.hpp"

namespace {

// Row y = 0 and y = 2 free, y = 1 a wall with one gap at x = 0; start and
// goal at the far end (x = ex - 1) of rows 2 and 0: the only route runs
// the length of both rows, 2 (ex - 1) + 2 face moves, and as many with 26
// moves (the gap's diagonals are cut by the wall's corner).
template <class G>
void corridor_world(G& g, int ex) {
  REQUIRE(g.reset(ex, 3, 1) == mpso::Status::kOk);
  g.fill_box(mpso::CellBox{{1, 1, 0}, {ex - 1, 1, 0}});
}

template <class G>
bool label_outside_extent(const mpso::GuideScratch<G>& s, const mpso::Cell& e) {
  for (int z = 0; z < G::kCapacityZ; ++z)
    for (int y = 0; y < G::kCapacityY; ++y)
      for (int x = 0; x < G::kCapacityX; ++x) {
        if (x < e.x && y < e.y && z < e.z) continue;
        const std::size_t i = G::Plane::bit_index(x, y, z);
        if (s.low.get(i) || s.high.get(i)) return true;
      }
  return false;
}

template <class G>
void check_waves(int ex) {
  static G grid;
  static mpso::GuideScratch<G> scratch;
  corridor_world(grid, ex);
  const mpso::Cell start{ex - 1, 2, 0}, goal{ex - 1, 0, 0};
  for (const mpso::GuideMoves moves : {mpso::GuideMoves::kFaces, mpso::GuideMoves::kAll}) {
    CAPTURE(ex);
    CAPTURE(static_cast<int>(moves));
    mpso::GuideWave<G> wave;
    wave.begin(grid, goal, scratch, moves);
    for (int layer = 0; layer < 1000 && wave.grow(start); ++layer) {
    }
    REQUIRE(wave.reached_start());
    CHECK(wave.layers() == static_cast<std::uint32_t>(2 * (ex - 1) + 2));
    CHECK_FALSE(label_outside_extent(scratch, grid.extent()));
    CHECK(wave.turn_count(start, goal) >= 0);
  }
  // The planner: the route fits its 8 waypoints, so the tuned search is kOk.
  static mpso::Planner<G, 10, 8> planner;
  CHECK(planner.plan(grid, start, goal, mpso::tuned_preset(), 1U, &scratch) == mpso::Status::kOk);
  CHECK(planner.progress().stop_reason != mpso::StopReason::kProvenUnreachable);
}

}  // namespace

TEST_CASE("guide waves stay inside an extent that ends on a word boundary below the capacity") {
  check_waves<mpso::OccupancyGrid<64, 4, 2>>(32);
  check_waves<mpso::OccupancyGrid<96, 4, 2>>(32);
  check_waves<mpso::OccupancyGrid<96, 4, 2>>(64);
  check_waves<mpso::OccupancyGrid<96, 4, 2>>(70);  // ends inside a word: worked before
}
