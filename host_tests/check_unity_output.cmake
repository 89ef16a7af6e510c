# Runs the Unity reporter sample (-DPROGRAM=..., optional -DEMULATOR=...) and
# checks its output line by line and its failing exit status.
set(emu ${EMULATOR})  # a CMake list: program and its arguments
execute_process(COMMAND ${emu} ${PROGRAM} --reporters=unity
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message(STATUS "output:\n${out}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the sample has a failing test, but exited with status 0")
endif()
set(expect
  "unity_reporter_test\\.cpp:[0-9]+:unity sample passes:PASS\n"
  "unity_reporter_test\\.cpp:16:unity sample fails:FAIL: CHECK\\( got == 4 \\) with values 3 == 4\n"
  "unity_reporter_test\\.cpp:[0-9]+:unity sample is skipped:IGNORE\n"
  "unity_reporter_test\\.cpp:[0-9]+:unity_ sample with a colon:PASS\n"
  "\n-----------------------\n4 Tests 1 Failures 1 Ignored \nFAIL\n$")
foreach(re IN LISTS expect)
  if(NOT out MATCHES "${re}")
    message(FATAL_ERROR "Unity output lacks a line matching: ${re}")
  endif()
endforeach()
if(out MATCHES "got == 5")
  message(FATAL_ERROR "only the first failure of a test may be reported")
endif()
