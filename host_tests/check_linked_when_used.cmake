# Fails when the plan-only object instantiates the flight-limit lattice or
# the replan (planner.hpp reaches them only through hooks that start() with
# a store and replan_start() set), or when the object that calls them does
# not (then the names below no longer match, and the first check proves
# nothing). Both objects are built at -O0, where every instantiated member
# is emitted.
set(lattice "mpso::FlyableSearch<")
set(replan "::replan_step_hook|::detour_step\\(|::finish_retrace\\(")
foreach(pair "PLAIN;0" "EVERYTHING;1")
  list(GET pair 0 which)
  list(GET pair 1 expected)
  execute_process(COMMAND ${NM} -C --defined-only ${${which}} OUTPUT_VARIABLE defined RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${${which}}")
  endif()
  foreach(part lattice replan)
    string(REGEX MATCH "${${part}}" found "${defined}")
    if(expected AND NOT found)
      message(FATAL_ERROR "${which}: no ${part} code in an object that uses it: ${${which}}")
    elseif(NOT expected AND found)
      message(FATAL_ERROR "${which}: ${part} code (${found}) in an object that never uses it: ${${which}}")
    endif()
  endforeach()
  message(STATUS "${which}: lattice and replan code ${expected}")
endforeach()
