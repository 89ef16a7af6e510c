# Hardening suite (issue 5): bounded work, status messages and refusals, stack bound.
# instantiate_core.cpp instantiates the whole core for the analysers (50-static-analysis.sh).
find_package(Threads REQUIRED)
add_executable(mpso_hardening_tests
  ${PROJECT_SOURCE_DIR}/host_tests/main.cpp
  instantiate_core.cpp
  test_bounded_work.cpp
  test_linear_work.cpp
  test_stack.cpp)
target_include_directories(mpso_hardening_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(mpso_hardening_tests PRIVATE mpso::core mpso::warnings doctest::doctest Threads::Threads)
add_test(NAME hardening_tests COMMAND mpso_hardening_tests)
set_tests_properties(hardening_tests PROPERTIES LABELS "hardening" TIMEOUT 600)
