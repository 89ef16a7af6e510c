cmake_minimum_required(VERSION 3.25)
project(mpso_planner VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Eigen is used for its fixed-size types only; Debian's libeigen3-dev.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The planner: scenario -> core -> path.
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/c_api/CMakeLists.txt)
  add_subdirectory(core/c_api)
endif()

include(CTest)

if(NOT CMAKE_CROSSCOMPILING)
  # Host front end (mpso-plan), world generator and benchmarks.
  add_subdirectory(port/host)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/port/CMakeLists.txt)
  # Bare-metal / cross platform layer: start-up, linker scripts, firmware.
  add_subdirectory(port)
endif()

if(BUILD_TESTING)
  add_subdirectory(host_tests)
endif()
