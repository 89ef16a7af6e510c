// The core suite's one grid, guide scratch and planner of the paper's size,
// shared by test_planner.cpp, test_replan.cpp and test_flight_limits.cpp (its
// grid and scratch): the suite also runs on a
// 128 KB target (stm32f405), whose RAM holds one set beside doctest's heap.
#pragma once

#include "mpso/mpso.hpp"

namespace mpso_test {

using SuiteGrid = mpso::OccupancyGrid<25, 25, 25>;
using SuitePlanner = mpso::Planner<SuiteGrid, 10, 8>;

extern SuiteGrid g_suite_grid;
extern mpso::ReachScratch<SuiteGrid> g_suite_reach;
extern SuitePlanner::Scratch g_suite_guide;
extern SuitePlanner g_suite_planner;

}  // namespace mpso_test
