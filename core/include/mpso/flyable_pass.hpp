// FlyableSearch, the turn-free pass: every cell's cost to the goal without
// the turn limit (Dial's algorithm in rotating bucket planes, wide or
// compact costs), and the heuristic the A* reads from it (or, in the direct
// search, from the straight line). flyable_search.hpp includes this file
// at its end (include flyable_search.hpp, not this file).
//
// With wide costs (and moves of at most kDirectedLongest16) the pass is
// directed: a cell's bucket is its cost plus a lower bound on the way from
// the start to it (14/16 of the straight line, in 1/16 cells rounded
// down), as A* from the goal to the start. That bound is consistent: a
// move of length m >= 1 changes floor(14 d) by at most floor(14 m) + 1,
// and the float rounding of either end by one more, never more than the
// move's cost floor(16 m) (16 m >= 14 m + 2; 15/16 would leave no room
// for the rounding), so no move leads into a lower bucket and every cost
// is final once its bucket is done; but a move may stay in its bucket (it
// raises the sum by less than a cell), so a cell taken early in its bucket
// is opened again when a later one makes it cheaper. The pass settles the
// cells near the way from the start to the goal first, not the ball around
// the goal: it stops after a fraction of the map.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flyable_store.hpp"

namespace mpso {

template <class Grid>
inline void FlyableSearch<Grid>::begin_pass() {
  FlyableStore& store = *store_;
  direct_ = false;
  store.used = 0U;
  heap_size_ = 0;
  reset_table(store.slot_mask + 1U < kFirstTable ? store.slot_mask + 1U : kFirstTable);
  const std::uint32_t cells = cells_;
  // Wide costs take 8 planes (a mask, not a division); compact ones as
  // many as the longest move needs.
  compact_ = store.to_goal == nullptr;
  planes_ = compact_ ? 2U + longest16_ / 16U : 8U;
  // An open cell's bucket is at most 16 + 29 / 16 of the longest move above
  // the lowest one: within the 8 planes for moves up to 3.8 cells.
  directed_ = !compact_ && longest16_ <= kDirectedLongest16;
  if (store.cell_capacity < cells || store.bucket_planes < planes_) {
    state_ = State::kOverCapacity;
    return;
  }
  // The turn-free pass: every cell's cost to the goal over the same
  // moves without the turn limit, a lower bound on the real one. The
  // settled costs are kept in units of 2^shift_ / 16 cells, enough for
  // 254 units to span the extent's X + Y + Z.
  bucket_words_ = flyable_plane_words(cells);
  for (std::uint32_t i = 0; i < planes_ * bucket_words_; ++i) store.buckets[i] = 0U;
  if (compact_) {
    for (std::uint32_t i = 0; i < bucket_words_; ++i) store.settled[i] = 0U;
  } else {
    for (std::uint32_t i = 0; i < cells; ++i) store.to_goal[i] = kUnreached;
  }
  for (std::uint32_t i = 0; i < kMaxPlanes; ++i) bucket_count_[i] = 0U;
  const std::uint32_t span16 = 16U * static_cast<std::uint32_t>(extent_.x + extent_.y + extent_.z);
  shift_ = 0;
  while ((kCoarseMax << shift_) < span16) ++shift_;
  pending_ = 0;
  bucket_ = 0;
  scan_word_ = 0;
  stop_bucket_ = kNoStop;  // until the start is settled
  pass_complete_ = false;
  cap16_ = kNoStop;
  if (compact_) {
    store.to_goal8[goal_cell_] = 0U;
  } else {
    store.to_goal[goal_cell_] = 0U;
  }
  bucket_ = bound16(goal_) / 16U;  // 0 but when directed: the lowest bucket is the goal's
  bucket_add(goal_cell_, bucket_);
  state_ = State::kToGoal;
}

// The turn-free cost, capped where the pass stopped early (every cell
// cheaper than the cap is settled, every other costs at least the cap).
// In the direct search: the straight line to the goal, lengthened where
// the climb (descent) limit asks for more horizontal run than the line
// has (every move rises at most tan(limit) times its run).
template <class Grid>
inline float FlyableSearch<Grid>::heuristic(std::uint32_t cell) const {
  if (direct_) {
    const Cell c = cell_of(cell);
    const float dx = static_cast<float>(goal_.x - c.x);
    const float dy = static_cast<float>(goal_.y - c.y);
    const float dz = static_cast<float>(goal_.z - c.z);
    const float run2 = dx * dx + dy * dy;
    const float need2 = dz > 0.0F ? climb_run2_ * dz * dz : descent_run2_ * dz * dz;
    return kWeight * std::sqrt((run2 > need2 ? run2 : need2) + dz * dz);
  }
  std::uint32_t v = cap16_;
  if (directed_) {
    // Unsettled: every cell whose bucket is below the cap's is settled, so
    // its cost is at least the cap less its bound from the start.
    const std::uint32_t h = to_start16(cell_of(cell));
    const std::uint32_t g = store_->to_goal[cell];
    const bool settled = g != kUnreached && !is_open_in(cell, (g + h) / 16U);
    v = settled ? g : (cap16_ > h ? cap16_ - h : 0U);
  } else if (!compact_) {
    v = store_->to_goal[cell];
  } else if (is_settled(cell)) {
    v = static_cast<std::uint32_t>(store_->to_goal8[cell]) << shift_;
  }
  return kWeight * static_cast<float>(v < cap16_ ? v : cap16_) * (1.0F / 16.0F);
}

// Settled by the pass (after a complete pass: reaches the goal).
template <class Grid>
inline bool FlyableSearch<Grid>::is_settled(std::uint32_t cell) const {
  if (!compact_) return store_->to_goal[cell] != kUnreached && !is_open_wide(cell);
  return ((store_->settled[cell / 32U] >> (cell % 32U)) & 1U) != 0U;
}

template <class Grid>
inline bool FlyableSearch<Grid>::is_open_wide(std::uint32_t cell) const {
  return is_open_in(cell, (store_->to_goal[cell] + bound16(cell_of(cell))) / 16U);
}

// Open in bucket b (a wide cost's, bound16() included).
template <class Grid>
inline bool FlyableSearch<Grid>::is_open_in(std::uint32_t cell, std::uint32_t b) const {
  return b >= bucket_ && ((plane(b)[cell / 32U] >> (cell % 32U)) & 1U) != 0U;
}

// A compact open cell's cost: its byte is the cost mod 256, and every
// open cost lies in [16 bucket_, 16 bucket_ + 16 + longest16_), less than
// 256 wide.
template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::open_cost(std::uint32_t cell) const {
  const std::uint32_t base = 16U * bucket_;
  return base + ((static_cast<std::uint32_t>(store_->to_goal8[cell]) - base) & 0xFFU);
}

// Bucket b of the turn-free pass holds the open cells whose cost is
// b cells (rounded down), in plane b mod planes_.
template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::plane_of(std::uint32_t b) const {
  return compact_ ? b % planes_ : b & 7U;
}

template <class Grid>
inline std::uint32_t* FlyableSearch<Grid>::plane(std::uint32_t b) const {
  return store_->buckets + static_cast<std::size_t>(plane_of(b)) * bucket_words_;
}

template <class Grid>
inline void FlyableSearch<Grid>::bucket_add(std::uint32_t cell, std::uint32_t b) {
  plane(b)[cell / 32U] |= 1U << (cell % 32U);
  ++bucket_count_[plane_of(b)];
  ++pending_;
}

template <class Grid>
inline void FlyableSearch<Grid>::bucket_remove(std::uint32_t cell, std::uint32_t b) {
  plane(b)[cell / 32U] &= ~(1U << (cell % 32U));
  --bucket_count_[plane_of(b)];
  --pending_;
}

// One cell of the turn-free pass: Dial's algorithm from the goal,
// backwards (the cell before c along move d is c - d). Every move costs at
// least one cell, so the open cells of the lowest bucket are final and are
// taken in cell order. Finding the next one may scan the rest of a plane
// (at most bucket_words_ words). When it ends, the search proper starts, or
// ends at once when the start cannot reach the goal even without the turn
// limit.
template <class Grid>
inline void FlyableSearch<Grid>::relax_one() {
  std::uint32_t ci = kNoNode;
  while (ci == kNoNode) {
    if (pending_ == 0U || bucket_ > stop_bucket_) {
      if (!is_settled(start_cell_)) {
        state_ = State::kExhausted;
        return;
      }
      pass_complete_ = pending_ == 0U;
      cap16_ = pass_complete_ ? kNoStop : (stop_bucket_ + 1U) * 16U;
      state_ = State::kSearching;
      push(add(start_cell_, kNoHeading, kNoNode, 0.0F));
      return;
    }
    std::uint32_t* words = plane(bucket_);
    if (bucket_count_[plane_of(bucket_)] == 0U) {
      ++bucket_;  // this bucket is done (a saturated one may refill itself: see below)
      scan_word_ = 0;
      continue;
    }
    while (scan_word_ < bucket_words_ && words[scan_word_] == 0U) ++scan_word_;
    if (scan_word_ == bucket_words_) {
      scan_word_ = 0;  // only wide costs' saturated bucket gains cells behind its scan
      continue;
    }
    const std::uint32_t w = words[scan_word_];
    std::uint32_t bit = 0;
    while (((w >> bit) & 1U) == 0U) ++bit;
    ci = scan_word_ * 32U + bit;
    bucket_remove(ci, bucket_);
  }
  ++relaxed_;
  // Once the start is settled the pass goes on to twice its cost (plus 8
  // cells; directed: 2 cells past its bucket, where on the bench's worlds
  // the search expanded the same states as with the pass to twice the
  // cost), enough for the search's frontier; the rest of a large map is
  // left (its cells get the cap, less their bound from the start when
  // directed, as their heuristic).
  if (ci == start_cell_) {
    const std::uint32_t stop = directed_ ? bucket_ + 2U : 2U * bucket_ + 8U;
    stop_bucket_ = compact_ || stop < kSaturated / 16U ? stop : kSaturated / 16U;
  }
  if (compact_) {
    relax_compact(ci);
  } else {
    relax_wide(ci);
  }
}

// Wide costs: each cell's exact cost in 1/16 cells (saturating at 4095.9
// cells), 0xFFFF while out of reach.
template <class Grid>
inline void FlyableSearch<Grid>::relax_wide(std::uint32_t ci) {
  std::uint16_t* const to_goal = store_->to_goal;
  const Cell c = cell_of(ci);
  const std::int64_t c_bit = plane_bit(c);
  const std::uint32_t here = to_goal[ci];
  const bool all_inside = interior(c);
  const int moves = lattice_.size();
  // No cost here saturates when the longest move cannot (almost always).
  const bool saturates = here + longest16_ >= kSaturated;
  for (int j = 0; j < moves; ++j) {
    const FlyablePrimitive& p = lattice_[j];
    if (!all_inside && !inside(Cell{c.x - p.d[0], c.y - p.d[1], c.z - p.d[2]})) continue;
    const std::uint32_t bi = static_cast<std::uint32_t>(static_cast<std::int64_t>(ci) - p.cell_step);
    const std::uint32_t sum = here + p.cost16;
    const std::uint16_t cost = static_cast<std::uint16_t>(saturates && sum >= kSaturated ? kSaturated : sum);
    const std::uint16_t old = to_goal[bi];
    if (!(cost < old)) continue;
    // Formed only for the few moves that improve (formed before the cost
    // test, the loop took 12 % more instructions).
    const Cell prior{c.x - p.d[0], c.y - p.d[1], c.z - p.d[2]};
    if (!free_move(c_bit - p.bit_step, prior, c, j)) continue;
    // Directed, a cell taken from this bucket may still get cheaper from
    // one taken after it (a move can raise the bucket's sum by less than a
    // cell): it is opened again, in this bucket or a later one.
    const std::uint32_t h = bound16(prior);
    if (old != kUnreached && is_open_in(bi, (old + h) / 16U)) bucket_remove(bi, (old + h) / 16U);
    to_goal[bi] = cost;
    bucket_add(bi, (cost + h) / 16U);
  }
}

// Compact costs, one byte a cell: an open cell's byte is its cost mod 256
// (open_cost()), a settled one's (settled plane) its cost in units of
// 2^shift_ / 16 cells rounded down, at most kCoarseMax: the heuristic
// loses some resolution, never its lower bound.
template <class Grid>
inline void FlyableSearch<Grid>::relax_compact(std::uint32_t ci) {
  const Cell c = cell_of(ci);
  const std::int64_t c_bit = plane_bit(c);
  const std::uint32_t here = open_cost(ci);
  std::uint8_t* const to_goal = store_->to_goal8;
  const std::uint32_t* const settled = store_->settled;
  settled_set(ci);
  const std::uint32_t coarse = here >> shift_;
  to_goal[ci] = static_cast<std::uint8_t>(coarse < kCoarseMax ? coarse : kCoarseMax);
  // Locals, not members, in the loop: its byte stores may alias anything.
  const std::uint32_t base = 16U * bucket_;
  const std::uint32_t* open_planes[16];  // bucket bucket_ + k's plane: every open cost's bucket is in there
  for (std::uint32_t k = 0; k < 16U; ++k) open_planes[k] = plane(bucket_ + k);
  const Cell ext = extent_;
  const bool all_inside = interior(c);
  const int moves = lattice_.size();
  for (int j = 0; j < moves; ++j) {
    const FlyablePrimitive& p = lattice_[j];
    const Cell prior{c.x - p.d[0], c.y - p.d[1], c.z - p.d[2]};
    if (!all_inside && !(prior.x >= 0 && prior.y >= 0 && prior.z >= 0 && prior.x < ext.x && prior.y < ext.y &&
                       prior.z < ext.z))
      continue;
    const std::uint32_t bi = static_cast<std::uint32_t>(static_cast<std::int64_t>(ci) - p.cell_step);
    if (((settled[bi / 32U] >> (bi % 32U)) & 1U) != 0U) continue;  // cheaper already: every open cost is at least here's
    const std::uint32_t cost = here + p.cost16;
    const std::uint32_t old = base + ((static_cast<std::uint32_t>(to_goal[bi]) - base) & 0xFFU);
    const bool open = ((open_planes[(old / 16U - bucket_) % 16U][bi / 32U] >> (bi % 32U)) & 1U) != 0U;
    if (open && !(cost < old)) continue;
    if (!free_move(c_bit - p.bit_step, prior, c, j)) continue;
    if (open) bucket_remove(bi, old / 16U);
    to_goal[bi] = static_cast<std::uint8_t>(cost & 0xFFU);
    bucket_add(bi, cost / 16U);
  }
}

// 14/16 of the straight line from the start to c, in 1/16 cells rounded
// down (IEEE sqrt and products: the same bits on every target).
template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::to_start16(const Cell& c) const {
  const std::int64_t dx = c.x - start_.x, dy = c.y - start_.y, dz = c.z - start_.z;
  return static_cast<std::uint32_t>(14.0F * std::sqrt(static_cast<float>(dx * dx + dy * dy + dz * dz)));
}

// What a wide cost adds for its bucket: the bound from the start when
// directed, else nothing.
template <class Grid>
inline std::uint32_t FlyableSearch<Grid>::bound16(const Cell& c) const {
  return directed_ ? to_start16(c) : 0U;
}

template <class Grid>
inline void FlyableSearch<Grid>::settled_set(std::uint32_t cell) {
  store_->settled[cell / 32U] |= 1U << (cell % 32U);
}

}  // namespace mpso
