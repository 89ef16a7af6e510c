# Install rules and the CMake package "mpso" (included by the top-level
# CMakeLists.txt when MPSO_INSTALL is ON; refers to the targets by name).
#
#   cmake --install <build> --prefix <prefix>                       everything
#   cmake --install <build> --prefix <prefix> --component development  headers, libmpso_c.a, lib/cmake/mpso
#   cmake --install <build> --prefix <prefix> --component tools        bin/mpso-plan, mpso-convert, mpso-worldgen
#
# Then find_package(mpso 0.4 REQUIRED) with <prefix> in CMAKE_PREFIX_PATH, or
# with mpso_DIR=<build> straight from a build tree (export() below).
# Version compatibility: SameMinorVersion while the major version is 0 (every
# 0.x minor release may change the API), SameMajorVersion from 1.0 on.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MPSO_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/mpso" CACHE STRING
    "Where the package files (mpsoConfig.cmake, ...) are installed, relative to the prefix")

# --- development: headers, mpso::core, mpso::c ---------------------------------
install(TARGETS mpso_core mpso_c EXPORT mpsoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/ ${PROJECT_SOURCE_DIR}/core/c_api/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(EXPORT mpsoTargets NAMESPACE mpso:: DESTINATION ${MPSO_INSTALL_CMAKEDIR} COMPONENT development)
export(EXPORT mpsoTargets NAMESPACE mpso:: FILE ${PROJECT_BINARY_DIR}/mpsoTargets.cmake)

if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(_mpso_compatibility SameMinorVersion)
else()
  set(_mpso_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mpsoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${_mpso_compatibility})
unset(_mpso_compatibility)
# The config uses no install paths, so one file serves the prefix and the build tree.
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mpsoConfig.cmake.in ${PROJECT_BINARY_DIR}/mpsoConfig.cmake
  INSTALL_DESTINATION ${MPSO_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_BINARY_DIR}/mpsoConfig.cmake ${PROJECT_BINARY_DIR}/mpsoConfigVersion.cmake
  DESTINATION ${MPSO_INSTALL_CMAKEDIR} COMPONENT development)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mpso COMPONENT development)

# --- tools: the host front end ---------------------------------------------------
if(MPSO_BUILD_TOOLS AND NOT CMAKE_CROSSCOMPILING)
  set(_mpso_tools mpso-plan mpso-convert mpso-worldgen)
  install(TARGETS ${_mpso_tools} EXPORT mpsoToolsTargets
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  install(EXPORT mpsoToolsTargets NAMESPACE mpso:: DESTINATION ${MPSO_INSTALL_CMAKEDIR} COMPONENT tools)
  export(EXPORT mpsoToolsTargets NAMESPACE mpso:: FILE ${PROJECT_BINARY_DIR}/mpsoToolsTargets.cmake)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mpso COMPONENT tools)
  unset(_mpso_tools)
else()
  file(REMOVE ${PROJECT_BINARY_DIR}/mpsoToolsTargets.cmake)  # of an earlier configure with the tools
endif()
