// The repair of a waypoint inside an obstacle, white-box through the public
// API: a one-particle, one-waypoint planner with the straight-line seed puts
// its waypoint at the midpoint M of S and D, in a grid that is blocked except
// for S, D and the cells a case frees. The first evaluation (step(1)) shows
// where settle() left the waypoint: repaired to a free cell's centre, or
// still at M. A search radius one short, or a Euclidean instead of a
// Chebyshev reach, changes that.
#include <doctest/doctest.h>

#include <cstdint>

#include "mpso/mpso.hpp"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
// Room for 2 waypoints, 1 used: with MaxWaypoints = 1, GCC 12 warns
// (-Warray-bounds, an error here) about sort_along_route's loop, which never
// runs for n = 1.
using Planner = mpso::Planner<Grid, 1, 2>;

// Static storage: too big for a target's test stack.
Grid g_grid;
Planner g_planner;

// S and D are Chebyshev distance 10 from M: no repair up to radius 9 finds them.
constexpr mpso::Cell kStart{2, 12, 12};
constexpr mpso::Cell kGoal{22, 12, 12};
constexpr mpso::Cell kMid{12, 12, 12};
constexpr int kMaxTestedRadius = 9;

mpso::Cell offset(int dx, int dy, int dz) { return mpso::Cell{kMid.x + dx, kMid.y + dy, kMid.z + dz}; }

// Where the only waypoint is after the first evaluation, with `free_cells`
// the only free cells besides S and D.
mpso::Vec3 waypoint_after_repair(mpso::Params params, const mpso::Cell* free_cells, int count) {
  g_grid.reset(25, 25, 25);
  g_grid.fill_box(mpso::CellBox{{0, 0, 0}, {24, 24, 24}});
  g_grid.set(kStart, false);
  g_grid.set(kGoal, false);
  for (int i = 0; i < count; ++i) g_grid.set(free_cells[i], false);
  params.particles = 1;
  params.waypoints = 1;
  params.straight_line_particle = true;
  REQUIRE(g_planner.start(g_grid, kStart, kGoal, params, 1U) == mpso::Status::kOk);
  CHECK(g_planner.step(1) == mpso::Status::kRunning);
  REQUIRE(g_planner.progress().evaluations == 1U);
  REQUIRE(g_planner.best_point_count() == 3);
  return g_planner.best_point(1);
}

mpso::Params with_radius(int r) {
  mpso::Params p = mpso::paper_preset();
  p.repair_radius = static_cast<std::uint8_t>(r);
  return p;
}

}  // namespace

TEST_CASE("repair: the straight-line waypoint starts at M, inside the obstacle") {
  // The premise of the other cases: with no free cell nearby it stays at M.
  const mpso::Vec3 w = waypoint_after_repair(with_radius(kMaxTestedRadius), nullptr, 0);
  CHECK(w == mpso::cell_centre(kMid));
  CHECK(g_planner.best_cost().blocked_cells > 0U);
}

TEST_CASE("repair: a free cell at Chebyshev distance r is reached with radius r, not r - 1") {
  for (int r = 1; r <= kMaxTestedRadius; ++r) {
    // Face centres (the shell's x = -r / x = r stride), an edge and a corner
    // (Euclidean distance r * sqrt(3): only a Chebyshev reach gets there).
    const mpso::Cell cells[] = {offset(r, 0, 0), offset(-r, 0, 0), offset(0, r, 0), offset(0, 0, -r),
                                offset(r, -r, 0), offset(r, -r, r), offset(-r, r, -r)};
    for (const mpso::Cell& f : cells) {
      CAPTURE(r);
      CAPTURE(f.x);
      CAPTURE(f.y);
      CAPTURE(f.z);
      CHECK(waypoint_after_repair(with_radius(r), &f, 1) == mpso::cell_centre(f));
      CHECK(g_planner.best_cost().blocked_cells > 0U);  // S and D are walled in: the cost still collides
      CHECK(waypoint_after_repair(with_radius(r - 1), &f, 1) == mpso::cell_centre(kMid));
    }
  }
}

TEST_CASE("repair: the first shell with a free cell wins, then the nearest in it by Euclidean distance") {
  // A corner of shell 2 (distance sqrt(12)) beats a face centre of shell 3 (distance 3).
  const mpso::Cell shells[] = {offset(2, 2, 2), offset(3, 0, 0)};
  CHECK(waypoint_after_repair(with_radius(3), shells, 2) == mpso::cell_centre(shells[0]));
  // Within shell 2 the nearer cell wins although the shell's scan meets the other first (dz = -2).
  const mpso::Cell same_shell[] = {offset(2, 2, -2), offset(0, -2, 1)};
  CHECK(waypoint_after_repair(with_radius(2), same_shell, 2) == mpso::cell_centre(same_shell[1]));
}

TEST_CASE("repair: the paper preset searches radius 4 (README, Repair), plain PSO does not repair") {
  // Through the preset's own value, not with_radius(): a changed radius in
  // params.hpp fails here.
  const mpso::Cell at4 = offset(4, -4, 4);
  CHECK(waypoint_after_repair(mpso::paper_preset(), &at4, 1) == mpso::cell_centre(at4));
  const mpso::Cell at5 = offset(5, -5, 5);
  CHECK(waypoint_after_repair(mpso::paper_preset(), &at5, 1) == mpso::cell_centre(kMid));
  CHECK(waypoint_after_repair(mpso::tuned_preset(), &at4, 1) == mpso::cell_centre(at4));
  const mpso::Cell at1 = offset(1, 0, 0);
  CHECK(waypoint_after_repair(mpso::plain_pso_preset(), &at1, 1) == mpso::cell_centre(kMid));
}
