// The 12 x 10 x 8 grid both segment suites use (test_segment.cpp and
// test_segment_walk.cpp): one inline variable, so the core suite keeps a
// single copy in static storage (the small targets' RAM is counted).
#pragma once

#include "mpso/occupancy_grid.hpp"

namespace mpso_test {

using SegmentGrid = mpso::OccupancyGrid<12, 10, 8>;

inline SegmentGrid g_segment_world;

}  // namespace mpso_test
