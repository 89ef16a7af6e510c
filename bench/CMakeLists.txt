# Benchmarks (issue 4): exact grid references, the MPSO presets, plain PSO and
# OMPL peers, run by mpso-bench; bench/run.sh writes bench/results/. The tests
# (grid references, the harness's smoke run) are in host_tests/bench/.
add_library(mpso_bench_refs INTERFACE)
add_library(mpso::bench_refs ALIAS mpso_bench_refs)
target_include_directories(mpso_bench_refs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Worlds are the host's Scenarios (port/host/scenario), filled into both grids by its fill_grid().
target_link_libraries(mpso_bench_refs INTERFACE mpso::core mpso::scenario)

set(MPSO_MOVINGAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/movingai" CACHE PATH "Moving AI A1 map and scenarios")

# The harness. OMPL is optional: without it the OMPL columns are left out.
find_package(ompl QUIET)
add_executable(mpso-bench src/main.cpp src/command_line.cpp src/families.cpp src/runners.cpp src/bench_output.cpp
                          src/measuring.cpp)
# mpso_host_cli: the tools' command-line support (CLI11, port/host/src/cli_support.hpp).
target_link_libraries(mpso-bench PRIVATE mpso::bench_refs mpso_host_cli mpso::warnings)
target_compile_definitions(mpso-bench PRIVATE MPSO_MOVINGAI_DIR="${MPSO_MOVINGAI_DIR}")
if(ompl_FOUND OR OMPL_FOUND)
  target_sources(mpso-bench PRIVATE src/ompl_runner.cpp)
  target_include_directories(mpso-bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Only libompl itself: its Boost and ODE dependencies come with it at run time
  # (Debian ships their .so links only with the -dev packages).
  list(GET OMPL_LIBRARIES 0 MPSO_BENCH_OMPL_LIB)
  target_link_libraries(mpso-bench PRIVATE ${MPSO_BENCH_OMPL_LIB})
  target_compile_definitions(mpso-bench PRIVATE MPSO_BENCH_HAVE_OMPL=1)
else()
  message(STATUS "OMPL not found: mpso-bench builds without the OMPL peers")
  target_compile_definitions(mpso-bench PRIVATE MPSO_BENCH_HAVE_OMPL=0)
endif()

# The replan bar (issue 18): C flight code against the C API built for 64^3
# grids and 32 waypoints (the same mpso_c.cpp with other capacities), and an
# independent path check from host_tests/support. bench/replan/run.py runs it.
add_library(mpso_c64 STATIC ${PROJECT_SOURCE_DIR}/core/c_api/mpso_c.cpp)
target_include_directories(mpso_c64 PUBLIC ${PROJECT_SOURCE_DIR}/core/c_api/include ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(mpso_c64 PRIVATE mpso::core)
target_compile_definitions(mpso_c64 PUBLIC MPSO_C_GRID_X=64 MPSO_C_GRID_Y=64 MPSO_C_GRID_Z=64 MPSO_C_MAX_PARTICLES=10
                                           MPSO_C_MAX_WAYPOINTS=32 MPSO_C_INSTANCES=1 MPSO_C_FLYABLE_NODES=0)
add_executable(mpso-replan-bar replan/replan_bar.c replan/path_check.cpp)
target_include_directories(mpso-replan-bar PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(mpso-replan-bar PRIVATE mpso_c64 mpso::warnings m)
# The same replan cases on the Moving AI A1 map (the core directly, at A1's
# capacity); bench/replan/run.py --family movingai runs it.
add_executable(mpso-replan-a1 replan/replan_a1.cpp)
target_include_directories(mpso-replan-a1 PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(mpso-replan-a1 PRIVATE mpso::core mpso::scenario mpso::warnings)
