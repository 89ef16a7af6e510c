// The swarm with flight limits beside the lattice's route (planner_swarm.hpp,
// required_progress()): on a generated city whose guide-seeded swarm stays
// just over the limits, its refinement shaving the excess by a sliver an
// iteration, the swarm gives way to the lattice's route instead of running
// to the iteration cap.
#include <doctest/doctest.h>

#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/worldgen.hpp"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 64>;

Grid g_grid;
Planner::Scratch g_guide;
mpso::FlyableScratch<1U << 16, 25 * 25 * 25> g_fly;
Planner g_planner;

}  // namespace

TEST_CASE("flight limits: a swarm that stays over the limits gives way to the lattice route, not the iteration cap") {
  const mpso_host::Scenario world = mpso_host::generate_urban(25, 9002U);
  REQUIRE(mpso_host::fill_grid(world, g_grid) == mpso::Status::kOk);
  mpso::Params p = mpso::tuned_preset();
  p.max_climb_deg = 40.0F;
  p.max_descent_deg = 30.0F;
  p.max_turn_deg = 75.0F;
  REQUIRE(g_planner.start(g_grid, world.start, world.goal, p, 1U, &g_guide, g_fly.get()) == mpso::Status::kOk);
  // The first iteration whose best path is flyable: the polished lattice
  // route's, once the swarm gave way (this swarm never gets there itself).
  // It was 200 (the swarm ran to its cap) before the rule.
  std::uint32_t first_flyable = 0;
  while (g_planner.step(1U) == mpso::Status::kRunning)
    if (first_flyable == 0U && g_planner.best_cost().feasible()) first_flyable = g_planner.progress().iteration;
  REQUIRE(g_planner.status() == mpso::Status::kOk);
  CHECK(g_planner.flyable_search_ran());
  CHECK(first_flyable > 10U);  // the swarm did run, over the limits, for more than a stall window
  CHECK(first_flyable <= 60U);
  CHECK(g_planner.best_cost().length < 33.3F);  // the polished route (33.22 cells), no worse than before
}
