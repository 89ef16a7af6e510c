# mpso-firmware: the bare-metal example (tuned preset with the guide scratch
# lent, the default configuration), linked without any allocator.
add_executable(mpso-firmware firmware.cpp)
target_link_libraries(mpso-firmware PRIVATE mpso::core mpso::warnings mpso::platform)
target_link_options(mpso-firmware PRIVATE -Wl,-Map=$<TARGET_FILE:mpso-firmware>.map)
mpso_print_size(mpso-firmware)

if(BUILD_TESTING)
  add_test(NAME firmware_runs COMMAND mpso-firmware)
  set_tests_properties(firmware_runs PROPERTIES PASS_REGULAR_EXPRESSION "scratch=1 .*status=ok.*waypoint 9: 23 23 23")
  # No malloc, free, _sbrk or operator new anywhere in the final ELF.
  add_test(NAME firmware_no_allocator
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:mpso-firmware>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator_elf.cmake)
  # The grid, the planner and the guide scratch are static and zero-initialised:
  # RAM (.bss) only, no flash image and no start-up copy.
  add_test(NAME firmware_statics_in_bss
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECT=$<TARGET_FILE:mpso-firmware>
            -DSYMBOLS=g_grid,g_planner,g_scratch -P ${PROJECT_SOURCE_DIR}/host_tests/check_in_bss.cmake)
  # The check can fail: it rejects an image linked with newlib's malloc.
  if(TARGET port_hosted_smoke)
    add_test(NAME firmware_allocator_check_rejects_hosted_image
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:port_hosted_smoke>
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator_elf.cmake)
    set_tests_properties(firmware_allocator_check_rejects_hosted_image PROPERTIES WILL_FAIL TRUE)
  endif()
endif()
