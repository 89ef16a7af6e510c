// The exact segment rule: a straight segment is blocked exactly when it
// touches an occupied cell (a closed unit cube: faces, edges and corners count)
// or leaves the grid volume [-0.5, N - 0.5]^3.
//
// The walk is a supercover voxel traversal in the style of Amanatides & Woo,
// done in integer arithmetic on the 1/256 lattice so that segments through
// faces, edges and corners are decided exactly, never by a rounding error.
// Coordinates are shifted by half a cell so that cell i spans [256 i, 256 (i+1)];
// the crossing time of a boundary on axis a is N_a / |d_a|, and two axes are
// compared by cross-multiplying, in int32 (exact for every segment: the
// differences stay below 2^29; segment_walk.hpp has the walk, that bound, and
// how the cells are read).
#pragma once

#include <cstdint>

#include "mpso/lattice.hpp"
#include "mpso/segment_walk.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// Upper bound on the boundary events of one segment on the lattice, for the
// documentation of bounded work: sum over axes of (|span| / 256 + 1), plus one.
constexpr std::uint32_t max_segment_events(std::int32_t span_x, std::int32_t span_y, std::int32_t span_z) {
  const auto a = [](std::int32_t s) {
    const std::int64_t m = s < 0 ? -std::int64_t{s} : std::int64_t{s};  // no overflow at INT32_MIN
    return static_cast<std::uint32_t>(m / kLatticeScale + 1);
  };
  return a(span_x) + a(span_y) + a(span_z) + 1U;
}

// Counts the blocked cells the closed segment a-b touches, stopping once
// `stop_after` (>= 1) have been found: min(distinct blocked cells touched,
// stop_after), and 1 when an end point is on or beyond a face of the volume
// (then the segment touches a cell outside the extent). Zero means the segment
// is free. (stop_after = 0 answers for the start point's cells alone, 0 or 1.)
//
// Grids with plane() (OccupancyGrid) are read through their bit plane, others
// through blocked(x, y, z); both run the same walk and give the same count.
template <class Grid>
std::uint32_t count_blocked_cells(const Grid& grid, const LatticePoint& a, const LatticePoint& b,
                                  std::uint32_t stop_after) {
  const Cell extent = grid.extent();
  std::uint32_t p0[3], p1[3];  // shifted by half a cell: cell i spans [256 i, 256 (i + 1)]
  const bool a_inside = detail::shift_inside(extent, a, p0);
  if (!detail::shift_inside(extent, b, p1) || !a_inside) return 1U;  // touches a cell outside the extent
  if constexpr (detail::HasPlane<Grid>::value) {
    return detail::count_on_plane(grid.plane(), a, b, p0, p1, stop_after);
  } else {
    return detail::count_segment_cells<detail::GridCells<Grid>>(grid, a, b, p0, p1, stop_after);
  }
}

template <class Grid>
bool segment_free(const Grid& grid, const LatticePoint& a, const LatticePoint& b) {
  return count_blocked_cells(grid, a, b, 1U) == 0U;
}

// Float front door. Points are rounded to the lattice first (the planner's
// points already lie on it); a non-finite or absurd coordinate is blocked.
template <class Grid>
bool segment_free(const Grid& grid, const Vec3& a, const Vec3& b) {
  LatticePoint la{}, lb{};
  if (!to_lattice(a, la) || !to_lattice(b, lb)) return false;
  return segment_free(grid, la, lb);
}

// A point touches 1, 2, 4 or 8 cells (inside one, or on a face, edge or
// corner); it is free when all of them are. Same rule as a zero-length segment.
template <class Grid>
bool point_free(const Grid& grid, const LatticePoint& p) {
  std::uint32_t q[3];
  if (!detail::shift_inside(grid.extent(), p, q)) return false;  // on or beyond a face of the volume
  if constexpr (detail::HasPlane<Grid>::value) {
    return detail::count_point_on_plane(grid.plane(), q, 1U) == 0U;
  } else {
    return detail::count_point_cells<detail::GridCells<Grid>>(grid, q, 1U) == 0U;
  }
}

template <class Grid>
bool point_free(const Grid& grid, const Vec3& p) {
  LatticePoint lp{};
  return to_lattice(p, lp) && point_free(grid, lp);
}

}  // namespace mpso
