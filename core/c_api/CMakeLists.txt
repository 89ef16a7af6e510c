# The C interface (extern "C", plain structs, status codes) over fixed-size
# planner instances, and its C test program (registered in host_tests/).
add_library(mpso_c STATIC mpso_c.cpp)
add_library(mpso::c ALIAS mpso_c)
target_include_directories(mpso_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpso_c PRIVATE mpso::core mpso::warnings)
target_compile_options(mpso_c PRIVATE -fno-exceptions -fno-rtti)
# Capacities of the C instances (mpso_c.h): public, so that every file that
# includes the header sees the values the library was built with.
set(MPSO_C_GRID_X 25 CACHE STRING "C API grid capacity along x, cells")
set(MPSO_C_GRID_Y 25 CACHE STRING "C API grid capacity along y, cells")
set(MPSO_C_GRID_Z 25 CACHE STRING "C API grid capacity along z, cells")
set(MPSO_C_MAX_PARTICLES 10 CACHE STRING "C API particles per planner")
set(MPSO_C_MAX_WAYPOINTS 8 CACHE STRING "C API waypoint capacity per particle")
set(MPSO_C_INSTANCES 2 CACHE STRING "C API planner instances")
target_compile_definitions(mpso_c PUBLIC
  MPSO_C_GRID_X=${MPSO_C_GRID_X} MPSO_C_GRID_Y=${MPSO_C_GRID_Y} MPSO_C_GRID_Z=${MPSO_C_GRID_Z}
  MPSO_C_MAX_PARTICLES=${MPSO_C_MAX_PARTICLES} MPSO_C_MAX_WAYPOINTS=${MPSO_C_MAX_WAYPOINTS}
  MPSO_C_INSTANCES=${MPSO_C_INSTANCES})

# Runs from C on the host and on every target (no allocator on bare metal).
include(${PROJECT_SOURCE_DIR}/port/platform.cmake)
add_executable(mpso_c_api_test test/test_c_api.c)
set_target_properties(mpso_c_api_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(mpso_c_api_test PRIVATE mpso::c mpso::platform mpso::warnings)
