# The C interface (extern "C", plain structs, status codes) over fixed-size
# planner instances. Its C test program is host_tests/c_api/. Installed and
# exported as mpso::c (cmake/mpsoInstall.cmake).
add_library(mpso_c STATIC mpso_c.cpp)
add_library(mpso::c ALIAS mpso_c)
set_target_properties(mpso_c PROPERTIES EXPORT_NAME c)
# mpso_c.h includes mpso/version.hpp (core/include): both directories are public.
get_filename_component(_mpso_core_include ${CMAKE_CURRENT_SOURCE_DIR}/../include ABSOLUTE)
target_include_directories(mpso_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${_mpso_core_include}>)
unset(_mpso_core_include)
target_link_libraries(mpso_c PRIVATE mpso::core)
# The warnings of mpso::warnings (as errors) without a link to it: the exported
# mpso::c then needs no target of ours but mpso::core.
target_compile_options(mpso_c PRIVATE $<TARGET_PROPERTY:mpso::warnings,INTERFACE_COMPILE_OPTIONS> -fno-exceptions -fno-rtti)
# Capacities of the C instances (mpso_c.h): public, so that every file that
# includes the header sees the values the library was built with.
set(MPSO_C_GRID_X 25 CACHE STRING "C API grid capacity along x, cells")
set(MPSO_C_GRID_Y 25 CACHE STRING "C API grid capacity along y, cells")
set(MPSO_C_GRID_Z 25 CACHE STRING "C API grid capacity along z, cells")
set(MPSO_C_MAX_PARTICLES 10 CACHE STRING "C API particles per planner")
set(MPSO_C_MAX_WAYPOINTS 8 CACHE STRING "C API waypoint capacity per particle")
set(MPSO_C_INSTANCES 2 CACHE STRING "C API planner instances")
# The lattice store costs 3 bytes a cell and some 35 a state per instance: none by
# default on targets (the STM32F405's 128 KB hold two instances without it).
if(CMAKE_CROSSCOMPILING)
  set(mpso_c_flyable_default 0)
else()
  set(mpso_c_flyable_default 4096)
endif()
set(MPSO_C_FLYABLE_NODES ${mpso_c_flyable_default} CACHE STRING
    "C API flight-limit lattice states per instance (about 35 bytes each; 0 = none)")
target_compile_definitions(mpso_c PUBLIC
  MPSO_C_GRID_X=${MPSO_C_GRID_X} MPSO_C_GRID_Y=${MPSO_C_GRID_Y} MPSO_C_GRID_Z=${MPSO_C_GRID_Z}
  MPSO_C_MAX_PARTICLES=${MPSO_C_MAX_PARTICLES} MPSO_C_MAX_WAYPOINTS=${MPSO_C_MAX_WAYPOINTS}
  MPSO_C_INSTANCES=${MPSO_C_INSTANCES} MPSO_C_FLYABLE_NODES=${MPSO_C_FLYABLE_NODES})
