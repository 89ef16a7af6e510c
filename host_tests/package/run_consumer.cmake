# Configures, builds and runs host_tests/package/consumer in one mode.
#   cmake -DMODE=package|subdirectory|core -DCONSUMER=<its source> -DBINARY=<build dir>
#         -DSOURCE_DIR=<the repository> -DGENERATOR=... -DC_COMPILER=... -DCXX_COMPILER=...
#         -DBUILD_TYPE=... [-DC_FLAGS=... -DCXX_FLAGS=... -DLINKER_FLAGS=...]
#         [-DPREFIX=<install prefix> | -DMPSO_DIR=<build tree>] [-DREQUEST=0.4] [-DTOOLS=ON]
#         [-DEXPECT_CONFIGURE_FAILURE=<regex>] -P run_consumer.cmake
# subdirectory mode also checks that the consumer's CTest has only its own
# test and that no mpso program was built or installed.
include(${CMAKE_CURRENT_LIST_DIR}/../support/expect_failure.cmake)

function(run)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "run: ${shown}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(run_rc ${rc} PARENT_SCOPE)
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${BINARY})
set(args -S ${CONSUMER} -B ${BINARY} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
    -DMPSO_CONSUMER_MODE=${MODE} -DMPSO_SOURCE_DIR=${SOURCE_DIR})
if(PREFIX)
  list(APPEND args -DCMAKE_PREFIX_PATH=${PREFIX})
endif()
if(MPSO_DIR)
  list(APPEND args -Dmpso_DIR=${MPSO_DIR})
endif()
if(REQUEST)
  list(APPEND args -DMPSO_CONSUMER_REQUEST=${REQUEST})
endif()
if(TOOLS)
  list(APPEND args -DMPSO_CONSUMER_TOOLS=ON)
endif()
run(${CMAKE_COMMAND} ${args})
if(DEFINED EXPECT_CONFIGURE_FAILURE)
  message(STATUS "${run_out}")
  mpso_expect_failure("consumer: the configure" "${run_rc}" "${run_out}" "${EXPECT_CONFIGURE_FAILURE}")
  return()
endif()
if(NOT run_rc EQUAL 0)
  message(FATAL_ERROR "consumer: configure failed:\n${run_out}")
endif()
# One job: CTest itself runs tests in parallel.
run(${CMAKE_COMMAND} --build ${BINARY} --parallel 1)
if(NOT run_rc EQUAL 0)
  message(FATAL_ERROR "consumer: build failed:\n${run_out}")
endif()
run(${CMAKE_CTEST_COMMAND} --test-dir ${BINARY} --output-on-failure)
message(STATUS "${run_out}")
if(NOT run_rc EQUAL 0)
  message(FATAL_ERROR "consumer: its tests failed")
endif()

if(MODE STREQUAL "subdirectory")
  run(${CMAKE_CTEST_COMMAND} --test-dir ${BINARY} -N)
  message(STATUS "${run_out}")
  if(NOT run_out MATCHES "Total Tests: 1\n")
    message(FATAL_ERROR "consumer: include(CTest) + add_subdirectory(mpso) must give only the consumer's one test")
  endif()
  file(GLOB_RECURSE programs LIST_DIRECTORIES false "${BINARY}/mpso-*" "${BINARY}/mpso_*test*")
  if(programs)
    message(FATAL_ERROR "consumer: mpso programs were built: ${programs}")
  endif()
  # No install rules either (MPSO_INSTALL is off when mpso is not the top level).
  run(${CMAKE_COMMAND} --install ${BINARY} --prefix ${BINARY}/prefix)
  file(GLOB_RECURSE installed LIST_DIRECTORIES false "${BINARY}/prefix/*")
  if(NOT run_rc EQUAL 0 OR installed)
    message(FATAL_ERROR "consumer: installing the consumer installed mpso files: ${installed}\n${run_out}")
  endif()
endif()
message(STATUS "consumer (${MODE}): OK")
