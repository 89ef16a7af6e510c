// Static storage for suite_planner.hpp's objects (constant-initialised: .bss).
#include "support/suite_planner.hpp"

namespace mpso_test {

SuiteGrid g_suite_grid;
mpso::ReachScratch<SuiteGrid> g_suite_reach;
SuitePlanner::Scratch g_suite_guide;
SuitePlanner g_suite_planner;

}  // namespace mpso_test
