# Host side. scenario/: the one model of a world (mpso::scenario: the
# Scenario, its JSON, Moving AI and OctoMap readers, fill_grid and the world
# generator), shared by the tools here and the bench. Here: result and SVG
# output (mpso::host_io) and the tools mpso-plan, mpso-convert, mpso-worldgen.
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(scenario)

# The SVG picture, one file per view (src/svg/panels.hpp): document.cpp lays out the page.
add_library(mpso_host_io STATIC
  src/result_json.cpp
  src/svg/document.cpp
  src/svg/elements.cpp
  src/svg/window.cpp
  src/svg/faces.cpp
  src/svg/view_3d.cpp
  src/svg/flat_views.cpp
  src/svg/profile.cpp
  src/svg/convergence.cpp
  src/flight_profile.cpp)
add_library(mpso::host_io ALIAS mpso_host_io)
target_include_directories(mpso_host_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(mpso_host_io PUBLIC cxx_std_17)
target_link_libraries(mpso_host_io PUBLIC mpso::scenario mpso::core nlohmann_json::nlohmann_json PRIVATE mpso::warnings)

# The command-line options and map loading mpso-plan and mpso-convert share;
# src/cli_support.hpp/.cpp (CLI11, Debian libcli11-dev) is every tool's command line.
find_package(CLI11 REQUIRED)
add_library(mpso_host_cli STATIC src/cli_support.cpp src/cli_options.cpp src/map_input.cpp src/replan_events.cpp)
target_include_directories(mpso_host_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(mpso_host_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpso_host_cli PUBLIC mpso::scenario CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE mpso::warnings)

add_executable(mpso-plan src/mpso_plan_main.cpp)
target_link_libraries(mpso-plan PRIVATE mpso_host_cli mpso::host_io mpso::warnings)

# Output files are written whole or not at all (atomic_file.hpp, in mpso::host_mission).
add_executable(mpso-convert src/mpso_convert_main.cpp)
target_link_libraries(mpso-convert PRIVATE mpso_host_cli mpso::host_mission mpso::warnings)

add_executable(mpso-worldgen src/mpso_worldgen_main.cpp)
target_link_libraries(mpso-worldgen PRIVATE mpso_host_cli mpso::scenario mpso::host_mission mpso::warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/mission.cmake)
