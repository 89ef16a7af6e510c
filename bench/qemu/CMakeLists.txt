# Instruction benchmarks under qemu (added by port/ in cross builds); run
# bench/qemu/run.sh for the table in bench/qemu/results.md.
add_executable(mpso_qemu_bench bench.cpp)
target_link_libraries(mpso_qemu_bench PRIVATE mpso::core mpso::warnings mpso::platform)

# The planner's own code and data, at the build's optimisation and at -Os.
add_library(mpso_planner_size OBJECT planner_size.cpp)
target_link_libraries(mpso_planner_size PRIVATE mpso::core mpso::warnings)
add_library(mpso_planner_size_os OBJECT planner_size.cpp)
target_link_libraries(mpso_planner_size_os PRIVATE mpso::core mpso::warnings)
target_compile_options(mpso_planner_size_os PRIVATE -Os)
add_custom_target(mpso_bench_all ALL DEPENDS mpso_qemu_bench mpso_planner_size mpso_planner_size_os)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bench-files.txt CONTENT
"bench=$<TARGET_FILE:mpso_qemu_bench>
planner_object=$<TARGET_OBJECTS:mpso_planner_size>
planner_object_os=$<TARGET_OBJECTS:mpso_planner_size_os>
size=${CMAKE_SIZE}
")

if(BUILD_TESTING)
  add_test(NAME bench_qemu_smoke COMMAND mpso_qemu_bench quick)
  set_tests_properties(bench_qemu_smoke PROPERTIES PASS_REGULAR_EXPRESSION "preset=tuned seed=1 status=ok")
endif()

if(MPSO_BOARD MATCHES "^mps2-")
  # PC-sampling profile of one plan (bench/qemu/profile.sh); its 800 KB sample
  # buffer needs the mps2 boards' 4 MB of RAM.
  add_executable(mpso_qemu_profile profile.cpp)
  target_link_libraries(mpso_qemu_profile PRIVATE mpso::core mpso::warnings mpso::platform)
  target_compile_options(mpso_qemu_profile PRIVATE -g)
endif()
