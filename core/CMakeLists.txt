# The planner core: header-only, no heap, no exceptions, no RTTI needed.
add_library(mpso_core INTERFACE)
add_library(mpso::core ALIAS mpso_core)
target_include_directories(mpso_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(mpso_core INTERFACE cxx_std_17)
target_link_libraries(mpso_core INTERFACE Eigen3::Eigen)
# Bit-identical results on every target: Eigen may not allocate or use SIMD of
# its own, the compiler may not fuse a*b+c into an FMA (the M4F, M7, RISC-V and
# AArch64 have one, x86-64 baseline has not), and sqrt must be the IEEE
# instruction rather than a libm call that sets errno.
target_compile_definitions(mpso_core INTERFACE EIGEN_NO_MALLOC EIGEN_DONT_VECTORIZE EIGEN_NO_IO)
target_compile_options(mpso_core INTERFACE -ffp-contract=off -fno-math-errno)

# Warnings are errors for everything that compiles the core.
add_library(mpso_warnings INTERFACE)
add_library(mpso::warnings ALIAS mpso_warnings)
target_compile_options(mpso_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion -Werror)
