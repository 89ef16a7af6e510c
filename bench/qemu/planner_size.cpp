// The planner alone, for its .text/.data/.bss: one entry point that loads a
// paper environment and runs plan() with the tuned preset (what a firmware
// links). Its object file is measured with the target's size tool. Built
// twice: with the guide scratch lent (MPSO_SIZE_SCRATCH=1, the default
// configuration: the guide's code and the scratch's .bss count) and without
// (MPSO_SIZE_SCRATCH=0, the swarm alone).
#include "mpso/mpso.hpp"

#ifndef MPSO_SIZE_SCRATCH
#define MPSO_SIZE_SCRATCH 1
#endif

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

extern "C" int mpso_bench_plan(unsigned seed);

static Grid g_grid;
static Planner g_planner;
#if MPSO_SIZE_SCRATCH
static Planner::Scratch g_scratch;
#endif

extern "C" int mpso_bench_plan(unsigned seed) {
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return -1;
#if MPSO_SIZE_SCRATCH
  Planner::Scratch* const scratch = &g_scratch;
#else
  Planner::Scratch* const scratch = nullptr;
#endif
  return static_cast<int>(
      g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed, scratch));
}
