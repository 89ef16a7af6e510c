# The limit-aware lattice search against an exhaustive reference written apart
# from the core (support/flyable_reference.hpp, which has its own tests here).
# Host only: the reference uses the heap.
add_executable(mpso_flyable_tests
  ${PROJECT_SOURCE_DIR}/host_tests/main.cpp
  ${PROJECT_SOURCE_DIR}/host_tests/support/test_flyable_reference.cpp
  test_flyable_search.cpp)
target_include_directories(mpso_flyable_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(mpso_flyable_tests PRIVATE mpso::core doctest::doctest)
# mpso::warnings without -Wconversion/-Wsign-conversion: the reference
# indexes std::array<int, 3> with ints throughout (0..2, or cells in range).
target_compile_options(mpso_flyable_tests PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
add_test(NAME flyable_tests COMMAND mpso_flyable_tests)
set_tests_properties(flyable_tests PROPERTIES LABELS unit TIMEOUT 600)
