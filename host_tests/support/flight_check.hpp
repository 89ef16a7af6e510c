// Independent check of the flight limits (README: Flight limits), shared by
// the core tests and the front end's validator. Double precision and libm's
// atan2/acos, nothing from the core: it must catch the core's rounding, not
// repeat it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace mpso_test {

struct FlightAngles {
  double climb = 0.0;    // steepest climb of a segment, degrees
  double descent = 0.0;  // steepest descent, degrees (positive)
  double turn = 0.0;     // largest angle between consecutive non-zero segments, degrees
};

// pts: count points (start, waypoints, goal), each indexable [0..2]
// (double[3] or std::array<double, 3>).
template <class Point>
FlightAngles flight_angles(const Point* pts, std::size_t count) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  FlightAngles a;
  double heading[3] = {0.0, 0.0, 0.0};
  bool have_heading = false;
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const double d[3] = {pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1], pts[i + 1][2] - pts[i][2]};
    if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0) continue;  // no direction: skipped
    const double slope = std::atan2(d[2], std::hypot(d[0], d[1])) * kDeg;
    if (slope > a.climb) a.climb = slope;
    if (-slope > a.descent) a.descent = -slope;
    if (have_heading) {
      const double dot = heading[0] * d[0] + heading[1] * d[1] + heading[2] * d[2];
      const double norms = std::sqrt((heading[0] * heading[0] + heading[1] * heading[1] + heading[2] * heading[2]) *
                                     (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      double c = dot / norms;
      c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
      const double turn = std::acos(c) * kDeg;
      if (turn > a.turn) a.turn = turn;
    }
    for (int k = 0; k < 3; ++k) heading[k] = d[k];
    have_heading = true;
  }
  return a;
}

// The largest fillet radius that fits at the path's tightest corner, in
// double: corners where the direction changes (exactly collinear points are
// none), runs the straight stretches between them, each corner's radius
// min(run before, run after) / 2 / tan(theta / 2). A negative number when the
// path has no corner.
template <class Point>
double tightest_turn_radius(const Point* pts, std::size_t count) {
  std::vector<std::array<double, 3>> dirs;
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const std::array<double, 3> d{pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1], pts[i + 1][2] - pts[i][2]};
    if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) dirs.push_back(d);
  }
  const auto norm = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  std::vector<double> runs, half_angle_tans;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const std::array<double, 3>& v = dirs[i];
    bool corner = i == 0;
    if (i > 0) {
      const std::array<double, 3>& u = dirs[i - 1];
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
      const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      corner = !(cx == 0.0 && cy == 0.0 && cz == 0.0 && dot > 0.0);
      if (corner) {
        const double c = dot / (norm(u) * norm(v));
        half_angle_tans.push_back(std::tan(std::acos(c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c)) / 2.0));
      }
    }
    if (corner) runs.push_back(norm(v));
    else runs.back() += norm(v);
  }
  double best = -1.0;
  for (std::size_t k = 0; k < half_angle_tans.size(); ++k) {
    const double r = std::min(runs[k], runs[k + 1]) / 2.0 / half_angle_tans[k];
    if (best < 0.0 || r < best) best = r;
  }
  return best;
}

// "" when within the limits (degrees, 0 = none), else what is broken.
inline std::string check_flight_limits(const FlightAngles& a, double max_climb, double max_descent, double max_turn) {
  if (max_climb > 0.0 && a.climb > max_climb) return "climb " + std::to_string(a.climb) + " deg over the limit";
  if (max_descent > 0.0 && a.descent > max_descent) {
    return "descent " + std::to_string(a.descent) + " deg over the limit";
  }
  if (max_turn > 0.0 && a.turn > max_turn) return "turn " + std::to_string(a.turn) + " deg over the limit";
  return {};
}

}  // namespace mpso_test
