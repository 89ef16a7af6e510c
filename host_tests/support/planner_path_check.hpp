// A planner's best path checked independently (path_validator.hpp's
// brute-force segment rule): end points exact, every segment free, and the
// reported length re-computed. Shared by the planner's and the replan's tests.
#pragma once

#include <cmath>
#include <string>

#include "mpso/mpso.hpp"
#include "support/path_validator.hpp"

namespace mpso_test {

struct Checked {
  bool valid;
  std::string why;
  double length;
};

// Independent check of the planner's best path: end points exact, every
// segment free by brute force, and the reported length re-computed.
template <class Grid, class Planner>
Checked check_planner_path(const Grid& grid, const Planner& p, const mpso::Cell& s, const mpso::Cell& d) {
  const int n = p.best_point_count();
  const mpso::Vec3 first = p.best_point(0), last = p.best_point(n - 1);
  if (first != mpso::cell_centre(s) || last != mpso::cell_centre(d)) return {false, "end points", 0.0};
  const int extent[3] = {grid.extent().x, grid.extent().y, grid.extent().z};
  const auto blocked = [&grid](int x, int y, int z) { return grid.blocked(x, y, z); };
  double length = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const mpso::Vec3 a = p.best_point(i), b = p.best_point(i + 1);
    const double pa[3] = {a.x(), a.y(), a.z()}, pb[3] = {b.x(), b.y(), b.z()};
    std::string why;
    if (!mpso_test::brute_force_segment_free(blocked, extent, pa, pb, &why)) {
      return {false, "segment " + std::to_string(i) + ": " + why, 0.0};
    }
    length += std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                        (pb[2] - pa[2]) * (pb[2] - pa[2]));
  }
  if (std::fabs(length - static_cast<double>(p.best_cost().length)) > 1e-4 * length) {
    return {false, "reported length differs from the path's", length};
  }
  return {true, "", length};
}

}  // namespace mpso_test
