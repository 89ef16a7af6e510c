#include "window.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace mpso_host::svg {

namespace {

// Zoom when the path's neighbourhood is at most this share of the map's volume.
constexpr double kZoomShare = 0.25;

}  // namespace

Window whole_map(const Scenario& s) {
  Window w;
  for (int a = 0; a < 3; ++a) w.hi[a] = s.extent[a] - 1;
  return w;
}

// The path's neighbourhood: the bounding box of the waypoints, start and goal,
// grown on every axis by max(8 cells, half the box's largest side) so the
// obstacles the path avoids stay in view, clipped to the map. The whole map
// when that is not much smaller than the map: zooming a path that crosses the
// world would only cut its context away.
Window path_window(const Scenario& s, const PlanResult& r, bool& zoomed) {
  const Window all = whole_map(s);
  zoomed = false;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const auto take = [&lo, &hi](double x, double y, double z) {
    const double p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  };
  for (const auto& w : r.waypoints) {
    take(static_cast<double>(w[0]), static_cast<double>(w[1]), static_cast<double>(w[2]));
  }
  for (const mpso::Cell& c : {s.start, s.goal}) {
    if (c != kNoCell) take(c.x, c.y, c.z);
  }
  if (lo[0] > hi[0]) return all;
  const double side = std::max(hi[0] - lo[0], std::max(hi[1] - lo[1], hi[2] - lo[2]));
  const double margin = std::max(8.0, 0.5 * side);
  Window w;
  for (int a = 0; a < 3; ++a) {
    // Cell c covers [c - 0.5, c + 0.5].
    w.lo[a] = std::max(all.lo[a], static_cast<int>(std::floor(lo[a] - margin + 0.5)));
    w.hi[a] = std::min(all.hi[a], static_cast<int>(std::ceil(hi[a] + margin - 0.5)));
    if (w.lo[a] > w.hi[a]) return all;
  }
  if (static_cast<double>(w.cells()) > kZoomShare * static_cast<double>(all.cells())) return all;
  zoomed = true;
  return w;
}

Voxels rasterize(const Scenario& s, const Window& w) {
  Voxels v;
  v.win = w;
  v.occ.assign(w.cells(), 0U);
  for (const auto& b : s.boxes) {
    const int x0 = std::max(b.min.x, w.lo[0]), x1 = std::min(b.max.x, w.hi[0]);
    const int y0 = std::max(b.min.y, w.lo[1]), y1 = std::min(b.max.y, w.hi[1]);
    const int z0 = std::max(b.min.z, w.lo[2]), z1 = std::min(b.max.z, w.hi[2]);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) v.occ[v.index(x, y, z)] = 1U;
  }
  for (const auto& c : s.cells) {
    if (w.contains(c.x, c.y, c.z)) v.occ[v.index(c.x, c.y, c.z)] = 1U;
  }
  return v;
}

HeightMap height_map(const Scenario& s, const Window& w, int block) {
  HeightMap m;
  m.block = block;
  m.nx = (w.n(0) + block - 1) / block;
  m.ny = (w.n(1) + block - 1) / block;
  m.h.assign(static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny), 0);
  const auto raise = [&m, &w](int x, int y, int top) {
    const std::size_t i = static_cast<std::size_t>((y - w.lo[1]) / m.block) * static_cast<std::size_t>(m.nx) +
                          static_cast<std::size_t>((x - w.lo[0]) / m.block);
    if (m.h[i] < top) m.h[i] = top;
  };
  for (const auto& b : s.boxes) {
    if (b.max.z < w.lo[2] || b.min.z > w.hi[2]) continue;
    const int top = std::min(b.max.z, w.hi[2]) + 1 - w.lo[2];
    for (int y = std::max(b.min.y, w.lo[1]); y <= std::min(b.max.y, w.hi[1]); ++y)
      for (int x = std::max(b.min.x, w.lo[0]); x <= std::min(b.max.x, w.hi[0]); ++x) raise(x, y, top);
  }
  for (const auto& c : s.cells) {
    if (w.contains(c.x, c.y, c.z)) raise(c.x, c.y, c.z + 1 - w.lo[2]);
  }
  return m;
}

std::string range_text(const Window& w) {
  std::string o;
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    o += std::string(a == 0 ? "" : ", ") + axis[a] + " " + std::to_string(w.lo[a]) + "\u2013" + std::to_string(w.hi[a]);
  }
  return o;
}

}  // namespace mpso_host::svg
