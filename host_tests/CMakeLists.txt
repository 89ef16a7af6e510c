# Every test of the project, one folder per part (the core's own suite here).
# Every test has a label (tests_have_labels checks it): unit for the fast ones
# (ctest -L unit), frontend, bench, hardening, fuzz, determinism, package, and
# target for every test of a cross build (they run on the target, under qemu).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
if(CMAKE_CROSSCOMPILING)
  set_property(DIRECTORY APPEND PROPERTY LABELS target)
endif()

# doctest: the host package's target on the host. Cross builds take only its
# single header (copied into the build tree: the package's include directory
# is /usr/include, which must not reach a cross compiler) and run the suite
# through the target's test main (Unity reporter by default, exit status).
if(CMAKE_CROSSCOMPILING)
  find_path(MPSO_DOCTEST_HEADER_DIR doctest/doctest.h PATHS /usr/include /usr/local/include
            NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  configure_file(${MPSO_DOCTEST_HEADER_DIR}/doctest/doctest.h
                 ${CMAKE_CURRENT_BINARY_DIR}/doctest-include/doctest/doctest.h COPYONLY)
  add_library(mpso_doctest INTERFACE)
  target_include_directories(mpso_doctest SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/doctest-include)
  if(MPSO_PLATFORM STREQUAL "cortex-m")
    # No threads, no signals, no exceptions (the toolchain sets -fno-exceptions):
    # a failed REQUIRE is then reported like a failed CHECK and the case goes on.
    target_compile_definitions(mpso_doctest INTERFACE DOCTEST_CONFIG_NO_MULTITHREADING DOCTEST_CONFIG_NO_POSIX_SIGNALS
                               DOCTEST_CONFIG_NO_EXCEPTIONS_BUT_WITH_ALL_ASSERTS)
  endif()
  set(MPSO_DOCTEST_TARGET mpso_doctest)
  set(MPSO_TEST_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/port/doctest_main.cpp)
  include(${PROJECT_SOURCE_DIR}/port/platform.cmake)
else()
  find_package(doctest REQUIRED)
  set(MPSO_DOCTEST_TARGET doctest::doctest)
  set(MPSO_TEST_MAIN main.cpp)
endif()

# Bare-metal RISC-V has no C library (no doctest image): the C API,
# determinism and firmware programs are its tests.
if(NOT CMAKE_CROSSCOMPILING OR TARGET mpso_platform_hosted)
  add_executable(mpso_core_tests ${MPSO_TEST_MAIN} unity_reporter.cpp ${MPSO_CORE_TEST_SOURCES})
  target_include_directories(mpso_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mpso_core_tests PRIVATE mpso::core mpso::warnings ${MPSO_DOCTEST_TARGET})
  if(CMAKE_CROSSCOMPILING)
    target_link_libraries(mpso_core_tests PRIVATE mpso::platform_hosted)
    set(MPSO_TARGET_TEST_SEEDS 5 CACHE STRING "random seeds per planner property test on Cortex-M targets")
    if(MPSO_PLATFORM STREQUAL "cortex-m")
      # Fewer random seeds per property on the slow emulated MCUs.
      target_compile_definitions(mpso_core_tests PRIVATE MPSO_TEST_SEEDS=${MPSO_TARGET_TEST_SEEDS})
    endif()
  endif()
  add_test(NAME core_tests COMMAND mpso_core_tests)
  set_tests_properties(core_tests PROPERTIES LABELS unit)

  # The Unity reporter prints what Unity tools expect (checked on the host and,
  # through the emulator, on every target).
  add_executable(mpso_unity_reporter_test unity_reporter_test.cpp)
  target_include_directories(mpso_unity_reporter_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mpso_unity_reporter_test PRIVATE mpso::warnings ${MPSO_DOCTEST_TARGET})
  if(CMAKE_CROSSCOMPILING)
    target_link_libraries(mpso_unity_reporter_test PRIVATE mpso::platform_hosted)
  endif()
  add_test(NAME unity_reporter_output
    COMMAND ${CMAKE_COMMAND} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
            -DPROGRAM=$<TARGET_FILE:mpso_unity_reporter_test>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_unity_output.cmake)
  set_tests_properties(unity_reporter_output PROPERTIES LABELS unit)
endif()

# The core builds without exceptions and RTTI, and references no allocator:
# compile one translation unit that instantiates the whole planner that way
# and read its undefined symbols.
add_library(mpso_core_freestanding_check OBJECT no_heap_check.cpp)
target_link_libraries(mpso_core_freestanding_check PRIVATE mpso::core mpso::warnings)
target_compile_options(mpso_core_freestanding_check PRIVATE -fno-exceptions -fno-rtti -O2)
add_test(NAME core_references_no_allocator
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECTS=$<TARGET_OBJECTS:mpso_core_freestanding_check>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake)

# Pay for what you use: plan() without a lattice store links neither the
# flight-limit lattice nor the replan (the flash a firmware carries).
foreach(variant IN ITEMS 0 1)
  add_library(mpso_size_probe_${variant} OBJECT ${PROJECT_SOURCE_DIR}/bench/qemu/planner_size.cpp)
  target_link_libraries(mpso_size_probe_${variant} PRIVATE mpso::core)
  target_compile_definitions(mpso_size_probe_${variant} PRIVATE MPSO_SIZE_SCRATCH=1 MPSO_SIZE_EVERYTHING=${variant})
  target_compile_options(mpso_size_probe_${variant} PRIVATE -O0)
endforeach()
add_test(NAME core_links_lattice_and_replan_only_when_used
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPLAIN=$<TARGET_OBJECTS:mpso_size_probe_0>
          -DEVERYTHING=$<TARGET_OBJECTS:mpso_size_probe_1> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_linked_when_used.cmake)
set_tests_properties(core_links_lattice_and_replan_only_when_used PROPERTIES LABELS unit)

# The other parts, each in its own folder. Cross builds take the ones that
# run on a target; optional parts need what they test.
#   c_api        the C interface from C (core/c_api)
#   fp_config    the floating-point guards of mpso/fp_config.hpp
#   determinism  the same results on every target
#   port         the platform layer and the example firmware (cross only)
#   bench        grid references and bench smoke runs (MPSO_BUILD_BENCH)
#   frontend     the tools end to end (host, MPSO_BUILD_TOOLS)
#   hardening    bounded work, stack bound (host)
#   flyable      the flight-limit lattice against an exhaustive reference (host)
#   static_init  the README's API example without static constructors (host, clang)
#   fuzz         fuzz targets and corpus replays (host)
#   package      install, find_package, add_subdirectory consumers (host, MPSO_INSTALL;
#                not in sanitized builds, whose libraries need the sanitizer runtime)
set(MPSO_TEST_PARTS c_api fp_config determinism)
if(CMAKE_CROSSCOMPILING)
  list(APPEND MPSO_TEST_PARTS port)
else()
  if(MPSO_BUILD_TOOLS)
    list(APPEND MPSO_TEST_PARTS frontend)
  endif()
  list(APPEND MPSO_TEST_PARTS hardening flyable fuzz static_init)
  if(MPSO_INSTALL AND NOT MPSO_SANITIZED)
    list(APPEND MPSO_TEST_PARTS package)
  endif()
endif()
if(MPSO_BUILD_BENCH)
  list(APPEND MPSO_TEST_PARTS bench)
endif()
foreach(part IN LISTS MPSO_TEST_PARTS)
  add_subdirectory(${part})
endforeach()

# Grids are zero bytes when default-constructed, so a static grid costs RAM
# only (.bss), never flash for a .data image.
add_test(NAME core_static_grids_in_bss
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECT=$<TARGET_OBJECTS:mpso_core_freestanding_check>
          -DSYMBOLS=g_grid,g_scratch,g_fly -P ${CMAKE_CURRENT_SOURCE_DIR}/check_in_bss.cmake)
set_tests_properties(core_references_no_allocator core_static_grids_in_bss PROPERTIES LABELS unit)

# The check itself must be able to fail: it rejects an object that allocates.
add_library(mpso_allocator_canary OBJECT allocator_canary.cpp)
add_test(NAME core_allocator_check_rejects_canary
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECTS=$<TARGET_OBJECTS:mpso_allocator_canary>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake)
set_tests_properties(core_allocator_check_rejects_canary PROPERTIES WILL_FAIL TRUE LABELS unit)

# No test without a label: each one must be reachable with ctest -L.
add_test(NAME tests_have_labels
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
set_tests_properties(tests_have_labels PROPERTIES LABELS unit)
