# The project's version has one home: core/include/mpso/version.hpp (a plain C
# header, so builds without CMake have it too). This reads its three numbers
# into MPSO_VERSION (e.g. 0.4.0) for project(VERSION ...); included before
# project() by the top-level CMakeLists.txt.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../core/include/mpso/version.hpp" _mpso_version_lines
     REGEX "^#define MPSO_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+ *$")
foreach(_part IN ITEMS MAJOR MINOR PATCH)
  set(_mpso_${_part} "")
  foreach(_line IN LISTS _mpso_version_lines)
    if(_line MATCHES "^#define MPSO_VERSION_${_part} +([0-9]+) *$")
      set(_mpso_${_part} "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(_mpso_${_part} STREQUAL "")
    message(FATAL_ERROR "core/include/mpso/version.hpp: no '#define MPSO_VERSION_${_part} <number>' line")
  endif()
endforeach()
set(MPSO_VERSION "${_mpso_MAJOR}.${_mpso_MINOR}.${_mpso_PATCH}")
unset(_mpso_version_lines)
unset(_mpso_MAJOR)
unset(_mpso_MINOR)
unset(_mpso_PATCH)
