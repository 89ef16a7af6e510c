// The Moving AI A1 data must be present: a missing folder fails the test case
// (a skipped family is not a pass), unless the build was configured with
// MPSO_ALLOW_MISSING_MOVINGAI_DATA=ON (MPSO_MOVINGAI_REQUIRED=0), which skips
// it with a message.
#pragma once

#include <doctest/doctest.h>

#include <fstream>
#include <string>

#ifndef MPSO_MOVINGAI_REQUIRED
#define MPSO_MOVINGAI_REQUIRED 1  // a missing A1 data set fails (see CMakeLists.txt)
#endif

namespace mpso_test {

// True when dir/A1.3dmap can be read; otherwise fails or skips the case (the caller returns).
inline bool movingai_a1_present(const std::string& dir) {
  if (std::ifstream(dir + "/A1.3dmap")) return true;
#if MPSO_MOVINGAI_REQUIRED
  FAIL("Moving AI data not found in " << dir
                                      << " (configure with its folder, or with "
                                         "-DMPSO_ALLOW_MISSING_MOVINGAI_DATA=ON to skip)");
#else
  MESSAGE("Moving AI data not found in " << dir << ": skipped (MPSO_ALLOW_MISSING_MOVINGAI_DATA=ON)");
#endif
  return false;
}

}  // namespace mpso_test
