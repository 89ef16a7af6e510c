// OMPL peers in the same box as the core: states are points of the cell-centre
// box [0, N-1]^3, a state is valid iff its lattice-rounded point is in a free
// cell, and a motion is valid iff mpso::segment_free holds between the two
// lattice-rounded end points (the core's exact rule).
//
// Each planner runs in two variants: raw (the planner's own path after the
// whole budget) and simplified ("+simplify": OMPL's PathSimplifier, as users
// run it, inside the same wall-time budget; see run_ompl).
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
// "ompl-rrtconnect", ...; with `simplified` "ompl-rrtconnect+simplify", ...
const char* ompl_planner_name(OmplPlanner p, bool simplified = false);

// Share of the wall-time budget the simplified variant gives to solve(); the
// simplifier gets the rest of the budget after solve() returns (RRT-Connect
// returns at its first path, so it leaves most of the budget to the simplifier).
// The simplifier converges in about 0.1 ms on the bench's paths: 10 % is enough
// from 10 ms up; at 1 ms the deadline may stop it (its path so far is kept).
// 0.75 and 0.5 were tried on urban 25^3/64^3: no better at 1 ms, worse above.
constexpr double kOmplPlanShare = 0.9;

struct OmplResult {
  bool exact = false;                  // OMPL reported an exact solution
  std::vector<mpso::Vec3> path;        // lattice-rounded states, start .. goal
  double length = 0.0;                 // of `path`
  std::uint64_t collision_checks = 0;  // state + motion validity calls (+ the simplifier's exact re-checks)
  double solve_ms = 0.0;               // wall time of solve() (+ simplification): the whole budgeted work
  double solve_cpu_ms = 0.0;           // thread CPU time of the same
  // Simplified variant only:
  double plan_ms = 0.0;       // wall time of solve() alone
  double raw_length = 0.0;    // the planner's path before simplification
  int kept_steps = 0;         // simplifier calls whose result was kept
  int rejected_steps = 0;     // ... reverted: the result was not collision-free under the exact rule
  int late_steps = 0;         // ... reverted: the call ended after the deadline
  // How simplification ended: converged (OMPL's own stop), deadline (stopped by
  // the budget), no-time (solve() left nothing of the budget), no-path; with
  // "-unchanged" appended when the returned path is the planner's own.
  std::string outcome;
};

// Seeds OMPL's global RNG; call once, before the first run.
void ompl_seed(std::uint32_t seed);

// Plans on `grid` with a wall-time budget (seconds). With `simplify`, solve()
// gets plan_share of the budget and OMPL's PathSimplifier the rest; the path
// handed back is the last one that was collision-free under the exact segment
// rule before the deadline (the planner's own path if no simplification step
// passed).
OmplResult run_ompl(const BitGrid& grid, const mpso::Cell& start, const mpso::Cell& goal, OmplPlanner which,
                    double budget_s, bool simplify = false, double plan_share = kOmplPlanShare);

}  // namespace mpso_bench
