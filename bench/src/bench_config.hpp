// What one mpso-bench run does: the families, their counts and sizes, the
// budgets, where the CSV files go. Set by the command line (command_line.cpp).
#pragma once

#include <string>
#include <vector>

#if MPSO_BENCH_HAVE_OMPL
#include "ompl_runner.hpp"
#endif

namespace mpso_bench {

#if MPSO_BENCH_HAVE_OMPL
constexpr double kPlanShare = kOmplPlanShare;
#else
constexpr double kPlanShare = 0.0;  // no OMPL peers
#endif

constexpr const char* kFamilies[] = {"paper", "urban", "walls", "sealed", "slabs", "movingai", "scaling"};

struct Config {
  // Never a committed folder by default: bench/run.sh writes bench/results only when asked.
  std::string out = "mpso-bench-out";
  std::string movingai_dir = MPSO_MOVINGAI_DIR;
  bool quick = false;
  bool progress = true;  // only when stderr is a terminal, and not with --no-progress
  bool ompl = true;
  std::vector<int> sizes{25, 64, 128};
  int urban = 50;
  int walls = 50;
  int sealed = 5;
  int slabs = 50;
  int first = 0;  // seed of the first generated world per family and size
  int walls_max_edge = 64;   // walls at 128^3 cost Theta* minutes per world
  int sealed_max_edge = 64;  // a sealed goal makes the grid searches fill the whole world
  int movingai_stride = 100;  // every K-th row; 0 = skip
  int movingai_first = 0;     // the first row sampled
  int movingai_limit = 0;     // at most this many rows (0 = all sampled)
  double movingai_max_optimal = 0.0;  // only rows up to this optimal length (0 = all)
  std::vector<int> scaling_sizes{25, 32, 48, 64, 96, 128, 192, 256};
  int scaling = 2;
  int repeats = 3;
  std::vector<double> budgets_ms{1.0, 10.0, 100.0};
  double ompl_plan_share = kPlanShare;  // simplified OMPL variants: share of the budget for solve()
  // Scratch is lent on grids up to this many cells (0: every grid, the default,
  // as mpso-plan does).
  double guide_max_cells = 0.0;
  std::string families = "paper,urban,walls,sealed,slabs,movingai,scaling";
  bool has(const std::string& f) const { return ("," + families + ",").find("," + f + ",") != std::string::npos; }
};

}  // namespace mpso_bench
