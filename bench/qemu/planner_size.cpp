// The planner alone, for its .text/.data/.bss: one entry point that loads a
// paper environment and runs plan() with the tuned preset (what a firmware
// links). Its object file is measured with the target's size tool. Built
// three ways: with the guide scratch lent (MPSO_SIZE_SCRATCH=1, the default
// configuration: the guide's code and the scratch's .bss count), without
// (MPSO_SIZE_SCRATCH=0, the swarm alone), and with everything a firmware
// can link (MPSO_SIZE_EVERYTHING=1: the scratch, the flight-limit lattice
// and its 25^3 compact store, and replan()); the lattice's and the
// replan's code is linked only by the calls that use them (planner.hpp).
#include "mpso/mpso.hpp"

#ifndef MPSO_SIZE_SCRATCH
#define MPSO_SIZE_SCRATCH 1
#endif
#ifndef MPSO_SIZE_EVERYTHING
#define MPSO_SIZE_EVERYTHING 0
#endif

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

extern "C" int mpso_bench_plan(unsigned seed);

static Grid g_grid;
static Planner g_planner;
#if MPSO_SIZE_SCRATCH
static Planner::Scratch g_scratch;
#endif
#if MPSO_SIZE_EVERYTHING
static mpso::FlyableScratch<640, 25 * 25 * 25, 98, 640, mpso::FlyableCosts::kCompact> g_fly;
extern "C" int mpso_bench_replan(unsigned seed);
extern "C" int mpso_bench_replan(unsigned seed) {
  return static_cast<int>(g_planner.replan(g_grid, mpso::Cell{5, 5, 5}, seed));
}
#endif

extern "C" int mpso_bench_plan(unsigned seed) {
  if (mpso::load_environment(mpso::kPaperEnv2, g_grid) != mpso::Status::kOk) return -1;
#if MPSO_SIZE_SCRATCH
  Planner::Scratch* const scratch = &g_scratch;
#else
  Planner::Scratch* const scratch = nullptr;
#endif
#if MPSO_SIZE_EVERYTHING
  return static_cast<int>(g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(),
                                         seed, scratch, g_fly.get()));
#else
  return static_cast<int>(
      g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed, scratch));
#endif
}
