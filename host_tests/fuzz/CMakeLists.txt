# Fuzz targets (libFuzzer, clang) and their replay tests (any compiler).
#
#   MPSO_FUZZ=ON         builds fuzz_<name> with -fsanitize=fuzzer (clang only);
#                        toolchains/test.d/40-fuzz.sh runs them (preset "fuzz").
#   MPSO_FUZZ_REPLAY=ON  builds fuzz_<name>_replay (the same entry point with
#                        replay_main.cpp) and runs the committed corpus and every
#                        regression input as ctests (preset "sanitize" turns it on).
# Both are off in the normal host build, which this folder then leaves alone.
option(MPSO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(MPSO_FUZZ_REPLAY "Replay the fuzz corpus and regression inputs as ctests" OFF)
option(MPSO_SANITIZED "The whole build uses ASan/UBSan (set by the sanitize and fuzz presets)" OFF)

if(MPSO_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MPSO_FUZZ needs clang (libFuzzer); use the \"fuzz\" preset")
endif()
if(MPSO_FUZZ)
  add_custom_target(mpso_fuzz_targets)
endif()

set(MPSO_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# mpso_fuzz_target(<name> <source> <libraries...>)
function(mpso_fuzz_target name source)
  set(libs ${ARGN})
  if(MPSO_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_include_directories(fuzz_${name} PRIVATE ${MPSO_FUZZ_DIR} ${PROJECT_SOURCE_DIR}/host_tests)
    target_link_libraries(fuzz_${name} PRIVATE ${libs} mpso::warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(mpso_fuzz_targets fuzz_${name})
  endif()
  if(MPSO_FUZZ_REPLAY)
    add_executable(fuzz_${name}_replay ${source} ${MPSO_FUZZ_DIR}/replay_main.cpp)
    target_include_directories(fuzz_${name}_replay PRIVATE ${MPSO_FUZZ_DIR} ${PROJECT_SOURCE_DIR}/host_tests)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${libs} mpso::warnings)
    # Seeds and every input that ever crashed (regressions/<name>/) must pass.
    set(inputs ${MPSO_FUZZ_DIR}/corpus/${name})
    if(EXISTS ${MPSO_FUZZ_DIR}/regressions/${name})
      list(APPEND inputs ${MPSO_FUZZ_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${inputs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "fuzz;hardening" TIMEOUT 300)
    # Inputs of known, not yet fixed core bugs (regressions/pending/<name>/):
    # replayed with the pending checks on; disabled until the fix lands (see README.md).
    if(EXISTS ${MPSO_FUZZ_DIR}/regressions/pending/${name})
      add_executable(fuzz_${name}_pending_replay ${source} ${MPSO_FUZZ_DIR}/replay_main.cpp)
      target_include_directories(fuzz_${name}_pending_replay PRIVATE ${MPSO_FUZZ_DIR} ${PROJECT_SOURCE_DIR}/host_tests)
      target_link_libraries(fuzz_${name}_pending_replay PRIVATE ${libs} mpso::warnings)
      target_compile_definitions(fuzz_${name}_pending_replay PRIVATE MPSO_FUZZ_PENDING=1)
      add_test(NAME fuzz_pending_${name} COMMAND fuzz_${name}_pending_replay ${MPSO_FUZZ_DIR}/regressions/pending/${name})
      set_tests_properties(fuzz_pending_${name} PROPERTIES LABELS "fuzz;pending" DISABLED TRUE)
    endif()
  endif()
endfunction()

mpso_fuzz_target(core ${MPSO_FUZZ_DIR}/fuzz_core.cpp mpso::core)
# The C API: call sequences on its static instances (mpso::c links the core privately).
mpso_fuzz_target(c_api ${MPSO_FUZZ_DIR}/fuzz_c_api.cpp mpso::c mpso::core)
# Every reader of the host has its target: scenario JSON, OctoMap, the Moving AI
# map and scenario files, the mission files (.plan, WPL). Fuzzed where they are built.
if(TARGET mpso::scenario)
  mpso_fuzz_target(scenario ${MPSO_FUZZ_DIR}/fuzz_scenario.cpp mpso::scenario)
  mpso_fuzz_target(octomap ${MPSO_FUZZ_DIR}/fuzz_octomap.cpp mpso::scenario)
  mpso_fuzz_target(movingai_map ${MPSO_FUZZ_DIR}/fuzz_movingai_map.cpp mpso::scenario)
  mpso_fuzz_target(movingai_scen ${MPSO_FUZZ_DIR}/fuzz_movingai_scen.cpp mpso::scenario)
endif()
if(TARGET mpso::host_mission)
  mpso_fuzz_target(mission ${MPSO_FUZZ_DIR}/fuzz_mission.cpp mpso::host_mission)
endif()
