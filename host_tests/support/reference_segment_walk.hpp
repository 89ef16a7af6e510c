// The segment walk the lean one (core/include/mpso/segment_walk.hpp) replaced,
// kept here verbatim as the reference: 64-bit times on one common scale, one
// grid.blocked(x, y, z) per cell. test_segment_walk.cpp checks that the lean
// walk is the same function for every input, stop_after included.
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"

namespace mpso_test {
namespace reference {

struct AxisWalk {
  std::int32_t lo;
  std::int32_t hi;
  std::int32_t step;
  std::int64_t time;
  std::int64_t time_step;
};

template <class Grid>
std::uint32_t count_in_box(const Grid& grid, const std::int32_t lo[3], const std::int32_t hi[3],
                           const bool crossing[3], const std::int32_t before[3],
                           std::uint32_t found, std::uint32_t stop_after) {
  for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y) {
      for (std::int32_t x = lo[0]; x <= hi[0]; ++x) {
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

template <class Grid>
std::uint32_t count_blocked_cells(const Grid& grid, const mpso::LatticePoint& a, const mpso::LatticePoint& b,
                                  std::uint32_t stop_after) {
  constexpr std::int32_t S = mpso::kLatticeScale;
  const std::int64_t q0[3] = {std::int64_t{a.x} + S / 2, std::int64_t{a.y} + S / 2, std::int64_t{a.z} + S / 2};
  const std::int64_t q1[3] = {std::int64_t{b.x} + S / 2, std::int64_t{b.y} + S / 2, std::int64_t{b.z} + S / 2};
  const mpso::Cell extent = grid.extent();
  const std::int32_t ext[3] = {extent.x, extent.y, extent.z};
  for (int i = 0; i < 3; ++i) {
    const std::int64_t limit = static_cast<std::int64_t>(ext[i]) * S;
    if (q0[i] <= 0 || q1[i] <= 0 || q0[i] >= limit || q1[i] >= limit) return 1U;
  }
  const std::int32_t p0[3] = {static_cast<std::int32_t>(q0[0]), static_cast<std::int32_t>(q0[1]),
                              static_cast<std::int32_t>(q0[2])};
  const std::int32_t p1[3] = {static_cast<std::int32_t>(q1[0]), static_cast<std::int32_t>(q1[1]),
                              static_cast<std::int32_t>(q1[2])};
  std::int64_t span[3];
  for (int i = 0; i < 3; ++i) {
    const std::int64_t d = static_cast<std::int64_t>(p1[i]) - p0[i];
    span[i] = d < 0 ? -d : d;
  }
  const std::int64_t fx = span[0] != 0 ? span[0] : 1;
  const std::int64_t fy = span[1] != 0 ? span[1] : 1;
  const std::int64_t fz = span[2] != 0 ? span[2] : 1;
  const std::int64_t other[3] = {fy * fz, fx * fz, fx * fy};
  const std::int64_t end_time = fx * fy * fz;
  constexpr std::int64_t kNever = INT64_MAX;
  AxisWalk w[3];
  for (int i = 0; i < 3; ++i) {
    const std::int32_t base = p0[i] / S;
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
    const std::int32_t cell = (w[i].step < 0 && on_boundary) ? base - 1 : base;
    const std::int32_t numer = w[i].step > 0 ? (cell + 1) * S - p0[i] : p0[i] - cell * S;
    w[i].time = numer * other[i];
    w[i].time_step = S * other[i];
  }
  const std::int32_t start_lo[3] = {w[0].lo, w[1].lo, w[2].lo};
  const std::int32_t start_hi[3] = {w[0].hi, w[1].hi, w[2].hi};
  const bool none[3] = {false, false, false};
  std::uint32_t found = count_in_box(grid, start_lo, start_hi, none, start_lo, 0U, stop_after);
  if (found >= stop_after) return found;
  for (int i = 0; i < 3; ++i) {
    if (w[i].step != 0) {
      const std::int32_t cell = (w[i].step < 0 && p0[i] % S == 0) ? w[i].hi - 1 : w[i].hi;
      w[i].lo = w[i].hi = cell;
    }
  }
  const std::uint32_t max_events = mpso::max_segment_events(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
  for (std::uint32_t event = 0; event < max_events; ++event) {
    std::int64_t t = w[0].time;
    if (w[1].time < t) t = w[1].time;
    if (w[2].time < t) t = w[2].time;
    if (t > end_time) break;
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
    found = count_in_box(grid, lo, hi, crossing, before, found, stop_after);
    if (found >= stop_after) return found;
  }
  return found;
}

template <class Grid>
bool point_free(const Grid& grid, const mpso::LatticePoint& p) {
  constexpr std::int32_t S = mpso::kLatticeScale;
  const std::int64_t u[3] = {std::int64_t{p.x} + S / 2, std::int64_t{p.y} + S / 2, std::int64_t{p.z} + S / 2};
  const mpso::Cell extent = grid.extent();
  const std::int64_t ext[3] = {extent.x, extent.y, extent.z};
  std::int32_t lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    if (u[i] <= 0 || u[i] >= ext[i] * S) return false;
    hi[i] = static_cast<std::int32_t>(u[i] / S);
    lo[i] = u[i] % S == 0 ? hi[i] - 1 : hi[i];
  }
  for (std::int32_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int32_t x = lo[0]; x <= hi[0]; ++x)
        if (grid.blocked(x, y, z)) return false;
  return true;
}

}  // namespace reference
}  // namespace mpso_test
