# Cross platform layer (added by the top level when cross-compiling): the
# platform interface, its smoke tests, the no-heap firmware, the qemu benchmarks.
include(${CMAKE_CURRENT_SOURCE_DIR}/platform.cmake)

if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(MPSO_PLATFORM STREQUAL "cortex-m" OR MPSO_PLATFORM STREQUAL "riscv-virt")
  add_subdirectory(firmware)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/qemu/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/qemu ${CMAKE_BINARY_DIR}/bench/qemu)
endif()
