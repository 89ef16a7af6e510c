// The frame of the geodesy and mission tests: the paper's environment 2
// placed near Zurich (issue 10), cells of 2 m; and the distance they measure
// round trips with.
#pragma once

#include <cmath>

#include "mpso_host/geodesy.hpp"

namespace mpso_test {

inline mpso_host::Frame zurich_frame() {
  mpso_host::Frame f;
  f.cell_size = 2.0;
  f.has_geodetic = true;
  f.origin_lat_deg = 47.397742;
  f.origin_lon_deg = 8.545594;
  f.origin_alt_m = 488.0;
  return f;
}

// Euclidean distance, metres (ENU).
inline double dist3(const mpso_host::Vec3& a, const mpso_host::Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace mpso_test
