// The exact segment rule: a straight segment is blocked exactly when it
// touches an occupied cell (a closed unit cube: faces, edges and corners count)
// or leaves the grid volume [-0.5, N - 0.5]^3.
//
// The walk is a supercover voxel traversal in the style of Amanatides & Woo,
// done in integer arithmetic on the 1/256 lattice so that segments through
// faces, edges and corners are decided exactly, never by a rounding error.
// Coordinates are shifted by half a cell so that cell i spans [256 i, 256 (i+1)];
// the crossing time of a boundary on axis a is numer_a / |d_a|, and all axes
// are compared on one scale by multiplying with the other axes' spans.
#pragma once

#include <cstdint>

#include "mpso/lattice.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

namespace detail {

struct AxisWalk {
  std::int32_t lo;    // cells touched on this axis over the current open stretch
  std::int32_t hi;
  std::int32_t step;  // -1, 0, +1
  std::int64_t time;  // scaled time of the next boundary crossing
  std::int64_t time_step;
};

template <class Grid>
std::uint32_t count_in_box(const Grid& grid, const std::int32_t lo[3], const std::int32_t hi[3],
                           const bool crossing[3], const std::int32_t before[3],
                           std::uint32_t found, std::uint32_t stop_after) {
  for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y) {
      for (std::int32_t x = lo[0]; x <= hi[0]; ++x) {
        // Cells on the side every crossing axis is leaving were counted at the
        // previous event (or the start point).
        const std::int32_t c[3] = {x, y, z};
        bool seen = crossing[0] || crossing[1] || crossing[2];
        for (int a = 0; a < 3; ++a) seen = seen && (!crossing[a] || c[a] == before[a]);
        if (!seen && grid.blocked(x, y, z)) {
          if (++found >= stop_after) return found;
        }
      }
    }
  }
  return found;
}

}  // namespace detail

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
// `stop_after` (>= 1) have been found. Zero means the segment is free.
template <class Grid>
std::uint32_t count_blocked_cells(const Grid& grid, const LatticePoint& a, const LatticePoint& b,
                                  std::uint32_t stop_after) {
  constexpr std::int32_t S = kLatticeScale;
  // Shifted by half a cell in 64 bits: any int32 lattice point is accepted
  // (and far ones are simply outside) without signed overflow.
  const std::int64_t q0[3] = {std::int64_t{a.x} + S / 2, std::int64_t{a.y} + S / 2, std::int64_t{a.z} + S / 2};
  const std::int64_t q1[3] = {std::int64_t{b.x} + S / 2, std::int64_t{b.y} + S / 2, std::int64_t{b.z} + S / 2};
  const Cell extent = grid.extent();
  const std::int32_t ext[3] = {extent.x, extent.y, extent.z};
  // Both ends strictly inside the volume, or the segment touches an outside cell.
  for (int i = 0; i < 3; ++i) {
    const std::int64_t limit = static_cast<std::int64_t>(ext[i]) * S;
    if (q0[i] <= 0 || q1[i] <= 0 || q0[i] >= limit || q1[i] >= limit) return 1U;
  }
  // Inside the volume every coordinate fits in int32 (capacity <= 8192 cells).
  const std::int32_t p0[3] = {static_cast<std::int32_t>(q0[0]), static_cast<std::int32_t>(q0[1]),
                              static_cast<std::int32_t>(q0[2])};
  const std::int32_t p1[3] = {static_cast<std::int32_t>(q1[0]), static_cast<std::int32_t>(q1[1]),
                              static_cast<std::int32_t>(q1[2])};

  std::int64_t span[3];
  for (int i = 0; i < 3; ++i) {
    const std::int64_t d = static_cast<std::int64_t>(p1[i]) - p0[i];
    span[i] = d < 0 ? -d : d;
  }
  // t = numer_a / span_a for every axis; scale all by the product of the
  // non-zero spans so the times compare as integers. end_time is t = 1.
  const std::int64_t fx = span[0] != 0 ? span[0] : 1;
  const std::int64_t fy = span[1] != 0 ? span[1] : 1;
  const std::int64_t fz = span[2] != 0 ? span[2] : 1;
  const std::int64_t other[3] = {fy * fz, fx * fz, fx * fy};
  const std::int64_t end_time = fx * fy * fz;
  constexpr std::int64_t kNever = INT64_MAX;

  detail::AxisWalk w[3];
  for (int i = 0; i < 3; ++i) {
    const std::int32_t base = p0[i] / S;  // p0 > 0, so this is floor
    const bool on_boundary = p0[i] % S == 0;
    w[i].lo = on_boundary ? base - 1 : base;
    w[i].hi = base;
    if (p1[i] == p0[i]) {
      w[i].step = 0;
      w[i].time = kNever;
      w[i].time_step = 0;
      continue;
    }
    w[i].step = p1[i] > p0[i] ? 1 : -1;
    // Cell occupied just after leaving the start point, and the distance to its exit face.
    const std::int32_t cell = (w[i].step < 0 && on_boundary) ? base - 1 : base;
    const std::int32_t numer = w[i].step > 0 ? (cell + 1) * S - p0[i] : p0[i] - cell * S;
    w[i].time = numer * other[i];
    w[i].time_step = S * other[i];
  }

  // The start point itself: a point on a face, edge or corner touches 2, 4 or 8 cells.
  const std::int32_t start_lo[3] = {w[0].lo, w[1].lo, w[2].lo};
  const std::int32_t start_hi[3] = {w[0].hi, w[1].hi, w[2].hi};
  const bool none[3] = {false, false, false};
  std::uint32_t found = detail::count_in_box(grid, start_lo, start_hi, none, start_lo, 0U, stop_after);
  if (found >= stop_after) return found;
  // After the start point, a moving axis touches one cell per open stretch.
  for (int i = 0; i < 3; ++i) {
    if (w[i].step != 0) {
      const std::int32_t cell = (w[i].step < 0 && p0[i] % S == 0) ? w[i].hi - 1 : w[i].hi;
      w[i].lo = w[i].hi = cell;
    }
  }

  const std::uint32_t max_events = max_segment_events(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
  for (std::uint32_t event = 0; event < max_events; ++event) {
    std::int64_t t = w[0].time;
    if (w[1].time < t) t = w[1].time;
    if (w[2].time < t) t = w[2].time;
    if (t > end_time) break;  // also ends the walk when no axis moves
    // The common event: one axis crosses a face while the others stay inside
    // one cell; the only new cell is the one entered.
    const int crossings = (w[0].time == t ? 1 : 0) + (w[1].time == t ? 1 : 0) + (w[2].time == t ? 1 : 0);
    const int axis = w[0].time == t ? 0 : (w[1].time == t ? 1 : 2);
    const int o1 = axis == 0 ? 1 : 0;
    const int o2 = axis == 2 ? 1 : 2;
    if (crossings == 1 && w[o1].lo == w[o1].hi && w[o2].lo == w[o2].hi) {
      w[axis].lo = w[axis].hi = w[axis].lo + w[axis].step;
      w[axis].time += w[axis].time_step;
      if (grid.blocked(w[0].lo, w[1].lo, w[2].lo) && ++found >= stop_after) return found;
      continue;
    }
    // Otherwise every axis reaching a boundary at time t: the event point
    // touches the cells on both sides of it on those axes.
    bool crossing[3];
    std::int32_t lo[3], hi[3], before[3];
    for (int i = 0; i < 3; ++i) {
      crossing[i] = w[i].time == t;
      before[i] = w[i].lo;
      lo[i] = w[i].lo;
      hi[i] = w[i].hi;
      if (crossing[i]) {
        const std::int32_t after = w[i].lo + w[i].step;
        if (after < lo[i]) lo[i] = after;
        if (after > hi[i]) hi[i] = after;
        w[i].lo = w[i].hi = after;
        w[i].time += w[i].time_step;
      }
    }
    found = detail::count_in_box(grid, lo, hi, crossing, before, found, stop_after);
    if (found >= stop_after) return found;
  }
  return found;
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
  constexpr std::int32_t S = kLatticeScale;
  const std::int64_t u[3] = {std::int64_t{p.x} + S / 2, std::int64_t{p.y} + S / 2, std::int64_t{p.z} + S / 2};
  const Cell extent = grid.extent();
  const std::int64_t ext[3] = {extent.x, extent.y, extent.z};
  std::int32_t lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    if (u[i] <= 0 || u[i] >= ext[i] * S) return false;  // on or beyond a face of the volume
    hi[i] = static_cast<std::int32_t>(u[i] / S);
    lo[i] = u[i] % S == 0 ? hi[i] - 1 : hi[i];
  }
  for (std::int32_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int32_t x = lo[0]; x <= hi[0]; ++x)
        if (grid.blocked(x, y, z)) return false;
  return true;
}

template <class Grid>
bool point_free(const Grid& grid, const Vec3& p) {
  LatticePoint lp{};
  return to_lattice(p, lp) && point_free(grid, lp);
}

}  // namespace mpso
