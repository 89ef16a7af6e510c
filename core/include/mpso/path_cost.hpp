// Fitness of a path: the number of blocked cells its segments touch, then its
// length. Compared lexicographically, which is a length with an unbounded
// penalty per blocked cell: a collision-free path always beats a colliding
// one, and among colliding paths fewer blocked cells wins.
#pragma once

#include <cmath>
#include <cstdint>

#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

struct PathCost {
  std::uint32_t blocked_cells;
  float length;

  constexpr bool feasible() const { return blocked_cells == 0U; }
};

constexpr bool operator<(const PathCost& a, const PathCost& b) {
  return a.blocked_cells < b.blocked_cells || (a.blocked_cells == b.blocked_cells && a.length < b.length);
}

// Blocked cells counted per segment stop here: enough to rank colliding paths.
constexpr std::uint32_t kMaxBlockedPerSegment = 1024U;

// Euclidean length, summed in a fixed order (no Eigen reduction, no FMA: see vec3.hpp).
inline float segment_length(const Vec3& a, const Vec3& b) {
  const float dx = b.x() - a.x();
  const float dy = b.y() - a.y();
  const float dz = b.z() - a.z();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

template <class Grid>
PathCost segment_cost(const Grid& grid, const Vec3& a, const Vec3& b, std::uint32_t stop_after) {
  LatticePoint la{}, lb{};
  const bool on_lattice = to_lattice(a, la) && to_lattice(b, lb);
  const std::uint32_t blocked = on_lattice ? count_blocked_cells(grid, la, lb, stop_after) : stop_after;
  return PathCost{blocked, segment_length(a, b)};
}

}  // namespace mpso
