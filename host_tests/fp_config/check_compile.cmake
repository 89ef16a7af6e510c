# Compiles one file with the given flags (syntax only) and checks the outcome.
#   cmake -DCOMPILER=<c++ or c compiler> -DSOURCE=<file> -DFLAGS=<flags separated by |>
#         [-DEXPECT=<regex>] -P check_compile.cmake
# Without EXPECT the compile must succeed; with it, it must fail with a message
# that matches EXPECT (e.g. the name of the rejected flag).
include(${CMAKE_CURRENT_LIST_DIR}/../support/expect_failure.cmake)
string(REPLACE "|" ";" flags "${FLAGS}")
execute_process(COMMAND ${COMPILER} ${flags} -fsyntax-only ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REPLACE ";" " " shown "${flags}")
message(STATUS "${COMPILER} ${shown} -fsyntax-only ${SOURCE}: exit ${rc}\n${out}")
if(NOT DEFINED EXPECT OR EXPECT STREQUAL "")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected the compile to succeed")
  endif()
else()
  mpso_expect_failure("the compile" "${rc}" "${out}" "${EXPECT}")
endif()
