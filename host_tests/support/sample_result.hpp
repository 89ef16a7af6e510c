// The small result the result-writer tests print: a found path of three
// points (start, one waypoint, goal) in a 25-cell world, length 37.25, after
// 120 iterations and 1210 evaluations with seed 1; other keys at their defaults.
#pragma once

#include <array>

#include "mpso_host/result.hpp"

namespace mpso_test {

inline mpso_host::PlanResult three_point_result(const std::array<float, 3>& waypoint) {
  mpso_host::PlanResult r;
  r.status = "ok";
  r.length = 37.25F;
  r.waypoints = {{2.0F, 2.0F, 2.0F}, waypoint, {23.0F, 23.0F, 23.0F}};
  r.iterations = 120;
  r.evaluations = 1210;
  r.seed = 1;
  return r;
}

}  // namespace mpso_test
