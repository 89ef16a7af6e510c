# World generator: random urban, walls-with-windows and sealed-goal scenarios.
add_library(mpso_worldgen STATIC src/worldgen.cpp)
add_library(mpso::worldgen ALIAS mpso_worldgen)
target_include_directories(mpso_worldgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpso_worldgen PUBLIC mpso::host_io PRIVATE mpso::warnings)

add_executable(mpso-worldgen src/mpso_worldgen_main.cpp)
target_link_libraries(mpso-worldgen PRIVATE mpso::worldgen mpso::warnings)
