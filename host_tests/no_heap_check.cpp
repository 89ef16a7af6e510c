// Instantiates everything in the core, compiled with -fno-exceptions -fno-rtti;
// check_no_allocator.cmake then proves the object references no allocator.
#include "mpso/mpso.hpp"

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

extern "C" int mpso_freestanding_check(unsigned seed);

static Grid g_grid;
static mpso::ReachScratch<Grid> g_scratch;
static Planner g_planner;
static Planner::Scratch g_guide;
static mpso::FlyableScratch<1024, 25 * 25 * 25> g_fly;

extern "C" int mpso_freestanding_check(unsigned seed) {
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return -1;
  if (g_grid.inflate(0) != mpso::Status::kOk) return -1;
  const mpso::Status r = mpso::check_reachable(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, g_scratch);
  if (r != mpso::Status::kOk) return -1;
  const mpso::Status s = g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed);
  mpso::Params limited = mpso::tuned_preset();
  limited.max_climb_deg = 40.0F;
  limited.max_turn_deg = 75.0F;
  const mpso::Status f = g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, limited, seed, &g_guide,
                                        g_fly.get());
  return static_cast<int>(s) + static_cast<int>(f) + static_cast<int>(g_planner.best_point(1).x());
}
