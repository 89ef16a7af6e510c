/* The project's version, set here and nowhere else.
 *
 * The top-level CMakeLists.txt reads the three numbers below for
 * project(VERSION), the package version file (mpsoConfigVersion.cmake) and the
 * tools; C and C++ code (and builds without CMake) read these macros. Plain
 * preprocessor definitions only, so the file is valid C and C++17. The C API
 * reports the version of the library it was built as: mpso_version() and
 * mpso_version_number() in mpso/mpso_c.h. */
#ifndef MPSO_VERSION_HPP
#define MPSO_VERSION_HPP

/* Macros, not constexpr: C includes this file and #if reads the numbers. */
/* NOLINTBEGIN(cppcoreguidelines-macro-usage) */
#define MPSO_VERSION_MAJOR 0
#define MPSO_VERSION_MINOR 4
#define MPSO_VERSION_PATCH 0

#define MPSO_VERSION_STRINGIFY_(x) #x
#define MPSO_VERSION_STRINGIFY(x) MPSO_VERSION_STRINGIFY_(x)
/* "0.4.0": a string literal made from the three numbers above. */
#define MPSO_VERSION_STRING                                                                             \
  MPSO_VERSION_STRINGIFY(MPSO_VERSION_MAJOR) "." MPSO_VERSION_STRINGIFY(MPSO_VERSION_MINOR) "." \
      MPSO_VERSION_STRINGIFY(MPSO_VERSION_PATCH)
/* One number that orders versions, usable in #if: major * 1000000 + minor * 1000 + patch
 * (0.3.0 is 3000, 1.4.12 would be 1004012). */
#define MPSO_VERSION_NUMBER (MPSO_VERSION_MAJOR * 1000000UL + MPSO_VERSION_MINOR * 1000UL + MPSO_VERSION_PATCH)

/* NOLINTEND(cppcoreguidelines-macro-usage) */

#endif /* MPSO_VERSION_HPP */
