# Determinism: the probe (determinism.cpp) on this build's platform. Every
# build compares its output with the committed golden file (golden.txt), so a
# changed algorithm fails on the host as on each target. A cross build also
# builds its host twin from the same source (an ExternalProject with the build
# machine's compiler, so the host's answer is computed in the same test run)
# and the test `determinism_matches_host` compares the two outputs.
include(${PROJECT_SOURCE_DIR}/port/platform.cmake)
# Labels: determinism, and unit (each run is one probe program).
set_property(DIRECTORY APPEND PROPERTY LABELS determinism unit)

add_executable(mpso_determinism determinism.cpp)
target_link_libraries(mpso_determinism PRIVATE mpso::core mpso::warnings mpso::platform)

# The paper's algorithm and the presets, pinned: iterations, evaluations,
# costs and waypoint bits of every case must equal golden.txt, on the host and
# (through the emulator) on every target. golden.txt changes only in a commit
# whose message says why the results changed (which cases and the reason);
# regenerate it from a host build and check the diff touches only those cases:
#   cmake --build build/host --target mpso_determinism
#   build/host/host_tests/determinism/mpso_determinism > host_tests/determinism/golden.txt
#   git diff host_tests/determinism/golden.txt
set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden.txt)
add_test(NAME determinism_matches_golden
  COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DGOLDEN=${golden}
          -DTARGET=$<TARGET_FILE:mpso_determinism> -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_digests.cmake)
if(NOT CMAKE_CROSSCOMPILING)
  # The golden comparison can fail: one perturbed seed must show as a
  # difference (the same script on every target; one run on the host suffices).
  add_test(NAME determinism_golden_detects_difference
    COMMAND ${CMAKE_COMMAND} -DGOLDEN=${golden} -DTARGET=$<TARGET_FILE:mpso_determinism> -DTARGET_ARGS=perturb
            -DEXPECT_DIFFERENCE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_digests.cmake)
  # The host against itself, run twice: repeatable (no state left from one
  # run to the next), and the output format the cross targets compare against.
  add_test(NAME determinism_host_repeatable
    COMMAND ${CMAKE_COMMAND} -DHOST=$<TARGET_FILE:mpso_determinism> -DTARGET=$<TARGET_FILE:mpso_determinism>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_digests.cmake)
  return()
endif()

set(MPSO_HOST_DETERMINISM "" CACHE FILEPATH
    "host build of mpso_determinism to compare with (empty: build the host twin here)")
if(MPSO_HOST_DETERMINISM)
  set(host_program ${MPSO_HOST_DETERMINISM})
else()
  include(ExternalProject)
  set(twin_dir ${CMAKE_CURRENT_BINARY_DIR}/host-twin)
  # Only the build machine's compiler: no toolchain file, no cross flags.
  ExternalProject_Add(mpso_determinism_host_twin
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/host-twin
    BINARY_DIR ${twin_dir}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DMPSO_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${twin_dir} -j 2
    INSTALL_COMMAND ""
    BUILD_ALWAYS TRUE
    BUILD_BYPRODUCTS ${twin_dir}/mpso_determinism)
  add_dependencies(mpso_determinism mpso_determinism_host_twin)
  set(host_program ${twin_dir}/mpso_determinism)
endif()
add_test(NAME determinism_matches_host
  COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DHOST=${host_program}
          -DTARGET=$<TARGET_FILE:mpso_determinism> -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_digests.cmake)

# The comparison can fail: the same program told to perturb one seed of one
# case must be reported as different, and must still run to its digest. (A
# build with -ffp-contract=fast was tried as this negative test on the M4F: its
# 95 fused multiply-adds changed no result bit, because every waypoint is
# rounded onto the 1/256 lattice; the core keeps -ffp-contract=off anyway.)
add_test(NAME determinism_compare_detects_difference
  COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DHOST=${host_program}
          -DTARGET=$<TARGET_FILE:mpso_determinism> -DTARGET_ARGS=perturb -DEXPECT_DIFFERENCE=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_digests.cmake)
