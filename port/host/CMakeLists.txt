# Host front end: scenario/result I/O library, the mpso-plan command, and the
# world generator (bench/worldgen, built from here because bench/ has its own owner).
find_package(nlohmann_json 3 REQUIRED)

add_library(mpso_host_io STATIC
  src/scenario_json.cpp
  src/scenario_files.cpp
  src/result_json.cpp
  src/svg_render.cpp)
add_library(mpso::host_io ALIAS mpso_host_io)
target_include_directories(mpso_host_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(mpso_host_io PUBLIC cxx_std_17)
target_link_libraries(mpso_host_io PUBLIC mpso::core nlohmann_json::nlohmann_json PRIVATE mpso::warnings)

add_executable(mpso-plan src/mpso_plan_main.cpp src/cli_options.cpp)
target_link_libraries(mpso-plan PRIVATE mpso::host_io mpso::warnings)

add_subdirectory(${PROJECT_SOURCE_DIR}/bench/worldgen ${CMAKE_BINARY_DIR}/bench/worldgen)
