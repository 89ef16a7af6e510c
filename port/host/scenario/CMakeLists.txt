# mpso::scenario: the host's one model of a world (mpso_host::Scenario), one
# reader per format (JSON, Moving AI, OctoMap), fill_grid() and the world
# generator. Host only: it uses the heap, exceptions inside, never out.
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)

add_library(mpso_scenario STATIC
  src/scenario_json_reader.cpp
  src/scenario_json_fields.cpp
  src/scenario_json_writer.cpp
  src/scenario_files.cpp
  src/octomap_io.cpp
  src/worldgen.cpp)
add_library(mpso::scenario ALIAS mpso_scenario)
target_include_directories(mpso_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(mpso_scenario SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_features(mpso_scenario PUBLIC cxx_std_17)
# OctoMap's headers print progress to stderr unless NDEBUG is set; the tools
# print one line, in every build type.
target_compile_definitions(mpso_scenario PRIVATE OCTOMAP_NODEBUGOUT)
target_link_libraries(mpso_scenario
  PUBLIC mpso::core
  PRIVATE nlohmann_json::nlohmann_json ${OCTOMAP_LIBRARIES} mpso::warnings)
