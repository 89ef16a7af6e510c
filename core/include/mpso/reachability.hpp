// Proof of (un)reachability: is there any free route from start to goal?
//
// A collision-free segment touches a face-connected chain of free cells, and
// face-adjacent free cells are joined by a free segment, so reachability under
// the segment rule is 6-connected reachability. The fill needs one scratch
// grid of the same capacity (no queue, no heap): it marks reached cells and
// sweeps forward and backward until nothing changes.
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/status.hpp"

namespace mpso {

// kOk when goal is reachable from start, kUnreachable when proven not,
// or the start/goal validation status. `reached` is overwritten.
// Work: at most (cell count) sweep pairs, each visiting every cell; in open
// worlds it ends after a few sweeps.
template <class Grid>
Status check_reachable(const Grid& grid, const Cell& start, const Cell& goal, Grid& reached) {
  if (!grid.contains(start)) return Status::kStartOutsideGrid;
  if (!grid.contains(goal)) return Status::kGoalOutsideGrid;
  if (grid.blocked(start)) return Status::kStartBlocked;
  if (grid.blocked(goal)) return Status::kGoalBlocked;
  const Cell e = grid.extent();
  if (reached.reset(e.x, e.y, e.z) != Status::kOk) return Status::kInvalidExtent;
  reached.set(start);

  // A cell is reached when it is free and a face neighbour is reached.
  const auto relax = [&](int x, int y, int z, int dir) {
    if (reached.blocked(x, y, z) || grid.blocked(x, y, z)) return false;  // extent-bounded
    const auto r = [&](int dx, int dy, int dz) {
      return reached.contains(x + dx, y + dy, z + dz) && reached.blocked(x + dx, y + dy, z + dz);
    };
    if (r(-dir, 0, 0) || r(0, -dir, 0) || r(0, 0, -dir)) {
      reached.set(x, y, z);
      return true;
    }
    return false;
  };
  // `reached.blocked` is true outside the extent, so contains() guards neighbours.
  const std::uint64_t max_sweeps = static_cast<std::uint64_t>(e.x) * static_cast<std::uint64_t>(e.y) * static_cast<std::uint64_t>(e.z);
  for (std::uint64_t sweep = 0; sweep < max_sweeps; ++sweep) {
    bool changed = false;
    for (int z = 0; z < e.z; ++z)
      for (int y = 0; y < e.y; ++y)
        for (int x = 0; x < e.x; ++x) changed = relax(x, y, z, +1) || changed;
    for (int z = e.z - 1; z >= 0; --z)
      for (int y = e.y - 1; y >= 0; --y)
        for (int x = e.x - 1; x >= 0; --x) changed = relax(x, y, z, -1) || changed;
    if (reached.blocked(goal)) return Status::kOk;
    if (!changed) return Status::kUnreachable;
  }
  return reached.blocked(goal) ? Status::kOk : Status::kUnreachable;
}

}  // namespace mpso
