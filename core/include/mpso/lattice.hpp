// The waypoint lattice: every coordinate the planner produces is a multiple of
// 1/256 cell. On that lattice the segment test is exact integer arithmetic, and
// a lattice value is also an exact float (up to 2^15 cells), so waypoints can be
// printed and read back to the bit.
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

constexpr std::int32_t kLatticeScale = 256;               // lattice points per cell
constexpr float kLatticeStep = 1.0F / 256.0F;             // cell units per lattice point
constexpr float kLatticeLimit = 16384.0F;                 // |coordinate| accepted, in cells

struct LatticePoint {
  std::int32_t x;
  std::int32_t y;
  std::int32_t z;
};

// Nearest lattice index to v (halves round up). False for NaN, infinities and
// |v| >= kLatticeLimit, which no grid can contain.
constexpr bool to_lattice(float v, std::int32_t& out) {
  if (!(v > -kLatticeLimit && v < kLatticeLimit)) return false;  // also rejects NaN
  const float scaled = v * static_cast<float>(kLatticeScale) + 0.5F;  // exact: |scaled| < 2^23
  auto t = static_cast<std::int32_t>(scaled);                        // truncates toward zero
  if (static_cast<float>(t) > scaled) --t;                            // floor for negatives
  out = t;
  return true;
}

inline bool to_lattice(const Vec3& p, LatticePoint& out) {
  return to_lattice(p.x(), out.x) && to_lattice(p.y(), out.y) && to_lattice(p.z(), out.z);
}

constexpr float from_lattice(std::int32_t v) { return static_cast<float>(v) * kLatticeStep; }

// Rounds a coordinate onto the lattice; non-finite input is returned unchanged.
constexpr float snap_to_lattice(float v) {
  std::int32_t i = 0;
  return to_lattice(v, i) ? from_lattice(i) : v;
}

inline Vec3 cell_centre(const Cell& c) {
  return Vec3(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z));
}

// The cell holding a point of the grid: the nearest centre, a point exactly
// halfway between two going up (floor((lattice + 128) / 256) on each axis;
// a coordinate off the lattice's range gives 0). Per axis: as one Vec3 call
// it made the planner's deepest stack chain 176 bytes deeper.
constexpr std::int32_t cell_at(float v) {
  std::int32_t l = 0;
  to_lattice(v, l);
  return (l + kLatticeScale / 2) >> 8;
}
inline Cell cell_at(const Vec3& p) { return Cell{cell_at(p.x()), cell_at(p.y()), cell_at(p.z())}; }

}  // namespace mpso
