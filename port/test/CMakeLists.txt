# Smoke tests of the platform layer on the target.
add_executable(port_smoke port_smoke.c)
target_link_libraries(port_smoke PRIVATE mpso::platform mpso::warnings)
add_test(NAME port_smoke COMMAND port_smoke)
# The exit status reaches CTest (a non-zero status fails a test).
add_test(NAME port_exit_status COMMAND port_smoke exit7)
set_tests_properties(port_exit_status PROPERTIES WILL_FAIL TRUE)

if(TARGET mpso_platform_hosted)
  add_executable(port_hosted_smoke port_hosted_smoke.cpp)
  target_link_libraries(port_hosted_smoke PRIVATE mpso::platform_hosted mpso::warnings)
  add_test(NAME port_hosted_smoke COMMAND port_hosted_smoke)
  set_tests_properties(port_hosted_smoke PROPERTIES PASS_REGULAR_EXPRESSION "printf 42 0.125.*iostream 2.5")
endif()

if(MPSO_PLATFORM STREQUAL "cortex-m" OR MPSO_PLATFORM STREQUAL "riscv-virt")
  # A fault ends the run through the fault handler, with the fault report.
  add_test(NAME port_fault_exits COMMAND port_smoke fault)
  set_tests_properties(port_fault_exits PROPERTIES PASS_REGULAR_EXPRESSION "\\*\\*\\* FAULT: " TIMEOUT 60)
endif()
