# The C interface (extern "C", plain structs, status codes) over fixed-size
# planner instances, and its C test program (registered in host_tests/).
add_library(mpso_c STATIC mpso_c.cpp)
add_library(mpso::c ALIAS mpso_c)
target_include_directories(mpso_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpso_c PRIVATE mpso::core mpso::warnings)
target_compile_options(mpso_c PRIVATE -fno-exceptions -fno-rtti)

# Runs from C on the host and on every target (no allocator on bare metal).
include(${PROJECT_SOURCE_DIR}/port/platform.cmake)
add_executable(mpso_c_api_test test/test_c_api.c)
set_target_properties(mpso_c_api_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(mpso_c_api_test PRIVATE mpso::c mpso::platform mpso::warnings)
