// FlyableSearch, the moves: the cells each primitive's segment touches,
// found once per search as offsets of the grid's bit plane, and the test
// of a move against them (or the exact walk). flyable_search.hpp includes
// this file at its end (include flyable_search.hpp, not this file).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flyable_store.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"

namespace mpso {

// The move from a to b along primitive j: its swept cells read from the
// grid's bit plane, or (a grid without one, a move the pool had no room
// for) the exact walk, which gives the same answer.
// `a_bit`: plane_bit(a).
template <class Grid>
inline bool FlyableSearch<Grid>::free_move(std::int64_t a_bit, const Cell& a, const Cell& b, int j) const {
  if constexpr (detail::HasPlane<Grid>::value) {
    const FlyablePrimitive& p = lattice_[j];
    if (p.count != kNoSweep) {
      const auto& bits = grid_->plane();
      for (std::uint32_t i = p.first; i < static_cast<std::uint32_t>(p.first) + p.count; ++i)
        if (bits.get(static_cast<std::size_t>(a_bit + store_->swept[i]))) return false;
      return true;
    }
  }
  return count_blocked_cells(*grid_, lattice_point(a), lattice_point(b), 1U) == 0U;
}

// A cell's bit in the grid's plane (0 for a grid without one: unused then).
template <class Grid>
inline std::int64_t FlyableSearch<Grid>::plane_bit(const Cell& c) {
  if constexpr (detail::HasPlane<Grid>::value) {
    return static_cast<std::int64_t>(Grid::Plane::bit_index(c.x, c.y, c.z));
  } else {
    static_cast<void>(c);
    return 0;
  }
}

// For every primitive, the cells its segment touches by the exact rule (a
// walk with one occupied cell per candidate of its box), as bit offsets of
// the grid's plane: (2 |dx| + 3)(2 |dy| + 3)(2 |dz| + 3) walks each, once
// per search. Offsets past the pool's room leave that move to the walk.
template <class Grid>
inline void FlyableSearch<Grid>::sweep_moves() {
  longest16_ = 0;
  for (int j = 0; j < lattice_.size(); ++j) {
    FlyablePrimitive& p = store_->primitives[j];
    p.cost16 = sixteenths(lattice_.length(j));
    if (p.cost16 > longest16_) longest16_ = p.cost16;
    p.cell_step = p.d[0] + extent_.x * (p.d[1] + extent_.y * p.d[2]);
    p.bit_step = 0;
    p.count = kNoSweep;
  }
  if constexpr (detail::HasPlane<Grid>::value) {
    using Plane = typename Grid::Plane;
    const int k = lattice_.half();
    const int mid = k + 1;
    OneCell probe{Cell{2 * k + 3, 2 * k + 3, 2 * k + 3}, Cell{0, 0, 0}};
    const LatticePoint from{mid * kLatticeScale, mid * kLatticeScale, mid * kLatticeScale};
    std::uint32_t used = 0;
    for (int j = 0; j < lattice_.size(); ++j) {
      FlyablePrimitive& p = store_->primitives[j];
      p.bit_step = bit_offset<Plane>(p.d[0], p.d[1], p.d[2]);
      const LatticePoint to{(mid + p.d[0]) * kLatticeScale, (mid + p.d[1]) * kLatticeScale,
                            (mid + p.d[2]) * kLatticeScale};
      p.first = static_cast<std::uint16_t>(used);
      p.count = 0;
      bool fits = true;
      for (int dz = lower(p.d[2]); fits && dz <= upper(p.d[2]); ++dz)
        for (int dy = lower(p.d[1]); fits && dy <= upper(p.d[1]); ++dy)
          for (int dx = lower(p.d[0]); fits && dx <= upper(p.d[0]); ++dx) {
            probe.occupied = Cell{mid + dx, mid + dy, mid + dz};
            if (count_blocked_cells(probe, from, to, 1U) == 0U) continue;
            if (used == store_->swept_capacity) {
              fits = false;
              break;
            }
            store_->swept[used++] = bit_offset<Plane>(dx, dy, dz);
            ++p.count;
          }
      if (!fits) {
        used = p.first;
        p.count = kNoSweep;
      }
    }
  }
}

// What a move of (dx, dy, dz) cells adds to a cell's bit in the plane.
template <class Grid>
template <class Plane>
inline std::int32_t FlyableSearch<Grid>::bit_offset(int dx, int dy, int dz) {
  return dx + dy * static_cast<std::int32_t>(Plane::kRowBits) + dz * static_cast<std::int32_t>(Plane::kPlaneBits);
}

template <class Grid>
inline int FlyableSearch<Grid>::lower(int d) {
  return (d < 0 ? d : 0) - 1;
}

template <class Grid>
inline int FlyableSearch<Grid>::upper(int d) {
  return (d > 0 ? d : 0) + 1;
}

}  // namespace mpso
