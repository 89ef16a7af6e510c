# Benchmarks (issue 4): exact grid references, the MPSO presets, plain PSO and
# OMPL peers, run by mpso-bench; bench/run.sh writes bench/results/.
add_library(mpso_bench_refs INTERFACE)
add_library(mpso::bench_refs ALIAS mpso_bench_refs)
target_include_directories(mpso_bench_refs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpso_bench_refs INTERFACE mpso::core)

set(MPSO_MOVINGAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/movingai" CACHE PATH "Moving AI A1 map and scenarios")

if(BUILD_TESTING)
  find_package(doctest REQUIRED)
  add_executable(mpso_bench_tests tests/test_grid_search.cpp)
  target_link_libraries(mpso_bench_tests PRIVATE mpso::bench_refs mpso::warnings doctest::doctest)
  target_compile_definitions(mpso_bench_tests PRIVATE MPSO_MOVINGAI_DIR="${MPSO_MOVINGAI_DIR}")
  add_test(NAME bench_grid_references COMMAND mpso_bench_tests)
endif()
