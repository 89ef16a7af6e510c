# Instruction benchmarks under qemu (added by port/ in cross builds); run
# bench/qemu/run.sh for the table in bench/qemu/results.md (and results.csv).
# Its smoke test, bench_qemu_smoke, is in host_tests/bench/.
add_executable(mpso_qemu_bench bench.cpp)
target_link_libraries(mpso_qemu_bench PRIVATE mpso::core mpso::warnings mpso::platform)

# The planner's own code and data, at the build's optimisation and at -Os,
# with the guide scratch lent (the default) and without it (the swarm alone).
set(mpso_size_objects "")
foreach(variant IN ITEMS scratch alone)
  foreach(opt IN ITEMS o3 os)
    set(name mpso_planner_size_${variant}_${opt})
    add_library(${name} OBJECT planner_size.cpp)
    target_link_libraries(${name} PRIVATE mpso::core mpso::warnings)
    if(variant STREQUAL "scratch")
      target_compile_definitions(${name} PRIVATE MPSO_SIZE_SCRATCH=1)
    else()
      target_compile_definitions(${name} PRIVATE MPSO_SIZE_SCRATCH=0)
    endif()
    if(opt STREQUAL "os")
      target_compile_options(${name} PRIVATE -Os)
    endif()
    list(APPEND mpso_size_objects ${name})
  endforeach()
endforeach()
# Everything a firmware can link: the scratch, the flight-limit lattice and replan().
add_library(mpso_planner_size_everything_o3 OBJECT planner_size.cpp)
target_link_libraries(mpso_planner_size_everything_o3 PRIVATE mpso::core mpso::warnings)
target_compile_definitions(mpso_planner_size_everything_o3 PRIVATE MPSO_SIZE_SCRATCH=1 MPSO_SIZE_EVERYTHING=1)
list(APPEND mpso_size_objects mpso_planner_size_everything_o3)
add_custom_target(mpso_bench_all ALL DEPENDS mpso_qemu_bench ${mpso_size_objects})
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bench-files.txt CONTENT
"bench=$<TARGET_FILE:mpso_qemu_bench>
planner_object=$<TARGET_OBJECTS:mpso_planner_size_scratch_o3>
planner_object_os=$<TARGET_OBJECTS:mpso_planner_size_scratch_os>
planner_alone_object=$<TARGET_OBJECTS:mpso_planner_size_alone_o3>
planner_alone_object_os=$<TARGET_OBJECTS:mpso_planner_size_alone_os>
planner_everything_object=$<TARGET_OBJECTS:mpso_planner_size_everything_o3>
size=${CMAKE_SIZE}
")

if(MPSO_BOARD MATCHES "^mps2-")
  # PC-sampling profile of one plan (bench/qemu/profile.sh); its 800 KB sample
  # buffer needs the mps2 boards' 4 MB of RAM.
  add_executable(mpso_qemu_profile profile.cpp)
  target_link_libraries(mpso_qemu_profile PRIVATE mpso::core mpso::warnings mpso::platform)
  target_compile_options(mpso_qemu_profile PRIVATE -g)
endif()
