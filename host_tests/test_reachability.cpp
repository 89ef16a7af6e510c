#include <doctest/doctest.h>

#include "mpso/occupancy_grid.hpp"
#include "mpso/reachability.hpp"

using Grid = mpso::OccupancyGrid<9, 9, 9>;

TEST_CASE("reachability: open, walled with a hole, sealed, edge-only contact") {
  Grid g, scratch;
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
  Grid g, scratch;
  g.set(2, 2, 2);
  CHECK(mpso::check_reachable(g, {-1, 0, 0}, {3, 3, 3}, scratch) == mpso::Status::kStartOutsideGrid);
  CHECK(mpso::check_reachable(g, {0, 0, 0}, {3, 9, 3}, scratch) == mpso::Status::kGoalOutsideGrid);
  CHECK(mpso::check_reachable(g, {2, 2, 2}, {3, 3, 3}, scratch) == mpso::Status::kStartBlocked);
  CHECK(mpso::check_reachable(g, {3, 3, 3}, {2, 2, 2}, scratch) == mpso::Status::kGoalBlocked);
}
