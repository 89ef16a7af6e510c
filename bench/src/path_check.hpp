// The independent check of every returned path, whichever planner produced
// it: it must start at S, end at D, lie on the 1/256 lattice and every
// segment must pass mpso::segment_free on the core's own grid.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "mpso/mpso.hpp"

namespace mpso_bench {

template <class G>
bool verify(const G& grid, const std::vector<mpso::Vec3>& pts, const mpso::Cell& s, const mpso::Cell& d, double& length) {
  length = 0.0;
  if (pts.size() < 2) return false;
  const auto at = [](const mpso::Vec3& p, const mpso::Cell& c) {
    return p.x() == static_cast<float>(c.x) && p.y() == static_cast<float>(c.y) && p.z() == static_cast<float>(c.z);
  };
  if (!at(pts.front(), s) || !at(pts.back(), d)) return false;
  for (const auto& p : pts)
    for (int a = 0; a < 3; ++a)
      if (mpso::snap_to_lattice(p(a)) != p(a)) return false;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!mpso::segment_free(grid, pts[i - 1], pts[i])) return false;
    const double dx = static_cast<double>(pts[i].x()) - static_cast<double>(pts[i - 1].x());
    const double dy = static_cast<double>(pts[i].y()) - static_cast<double>(pts[i - 1].y());
    const double dz = static_cast<double>(pts[i].z()) - static_cast<double>(pts[i - 1].z());
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return true;
}

inline std::vector<mpso::Vec3> to_points(const std::vector<mpso::Cell>& cells) {
  std::vector<mpso::Vec3> v;
  for (const auto& c : cells) v.push_back(mpso::cell_centre(c));
  return v;
}

}  // namespace mpso_bench
