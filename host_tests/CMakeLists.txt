find_package(doctest REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

add_executable(mpso_core_tests main.cpp ${MPSO_CORE_TEST_SOURCES})
target_include_directories(mpso_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpso_core_tests PRIVATE mpso::core mpso::warnings doctest::doctest)
add_test(NAME core_tests COMMAND mpso_core_tests)

# The core builds without exceptions and RTTI, and references no allocator:
# compile one translation unit that instantiates the whole planner that way
# and read its undefined symbols.
add_library(mpso_core_freestanding_check OBJECT no_heap_check.cpp)
target_link_libraries(mpso_core_freestanding_check PRIVATE mpso::core mpso::warnings)
target_compile_options(mpso_core_freestanding_check PRIVATE -fno-exceptions -fno-rtti -O2)
add_test(NAME core_references_no_allocator
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECTS=$<TARGET_OBJECTS:mpso_core_freestanding_check>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake)

# Suites owned by other parts of the project, each in its own folder.
foreach(part frontend determinism hardening fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The check itself must be able to fail: it rejects an object that allocates.
add_library(mpso_allocator_canary OBJECT allocator_canary.cpp)
add_test(NAME core_allocator_check_rejects_canary
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJECTS=$<TARGET_OBJECTS:mpso_allocator_canary>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_allocator.cmake)
set_tests_properties(core_allocator_check_rejects_canary PROPERTIES WILL_FAIL TRUE)
