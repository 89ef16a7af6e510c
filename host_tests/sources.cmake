# The doctest suite of the core: the same sources build for the host and, cross-compiled, for every target.
set(MPSO_CORE_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/test_status.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_occupancy_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_xorshift.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_segment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_segment_walk.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_reachability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_guide_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_repair.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_flight_limits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_replan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support/suite_planner.cpp
)
