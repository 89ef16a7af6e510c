// The memory of the limit-aware search (flyable_search.hpp): the state
// table's nodes and slots, the open heap, the lattice's primitives and swept
// cells, and the turn-free pass's costs and bucket planes, all in arrays the
// caller lends (FlyableStore) or holds statically (FlyableScratch).
//
// Any capacity: per state (node) 24 bytes, hash slots at a load of 5/8 (6.4 bytes) and a heap entry (4
// bytes), some 35 bytes; per cell of the extent either wide costs (2 bytes
// and 8 bucket bits: 3 bytes, the host's) or compact ones (1 byte, a
// settled bit and 5 bucket bits for the 5x5x5 block, 8 for finer ones: 1.75
// bytes, FlyableCosts::kCompact, for small targets: the byte keeps an open
// cell's cost mod 256 and a settled cell's in units of 2^s / 16 cells, s
// from the extent, so the heuristic is coarser, still a lower bound); a
// table of 20 bytes per primitive and 4 per swept cell. FlyableScratch<N,
// Cells, Primitives, Swept, Costs> holds them statically: the Cortex-M4F's
// <640, 25^3, 98, 640, kCompact> is 53,9xx bytes. A search that needs more
// states, cells, bucket planes or primitives than the store holds ends
// over_capacity(): not a proof.
#pragma once

#include <cstdint>

namespace mpso {

struct FlyableNode {
  std::uint32_t cell;    // x + X (y + Y z) over the grid's extent
  std::uint32_t parent;  // node number, kNoNode for the start
  std::uint32_t heap;    // position in the open heap, kNoNode once closed
  float g;               // cost from the start (the moves' lengths)
  float h;               // the weighted estimate of the cost to the goal
  std::uint16_t heading; // primitive of the move that arrived, kNoHeading at the start
  std::uint16_t unused;
};

struct FlyablePrimitive {
  std::int8_t d[3];
  std::uint8_t length2;     // dx^2 + dy^2 + dz^2
  std::uint16_t first;      // its swept cells in FlyableStore::swept, when count != kNoSweep
  std::uint16_t count;
  std::uint16_t cost16;     // its length in 1/16 cells, rounded down (the turn-free pass)
  std::uint16_t unused;
  std::int32_t cell_step;   // what it adds to a cell's number (x + X (y + Y z)) in this search's extent
  std::int32_t bit_step;    // what it adds to a cell's bit in the grid's plane
};
constexpr std::uint16_t kNoSweep = 0xFFFFU;  // the pool was full: the move is walked (segment.hpp)

// Primitive vectors of [-4, 4]^3: the most a lattice can have (the 5x5x5
// block has 98, the 7x7x7 290).
constexpr std::uint32_t kMaxFlyablePrimitives = 578U;
constexpr std::uint32_t kFlyablePrimitives5 = 98U;

// Cells a move's segment touches, as offsets of the grid's bit index, for
// all moves of a lattice: the 5x5x5 block's 98 touch 552, 160 moves of the
// 7x7x7 block 1,264. Moves past the pool are walked instead (same answers).
constexpr std::uint32_t kFlyableSweptCells = 4096U;

// Views of the caller's arrays: `slots` has slot_mask + 1 entries, a power of
// two of at least 2 capacity. A search uses as many of them as its states
// need (the table doubles at half load, from 4,096), so its cost, page
// faults on a host included, follows the states it makes, not the store.
struct FlyableStore {
  FlyablePrimitive* primitives;  // primitive_capacity entries
  std::int32_t* swept;           // swept_capacity entries
  std::uint32_t primitive_capacity;  // a lattice with more moves (a finer block) is over capacity
  std::uint32_t swept_capacity;
  FlyableNode* nodes;
  std::uint32_t* slots;  // node number + 1, 0 = empty
  std::uint32_t* heap;   // node numbers, a binary heap on (f, -g, number)
  std::uint32_t capacity;
  std::uint32_t slot_mask;
  std::uint32_t used;    // nodes of the current (or last) search
  // The turn-free pass, for up to cell_capacity cells of the extent:
  // Either wide costs (2 bytes a cell, 1/16 cells, 0xFFFF: out of reach) or
  // compact ones (1 byte and a settled bit a cell, FlyableSearch::relax_compact()).
  std::uint16_t* to_goal;   // wide, or null
  std::uint32_t* buckets;   // bucket_planes bit planes of flyable_plane_words(cell_capacity) words
  std::uint32_t cell_capacity;
  std::uint8_t* to_goal8;   // compact, when to_goal is null
  std::uint32_t* settled;   // compact: a bit plane of the cells the pass has settled
  std::uint32_t bucket_planes;
};

// The turn-free pass keeps its open cells in rotating bit planes, one per
// whole cell of cost: a lattice whose longest move costs M cells needs
// floor(M) + 2 of them (5 for the 5x5x5 block, 8 for the 9x9x9).
constexpr std::uint32_t flyable_plane_words(std::uint32_t cells) { return (cells + 31U) / 32U; }
constexpr std::uint32_t flyable_bucket_planes(std::uint32_t primitives) {
  return primitives <= kFlyablePrimitives5 ? 5U : 8U;
}
enum class FlyableCosts : std::uint8_t { kWide, kCompact };

namespace flyable_detail {
// A power of two with room for `nodes` at a load of 5/8.
constexpr std::uint32_t slots_for(std::uint32_t nodes) {
  std::uint32_t s = 1U;
  while (5ULL * s < 8ULL * nodes) s *= 2U;
  return s;
}
}  // namespace flyable_detail

// Static storage for N states, a grid of Cells cells, lattices of up to
// Primitives moves (98: the 5x5x5 block only, for small targets) and Swept
// swept-cell offsets (constant-initialised: lands in .bss). Not to be
// copied: the store points into it.
template <std::uint32_t N, std::uint32_t Cells, std::uint32_t Primitives = kMaxFlyablePrimitives,
          std::uint32_t Swept = kFlyableSweptCells, FlyableCosts Costs = FlyableCosts::kWide>
struct FlyableScratch {
  static_assert(N >= 1U && N <= (1U << 28), "FlyableScratch size out of range");
  static_assert(Primitives >= 1U && Primitives <= kMaxFlyablePrimitives && Swept >= 1U, "FlyableScratch tables");
  static constexpr std::uint32_t kNodes = N;
  static constexpr std::uint32_t kSlots = flyable_detail::slots_for(N);
  FlyablePrimitive primitives[Primitives]{};
  std::int32_t swept[Swept]{};
  FlyableNode nodes[N]{};
  std::uint32_t slots[kSlots]{};
  std::uint32_t heap[N]{};
  static constexpr bool kCompact = Costs == FlyableCosts::kCompact;
  static constexpr std::uint32_t kPlanes = kCompact ? flyable_bucket_planes(Primitives) : 8U;
  std::uint16_t to_goal[kCompact ? 1U : Cells]{};
  std::uint8_t to_goal8[kCompact ? Cells : 1U]{};
  std::uint32_t settled[kCompact ? flyable_plane_words(Cells) : 1U]{};
  std::uint32_t buckets[kPlanes * flyable_plane_words(Cells)]{};
  FlyableStore store{};
  FlyableStore* get() {
    if (store.nodes == nullptr)
      store = FlyableStore{primitives, swept, Primitives, Swept, nodes, slots, heap, N, kSlots - 1U, 0U,
                           kCompact ? nullptr : to_goal, buckets, Cells, kCompact ? to_goal8 : nullptr,
                           kCompact ? settled : nullptr, kPlanes};
    return &store;
  }
};

}  // namespace mpso
