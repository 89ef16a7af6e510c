// The planner alone, for its .text/.data/.bss: one entry point that loads a
// paper environment and runs plan() with the tuned preset (what a firmware
// links). Its object file is measured with the target's size tool.
#include "mpso/mpso.hpp"

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

extern "C" int mpso_bench_plan(unsigned seed);

static Grid g_grid;
static Planner g_planner;

extern "C" int mpso_bench_plan(unsigned seed) {
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return -1;
  return static_cast<int>(g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed));
}
