// OMPL peers in the same box as the core: states are points of the cell-centre
// box [0, N-1]^3, a state is valid iff its lattice-rounded point is in a free
// cell, and a motion is valid iff mpso::segment_free holds between the two
// lattice-rounded end points (the core's exact rule). Paths are the planners'
// raw output: OMPL's path simplification is not run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mpso/vec3.hpp"
#include "mpso_bench/world.hpp"

namespace mpso_bench {

enum class OmplPlanner { kRrtConnect, kRrtStar, kInformedRrtStar, kBitStar };
constexpr OmplPlanner kOmplPlanners[] = {OmplPlanner::kRrtConnect, OmplPlanner::kRrtStar,
                                         OmplPlanner::kInformedRrtStar, OmplPlanner::kBitStar};
const char* ompl_planner_name(OmplPlanner p);

struct OmplResult {
  bool exact = false;                  // OMPL reported an exact solution
  std::vector<mpso::Vec3> path;        // lattice-rounded states, start .. goal
  double length = 0.0;                 // of `path`
  std::uint64_t collision_checks = 0;  // state + motion validity calls
  double solve_ms = 0.0;               // wall time of solve()
  double solve_cpu_ms = 0.0;           // thread CPU time of solve()
};

// Seeds OMPL's global RNG; call once, before the first run.
void ompl_seed(std::uint32_t seed);

// Plans on `grid` with a wall-time budget (seconds).
OmplResult run_ompl(const BitGrid& grid, const mpso::Cell& start, const mpso::Cell& goal, OmplPlanner which,
                    double budget_s);

}  // namespace mpso_bench
