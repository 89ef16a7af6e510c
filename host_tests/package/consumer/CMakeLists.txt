# A separate project that uses mpso the ways a flight-software team would
# (host_tests/package/CMakeLists.txt configures, builds and runs it):
#   MPSO_CONSUMER_MODE=package       find_package(mpso <MPSO_CONSUMER_REQUEST> REQUIRED)
#                                    (an install prefix in CMAKE_PREFIX_PATH, or a build tree as mpso_DIR)
#   MPSO_CONSUMER_MODE=subdirectory  add_subdirectory(<repository>) after include(CTest): none of
#                                    mpso's tests or tools may appear
#   MPSO_CONSUMER_MODE=core          add_subdirectory(<repository>/core) and core/c_api only,
#                                    without finding Eigen here
# Either way it links mpso::core and mpso::c and plans paper-env2 with both.
cmake_minimum_required(VERSION 3.25)
project(mpso_consumer LANGUAGES C CXX)
include(CTest)

set(MPSO_CONSUMER_MODE "package" CACHE STRING "package, subdirectory or core")
set(MPSO_CONSUMER_REQUEST "0.4" CACHE STRING "version asked of find_package(mpso)")
option(MPSO_CONSUMER_TOOLS "package mode: also ask for the tools component" OFF)
set(MPSO_SOURCE_DIR "" CACHE PATH "the mpso repository (subdirectory and core modes)")

if(MPSO_CONSUMER_MODE STREQUAL "package")
  if(MPSO_CONSUMER_TOOLS)
    find_package(mpso ${MPSO_CONSUMER_REQUEST} REQUIRED COMPONENTS tools)
  else()
    find_package(mpso ${MPSO_CONSUMER_REQUEST} REQUIRED)
  endif()
  message(STATUS "consumer: mpso ${mpso_VERSION} from ${mpso_DIR}")
elseif(MPSO_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${MPSO_SOURCE_DIR} mpso)
  # The bar: nothing of mpso's but its libraries.
  foreach(t IN ITEMS mpso-plan mpso-convert mpso-worldgen mpso-bench mpso-firmware mpso_core_tests mpso_c_api_test
                     mpso_frontend_tests mpso_bench_tests)
    if(TARGET ${t})
      message(FATAL_ERROR "consumer: add_subdirectory(mpso) defined its target ${t}")
    endif()
  endforeach()
elseif(MPSO_CONSUMER_MODE STREQUAL "core")
  if(TARGET Eigen3::Eigen)
    message(FATAL_ERROR "consumer: Eigen3::Eigen must not be found by the consumer in this mode")
  endif()
  add_subdirectory(${MPSO_SOURCE_DIR}/core mpso-core)
  add_subdirectory(${MPSO_SOURCE_DIR}/core/c_api mpso-c)
else()
  message(FATAL_ERROR "consumer: unknown MPSO_CONSUMER_MODE '${MPSO_CONSUMER_MODE}'")
endif()

foreach(t IN ITEMS mpso::core mpso::c)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "consumer: no target ${t}")
  endif()
endforeach()

add_executable(consumer main.cpp)
set_target_properties(consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(consumer PRIVATE mpso::core mpso::c)
add_test(NAME consumer_plans_paper_env2 COMMAND consumer)

if(MPSO_CONSUMER_TOOLS)
  if(NOT TARGET mpso::mpso-plan)
    message(FATAL_ERROR "consumer: find_package(mpso COMPONENTS tools) gave no mpso::mpso-plan")
  endif()
  add_test(NAME consumer_runs_mpso_plan COMMAND mpso::mpso-plan --help)
endif()
