// Root of the static stack analysis (toolchains/analysis/stack_usage.py): a
// full plan of the paper configuration, as a flight build would call it.
// Compiled with -fstack-usage -fcallgraph-info=su; the script sums the frames
// along the deepest call chain from mpso_stack_root.
#include "mpso/mpso.hpp"

using StackGrid = mpso::OccupancyGrid<25, 25, 25>;
using StackPlanner = mpso::Planner<StackGrid, 10, 8>;

extern "C" int mpso_stack_root(unsigned seed);

namespace {
StackGrid g_grid;
mpso::ReachScratch<StackGrid> g_scratch;
StackPlanner g_planner;
StackPlanner::Scratch g_guide;
}  // namespace

extern "C" int mpso_stack_root(unsigned seed) {
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return -1;
  if (g_grid.inflate(1) != mpso::Status::kOk) return -1;
  if (mpso::check_reachable(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, g_scratch) != mpso::Status::kOk) {
    return -1;
  }
  const mpso::Status s =
      g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed, &g_guide);
  // A replan from the start's neighbour, so its frames are in the graph too.
  const mpso::Status r = g_planner.replan(g_grid, mpso::Cell{3, 2, 2}, seed);
  return static_cast<int>(s) + static_cast<int>(r) + static_cast<int>(g_planner.best_point(1).x());
}
