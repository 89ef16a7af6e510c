cmake_minimum_required(VERSION 3.25)
project(mpso_planner VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Eigen is used for its fixed-size types only; Debian's libeigen3-dev.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(core)

if(NOT CMAKE_CROSSCOMPILING OR MPSO_HOSTED_TARGET)
  add_subdirectory(port/host)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(host_tests)
endif()
