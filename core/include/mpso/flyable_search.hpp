// A route that knows the flight limits (issue 17): a search over
// (cell, heading) states of a lattice of motion primitives, as lattice
// planners (Pivtoraiko and Kelly) and hybrid A* do, so that a climb between
// two walls can zig-zag where a grid route would go straight up.
//
// The lattice, made from the limits (FlyableLattice):
//  - a move goes from a cell centre c to c + d, d a primitive integer vector
//    (gcd 1) of the block [-K, K]^3, whose climb or descent is within the
//    limit, and whose straight segment is free by the exact segment rule
//    (segment.hpp);
//  - a state is (cell, the last move's d); two consecutive moves are allowed
//    when the turn between them is within the turn limit; the first move from
//    the start has no turn, nor has the goal (as in flight_limits.hpp);
//  - K = 2 (98 directions of the 5x5x5 block) unless a climb or descent limit
//    is below the block's gentlest slope (19.47 degrees) or the turn limit
//    below its finest turn (15.79): then K = 3 (gentlest 13.26, finest 5.77)
//    or K = 4 (10.02, 2.70). Below 10.02 degrees the lattice has no move that
//    climbs (or descends), below 2.70 none that turns within the limit:
//    decides() is false then (for a climb, when the start and goal are at
//    different heights), and an exhausted search proves nothing.
// Every test is the planner's own (FlightLimits on integer differences, which
// are exact in float; count_blocked_cells), so a route this search returns is
// a path the evaluator scores as feasible.
//
// The search: A* on the cost to the goal without the turn limit (below),
// weighted by kWeight = 1.1 so that a route is found after far fewer
// expansions than an optimal one needs (on the walls regression world 240
// instead of 242,000), at most 10 % longer than the lattice optimum; the
// swarm and the refinement shorten it afterwards. Ties are broken by the
// larger g, then by the node's number, so the order of expansion, and the
// route, are the same bits on every target. Exhausting the open list without reaching the goal
// expands every state reachable from the start: then no path along the
// lattice within the limits exists (exhausted()).
//
// Two phases. First the direct search: A* on the straight line to the goal
// (lengthened where the climb or descent limit asks for more run than the
// line has), at most kDirectExpansions (1,024) expansions or until the store
// is full; in open worlds (floating slabs, most short routes) it finds the
// route for a fraction of a pass's cost. Then, if it did not end, the search
// starts over on the exact cost to the goal without the turn limit, from a
// turn-free pass over cells (Dial's algorithm with buckets of one cell,
// costs in 1/16 cells rounded down, so it never overestimates); a cell from
// which even that pass cannot reach the goal is never entered, and a start
// it cannot reach ends the search at once, proven (the vertical shaft: no
// state is expanded after the direct search's budget). Exhaustion in either
// phase is a proof.
//
// Memory: the caller's FlyableStore, any capacity: per state (node) 24
// bytes, hash slots at a load of 5/8 (6.4 bytes) and a heap entry (4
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
//
// Work: begin() walks each primitive's box once against a one-cell probe
// (sweep_moves()). One step() expands one state (at most H moves, H <= 578
// primitives, each a turn test, the swept cells' bit tests and a hash probe,
// plus a heap update of log2(N) swaps), or relaxes one cell of the
// turn-free pass (at most H moves, each a few bit tests of its swept cells,
// plus a scan of at most one bucket plane, C / 32 words for C cells); the
// switch to the pass clears the table's first 4,096 slots and the pass's
// planes. A whole search: at most kDirectExpansions + N expansions, C cell
// steps and C / 32 words per bucket of the pass (one bucket per cell of the
// longest cost). route() then costs at most L * 32 segment walks of at most
// the route's length each (L the lattice route's moves).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flight_limits.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/vec3.hpp"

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

// The motion primitives allowed by the climb and descent limits, kept in
// the caller's store (a planner without one pays nothing for them).
class FlyableLattice {
 public:
  // False when the lattice has more moves than `capacity` (the table then
  // holds the first `capacity` of them: not a lattice to search).
  bool build(const FlightLimits& limits, FlyablePrimitive* table, std::uint32_t capacity) {
    primitives_ = table;
    for (int i = 0; i < 49; ++i) root_[i] = std::sqrt(static_cast<float>(i));
    half_ = 2;
    // The gentlest climb of block K is 1 / sqrt(2 K^2) (the move (K, K, 1)),
    // its finest turn that between (K, K, K - 1) and the next direction in.
    while (half_ < 4 && (too_gentle(limits, 1) || too_gentle(limits, -1) || too_fine(limits))) ++half_;
    turns_fit_ = !too_fine(limits);
    count_ = 0;
    climbs_ = false;
    descends_ = false;
    const int k = half_;
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          if (gcd(gcd(abs_of(dx), abs_of(dy)), abs_of(dz)) != 1) continue;
          const Vec3 d(static_cast<float>(dx), static_cast<float>(dy), static_cast<float>(dz));
          if (limits.segment_excess(Vec3::Zero(), d) != 0.0F) continue;
          if (static_cast<std::uint32_t>(count_) == capacity) return false;
          FlyablePrimitive& p = primitives_[count_++];
          p.d[0] = static_cast<std::int8_t>(dx);
          p.d[1] = static_cast<std::int8_t>(dy);
          p.d[2] = static_cast<std::int8_t>(dz);
          p.length2 = static_cast<std::uint8_t>(dx * dx + dy * dy + dz * dz);
          climbs_ = climbs_ || dz > 0;
          descends_ = descends_ || dz < 0;
        }
    return true;
  }

  int size() const { return count_; }
  int half() const { return half_; }
  const FlyablePrimitive& operator[](int i) const { return primitives_[i]; }
  float length(int i) const { return root_[primitives_[i].length2]; }
  Vec3 direction(int i) const {
    return Vec3(static_cast<float>(primitives_[i].d[0]), static_cast<float>(primitives_[i].d[1]),
                static_cast<float>(primitives_[i].d[2]));
  }
  // The lattice can join start and goal heights and turn within the limit
  // at all: then an exhausted search is a proof.
  bool decides(const Cell& start, const Cell& goal) const {
    return turns_fit_ && (goal.z <= start.z || climbs_) && (goal.z >= start.z || descends_);
  }

 private:
  static int abs_of(int v) { return v < 0 ? -v : v; }
  static int gcd(int a, int b) {
    while (b != 0) {
      const int t = a % b;
      a = b;
      b = t;
    }
    return a;
  }
  // Every climbing (sign 1) or descending (-1) move of block half_ breaks the
  // limit, while the next block would have one within it.
  bool too_gentle(const FlightLimits& limits, int sign) const {
    const float k = static_cast<float>(half_);
    const Vec3 gentlest(k, k, static_cast<float>(sign));
    return limits.segment_excess(Vec3::Zero(), gentlest) != 0.0F;
  }

  // Even the block's finest turn (15.79, 5.77, 2.70 degrees for K = 2, 3, 4)
  // breaks the turn limit: the lattice could fly straight lines only.
  bool too_fine(const FlightLimits& limits) const {
    const float k = static_cast<float>(half_);
    const Vec3 u(k, k, k - 1.0F);
    const Vec3 v = half_ == 2 ? Vec3(1.0F, 1.0F, 1.0F) : Vec3(k - 1.0F, k - 1.0F, k - 2.0F);
    return limits.turn_excess(u, v) != 0.0F;
  }

  FlyablePrimitive* primitives_ = nullptr;
  float root_[49] = {};  // sqrt(0..48), correctly rounded on every target (IEEE sqrt)
  int count_ = 0;
  int half_ = 0;  // build() sets it
  bool climbs_ = false;
  bool descends_ = false;
  bool turns_fit_ = false;
};

template <class Grid>
class FlyableSearch {
 public:
  static constexpr std::uint32_t kNoNode = 0xFFFFFFFFU;
  static constexpr std::uint16_t kNoHeading = 0xFFFFU;
  static constexpr float kWeight = 1.1F;       // on the distance to the goal: see the file comment
  static constexpr std::uint32_t kDirectExpansions = 1024U;  // before the turn-free pass

  enum class State : std::uint8_t { kIdle, kToGoal, kSearching, kFound, kExhausted, kOverCapacity };

  // Starts a search from `start` to `goal` (clears the first 4,096 slots of
  // the state table and the extent's cells).
  // `direct_expansions`: the direct search's budget (0: the pass at once).
  void begin(const Grid& grid, const Cell& start, const Cell& goal, const FlightLimits& limits,
             FlyableStore& store, std::uint32_t direct_expansions = kDirectExpansions) {
    direct_budget_ = direct_expansions;
    grid_ = &grid;
    store_ = &store;
    limits_ = limits;
    extent_ = grid.extent();
    const bool fits = lattice_.build(limits, store.primitives, store.primitive_capacity);
    if (fits) sweep_moves();
    // The lattice's steepest climb and descent, as (run / rise)^2.
    climb_run2_ = -1.0F;  // no such move yet
    descent_run2_ = -1.0F;
    for (int j = 0; fits && j < lattice_.size(); ++j) {
      const FlyablePrimitive& p = lattice_[j];
      if (p.d[2] == 0) continue;
      const float r = static_cast<float>(p.d[0] * p.d[0] + p.d[1] * p.d[1]) / static_cast<float>(p.d[2] * p.d[2]);
      float& least = p.d[2] > 0 ? climb_run2_ : descent_run2_;
      if (least < 0.0F || r < least) least = r;
    }
    if (climb_run2_ < 0.0F) climb_run2_ = 0.0F;  // the goal above is out of reach then anyway
    if (descent_run2_ < 0.0F) descent_run2_ = 0.0F;
    start_ = start;
    goal_ = goal;
    start_cell_ = index_of(start);
    goal_cell_ = index_of(goal);
    store.used = 0U;
    reset_table(store.slot_mask + 1U < kFirstTable ? store.slot_mask + 1U : kFirstTable);
    heap_size_ = 0;
    expanded_ = 0;
    relaxed_ = 0;
    found_ = kNoNode;
    const std::uint32_t cells = static_cast<std::uint32_t>(extent_.x) * static_cast<std::uint32_t>(extent_.y) *
                                static_cast<std::uint32_t>(extent_.z);
    cells_ = cells;
    if (!fits || store.capacity < 1U) {
      state_ = State::kOverCapacity;
      return;
    }
    // First the direct search: no pass, the straight-line estimate. Most
    // routes are found in a few hundred expansions that way; the pass is
    // paid only when it takes more (or the store is full).
    direct_ = true;
    pass_complete_ = false;
    state_ = State::kSearching;
    push(add(start_cell_, kNoHeading, kNoNode, 0.0F));
  }

  // The direct search took too long: start again with the turn-free pass.
  void begin_pass() {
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
    bucket_add(goal_cell_, 0U);
    state_ = State::kToGoal;
  }

  // One unit: a cell of the turn-free pass, or an expansion of the search;
  // true while either goes on.
  bool step() {
    if (state_ == State::kToGoal) {
      relax_one();
      return true;
    }
    if (state_ != State::kSearching) return false;
    if (heap_size_ == 0U) {
      state_ = State::kExhausted;
      return false;
    }
    if (direct_ && expanded_ == direct_budget_) {
      begin_pass();
      return state_ == State::kToGoal;
    }
    const std::uint32_t current = pop();
    FlyableNode& node = store_->nodes[current];
    ++expanded_;
    if (node.cell == goal_cell_) {
      found_ = current;
      state_ = State::kFound;
      return false;
    }
    const Cell c = cell_of(node.cell);
    const std::int64_t c_bit = plane_bit(c);
    const std::uint16_t heading = node.heading;
    const float g = node.g;
    const Vec3 in = heading == kNoHeading ? Vec3::Zero() : lattice_.direction(heading);
    for (int j = 0; j < lattice_.size(); ++j) {
      const FlyablePrimitive& p = lattice_[j];
      const Cell next{c.x + p.d[0], c.y + p.d[1], c.z + p.d[2]};
      if (!inside(next)) continue;
      if (heading != kNoHeading && j != heading && limits_.turn_excess(in, lattice_.direction(j)) != 0.0F) continue;
      const float cost = g + lattice_.length(j);
      const std::uint32_t key = static_cast<std::uint32_t>(static_cast<std::int64_t>(node.cell) + p.cell_step);
      if (pass_complete_ && !is_settled(key)) continue;  // the goal is out of reach from there
      const std::uint32_t existing = find(key, static_cast<std::uint16_t>(j));
      if (existing != kNoNode) {
        FlyableNode& e = store_->nodes[existing];
        if (e.heap == kNoNode || !(cost < e.g)) continue;  // closed, or no better
        if (!free_move(c_bit, c, next, j)) continue;
        e.g = cost;
        e.parent = current;
        sift_up(e.heap);
        continue;
      }
      if (!free_move(c_bit, c, next, j)) continue;
      if (store_->used == store_->capacity) {
        if (direct_) {
          begin_pass();
          return state_ == State::kToGoal;
        }
        state_ = State::kOverCapacity;
        return false;
      }
      push(add(key, static_cast<std::uint16_t>(j), current, cost));
    }
    return true;
  }

  State state() const { return state_; }
  bool found() const { return state_ == State::kFound; }
  // The search expanded every reachable state: no lattice route exists.
  bool exhausted() const { return state_ == State::kExhausted; }
  bool over_capacity() const { return state_ == State::kOverCapacity; }
  // An exhausted search proves that no flyable path exists (see the file comment).
  bool decides() const { return lattice_.decides(start_, goal_); }
  std::uint32_t expanded() const { return expanded_; }
  std::uint32_t relaxed() const { return relaxed_; }
  std::uint32_t nodes_used() const { return store_ == nullptr ? 0U : store_->used; }
  const FlyableLattice& lattice() const { return lattice_; }

  // After found(): the route's turning points (start and goal excluded),
  // `emit(k, point)` for k < max, shortened first: from each anchor the
  // farthest of the next 32 route points that a free segment within the
  // limits reaches, keeping the turn at the anchor and the turn into the
  // route after it within the limit, so the result is still feasible.
  // Returns the number of turning points (more than max: only max emitted).
  template <class Emit>
  int route(int max, Emit&& emit) const {
    int count = 0;  // lattice points, start and goal included
    for (std::uint32_t n = found_; n != kNoNode; n = store_->nodes[n].parent) ++count;
    int turns = 0;
    int anchor = 0;
    Vec3 heading = Vec3::Zero();
    PointWindow window(*this, count);
    while (anchor < count - 1) {
      window.cover(anchor);
      const Cell a = window.at(anchor);
      int best = anchor + 1;
      const int far = anchor + kShortcutWindow < count - 1 ? anchor + kShortcutWindow : count - 1;
      for (int j = far; j > anchor + 1; --j) {
        const Cell b = window.at(j);
        const Vec3 d = cell_centre(b) - cell_centre(a);
        if (limits_.segment_excess(Vec3::Zero(), d) != 0.0F) continue;
        if (limits_.turn_excess(heading, d) != 0.0F) continue;
        if (j < count - 1) {
          const Vec3 out = cell_centre(window.at(j + 1)) - cell_centre(b);
          if (limits_.turn_excess(d, out) != 0.0F) continue;
        }
        if (!segment_free(*grid_, lattice_point(a), lattice_point(b))) continue;
        best = j;
        break;
      }
      heading = cell_centre(window.at(best)) - cell_centre(a);
      anchor = best;
      if (anchor < count - 1) {
        if (turns < max) emit(turns, cell_centre(window.at(anchor)));
        ++turns;
      }
    }
    return turns;
  }

 private:
  static constexpr int kShortcutWindow = 32;

  // The route's points, read through the parent links (goal to start) a
  // window at a time: cover(i) holds points i .. i + kShortcutWindow + 1, as
  // cell numbers (4 bytes each: 384 bytes of stack).
  class PointWindow {
   public:
    PointWindow(const FlyableSearch& s, int count) : s_(s), count_(count) {}
    void cover(int i) {
      if (i >= first_ && i + kShortcutWindow + 1 < first_ + kSize) return;
      first_ = i;
      std::uint32_t n = s_.found_;
      for (int k = count_ - 1; k >= i; --k) {
        if (k < i + kSize) cells_[k - i] = s_.store_->nodes[n].cell;
        n = s_.store_->nodes[n].parent;
      }
    }
    Cell at(int i) const { return s_.cell_of(cells_[i - first_]); }

   private:
    static constexpr int kSize = 3 * kShortcutWindow;
    const FlyableSearch& s_;
    int count_;
    int first_ = -kSize - 1;
    std::uint32_t cells_[kSize]{};
  };

  static constexpr std::uint32_t kNoStop = 0x0FFFFFFFU;
  static constexpr std::uint16_t kUnreached = 0xFFFFU;  // wide costs
  static constexpr std::uint16_t kSaturated = 0xFFFEU;  // wide: 4095.9 cells or more
  static constexpr std::uint32_t kCoarseMax = 254U;  // a settled cost's largest unit count
  static constexpr std::uint32_t kMaxPlanes = 8U;

  // A move's cost in 1/16 cells, rounded down (so sums stay lower bounds).
  static std::uint16_t sixteenths(float length) { return static_cast<std::uint16_t>(length * 16.0F); }
  // The turn-free cost, capped where the pass stopped early (every cell
  // cheaper than the cap is settled, every other costs at least the cap).
  // In the direct search: the straight line to the goal, lengthened where
  // the climb (descent) limit asks for more horizontal run than the line
  // has (every move rises at most tan(limit) times its run).
  float heuristic(std::uint32_t cell) const {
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
    if (!compact_) {
      v = store_->to_goal[cell];
    } else if (is_settled(cell)) {
      v = static_cast<std::uint32_t>(store_->to_goal8[cell]) << shift_;
    }
    return kWeight * static_cast<float>(v < cap16_ ? v : cap16_) * (1.0F / 16.0F);
  }
  // Settled by the pass (after a complete pass: reaches the goal).
  bool is_settled(std::uint32_t cell) const {
    if (!compact_) return store_->to_goal[cell] != kUnreached && !is_open_wide(cell);
    return ((store_->settled[cell / 32U] >> (cell % 32U)) & 1U) != 0U;
  }
  bool is_open_wide(std::uint32_t cell) const {
    const std::uint32_t b = store_->to_goal[cell] / 16U;
    return b >= bucket_ && ((plane(b)[cell / 32U] >> (cell % 32U)) & 1U) != 0U;
  }
  // A compact open cell's cost: its byte is the cost mod 256, and every
  // open cost lies in [16 bucket_, 16 bucket_ + 16 + longest16_), less than
  // 256 wide.
  std::uint32_t open_cost(std::uint32_t cell) const {
    const std::uint32_t base = 16U * bucket_;
    return base + ((static_cast<std::uint32_t>(store_->to_goal8[cell]) - base) & 0xFFU);
  }

  // Bucket b of the turn-free pass holds the open cells whose cost is
  // b cells (rounded down), in plane b mod planes_.
  std::uint32_t plane_of(std::uint32_t b) const { return compact_ ? b % planes_ : b & 7U; }
  std::uint32_t* plane(std::uint32_t b) const {
    return store_->buckets + static_cast<std::size_t>(plane_of(b)) * bucket_words_;
  }
  void bucket_add(std::uint32_t cell, std::uint32_t b) {
    plane(b)[cell / 32U] |= 1U << (cell % 32U);
    ++bucket_count_[plane_of(b)];
    ++pending_;
  }
  void bucket_remove(std::uint32_t cell, std::uint32_t b) {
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
  void relax_one() {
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
    // cells), enough for the search's frontier; the rest of a large map is
    // left (its cells get the cap as their heuristic).
    if (ci == start_cell_) {
      const std::uint32_t stop = 2U * bucket_ + 8U;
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
  void relax_wide(std::uint32_t ci) {
    std::uint16_t* const to_goal = store_->to_goal;
    const Cell c = cell_of(ci);
    const std::int64_t c_bit = plane_bit(c);
    const std::uint32_t here = to_goal[ci];
    for (int j = 0; j < lattice_.size(); ++j) {
      const FlyablePrimitive& p = lattice_[j];
      const Cell prior{c.x - p.d[0], c.y - p.d[1], c.z - p.d[2]};
      if (!inside(prior)) continue;
      const std::uint32_t bi = static_cast<std::uint32_t>(static_cast<std::int64_t>(ci) - p.cell_step);
      const std::uint32_t sum = here + p.cost16;
      const std::uint16_t cost = static_cast<std::uint16_t>(sum < kSaturated ? sum : kSaturated);
      const std::uint16_t old = to_goal[bi];
      if (!(cost < old)) continue;
      if (!free_move(c_bit - p.bit_step, prior, c, j)) continue;
      if (old != kUnreached) bucket_remove(bi, old / 16U);
      to_goal[bi] = cost;
      bucket_add(bi, cost / 16U);
    }
  }
  // Compact costs, one byte a cell: an open cell's byte is its cost mod 256
  // (open_cost()), a settled one's (settled plane) its cost in units of
  // 2^shift_ / 16 cells rounded down, at most kCoarseMax: the heuristic
  // loses some resolution, never its lower bound.
  void relax_compact(std::uint32_t ci) {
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
    const int reach = lattice_.half();
    const bool interior = c.x >= reach && c.y >= reach && c.z >= reach && c.x < ext.x - reach &&
                          c.y < ext.y - reach && c.z < ext.z - reach;
    const int moves = lattice_.size();
    for (int j = 0; j < moves; ++j) {
      const FlyablePrimitive& p = lattice_[j];
      const Cell prior{c.x - p.d[0], c.y - p.d[1], c.z - p.d[2]};
      if (!interior && !(prior.x >= 0 && prior.y >= 0 && prior.z >= 0 && prior.x < ext.x && prior.y < ext.y &&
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
  void settled_set(std::uint32_t cell) { store_->settled[cell / 32U] |= 1U << (cell % 32U); }
  bool inside(const Cell& c) const {
    return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < extent_.x && c.y < extent_.y && c.z < extent_.z;
  }

  static LatticePoint lattice_point(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }
  // The move from a to b along primitive j: its swept cells read from the
  // grid's bit plane, or (a grid without one, a move the pool had no room
  // for) the exact walk, which gives the same answer.
  // `a_bit`: plane_bit(a).
  bool free_move(std::int64_t a_bit, const Cell& a, const Cell& b, int j) const {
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
  static std::int64_t plane_bit(const Cell& c) {
    if constexpr (detail::HasPlane<Grid>::value) {
      return static_cast<std::int64_t>(Grid::Plane::bit_index(c.x, c.y, c.z));
    } else {
      static_cast<void>(c);
      return 0;
    }
  }

  // A grid of one occupied cell: the probe that finds the cells a move touches.
  struct OneCell {
    Cell size;
    Cell occupied;
    Cell extent() const { return size; }
    bool blocked(int x, int y, int z) const { return x == occupied.x && y == occupied.y && z == occupied.z; }
  };

  // For every primitive, the cells its segment touches by the exact rule (a
  // walk with one occupied cell per candidate of its box), as bit offsets of
  // the grid's plane: (2 |dx| + 3)(2 |dy| + 3)(2 |dz| + 3) walks each, once
  // per search. Offsets past the pool's room leave that move to the walk.
  void sweep_moves() {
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
  template <class Plane>
  static std::int32_t bit_offset(int dx, int dy, int dz) {
    return dx + dy * static_cast<std::int32_t>(Plane::kRowBits) + dz * static_cast<std::int32_t>(Plane::kPlaneBits);
  }
  static int lower(int d) { return (d < 0 ? d : 0) - 1; }
  static int upper(int d) { return (d > 0 ? d : 0) + 1; }

  std::uint32_t index_of(const Cell& c) const {
    return static_cast<std::uint32_t>(c.x) +
           static_cast<std::uint32_t>(extent_.x) *
               (static_cast<std::uint32_t>(c.y) + static_cast<std::uint32_t>(extent_.y) * static_cast<std::uint32_t>(c.z));
  }
  Cell cell_of(std::uint32_t i) const {
    const std::uint32_t ex = static_cast<std::uint32_t>(extent_.x);
    const std::uint32_t ey = static_cast<std::uint32_t>(extent_.y);
    return Cell{static_cast<std::int32_t>(i % ex), static_cast<std::int32_t>((i / ex) % ey),
                static_cast<std::int32_t>(i / (ex * ey))};
  }

  // --- the state table: open addressing on (cell, heading) -----------------
  // The table holds table_mask_ + 1 slots of the store's, doubled (and
  // every state re-entered) when 5/8 full: each state is entered at most
  // log2(capacity / 4096) + 1 times, each doubling clears its new table.
  std::uint32_t slot_of(std::uint32_t cell, std::uint16_t heading) const {
    std::uint32_t h = cell * 0x9E3779B1U ^ (static_cast<std::uint32_t>(heading) * 0x85EBCA77U);
    h ^= h >> 15;
    return h & table_mask_;
  }
  std::uint32_t find(std::uint32_t cell, std::uint16_t heading) const {
    for (std::uint32_t s = slot_of(cell, heading);; s = (s + 1U) & table_mask_) {
      const std::uint32_t v = store_->slots[s];
      if (v == 0U) return kNoNode;
      const FlyableNode& n = store_->nodes[v - 1U];
      if (n.cell == cell && n.heading == heading) return v - 1U;
    }
  }
  void enter(std::uint32_t number) {
    const FlyableNode& n = store_->nodes[number];
    std::uint32_t s = slot_of(n.cell, n.heading);
    while (store_->slots[s] != 0U) s = (s + 1U) & table_mask_;
    store_->slots[s] = number + 1U;
  }
  void reset_table(std::uint32_t slots) {
    table_mask_ = slots - 1U;
    for (std::uint32_t i = 0; i < slots; ++i) store_->slots[i] = 0U;
    for (std::uint32_t i = 0; i < store_->used; ++i) enter(i);
  }
  std::uint32_t add(std::uint32_t cell, std::uint16_t heading, std::uint32_t parent, float g) {
    if (8ULL * (store_->used + 1U) > 5ULL * (table_mask_ + 1U) && table_mask_ < store_->slot_mask)
      reset_table(2U * (table_mask_ + 1U));
    const std::uint32_t number = store_->used++;
    FlyableNode& n = store_->nodes[number];
    n.cell = cell;
    n.heading = heading;
    n.parent = parent;
    n.g = g;
    n.h = heuristic(cell);
    n.heap = kNoNode;
    n.unused = 0U;
    enter(number);
    return number;
  }

  // --- the open list: a binary heap of node numbers -------------------------
  bool heap_less(std::uint32_t a, std::uint32_t b) const {
    const FlyableNode& x = store_->nodes[a];
    const FlyableNode& y = store_->nodes[b];
    const float fx = x.g + x.h;
    const float fy = y.g + y.h;
    if (fx != fy) return fx < fy;
    if (x.g != y.g) return x.g > y.g;
    return a < b;
  }
  void place(std::uint32_t pos, std::uint32_t n) {
    store_->heap[pos] = n;
    store_->nodes[n].heap = pos;
  }
  void push(std::uint32_t n) {
    place(heap_size_, n);
    sift_up(heap_size_++);
  }
  void sift_up(std::uint32_t pos) {
    const std::uint32_t n = store_->heap[pos];
    while (pos > 0U) {
      const std::uint32_t up = (pos - 1U) / 2U;
      if (!heap_less(n, store_->heap[up])) break;
      place(pos, store_->heap[up]);
      pos = up;
    }
    place(pos, n);
  }
  std::uint32_t pop() {
    const std::uint32_t top = store_->heap[0];
    store_->nodes[top].heap = kNoNode;
    if (--heap_size_ == 0U) return top;
    const std::uint32_t n = store_->heap[heap_size_];
    std::uint32_t pos = 0;
    for (;;) {
      const std::uint32_t l = 2U * pos + 1U;
      if (l >= heap_size_) break;
      const std::uint32_t r = l + 1U;
      const std::uint32_t c = (r < heap_size_ && heap_less(store_->heap[r], store_->heap[l])) ? r : l;
      if (!heap_less(store_->heap[c], n)) break;
      place(pos, store_->heap[c]);
      pos = c;
    }
    place(pos, n);
    return top;
  }

  const Grid* grid_ = nullptr;
  FlyableStore* store_ = nullptr;
  FlightLimits limits_{};
  FlyableLattice lattice_{};
  Cell start_{0, 0, 0};
  Cell goal_{0, 0, 0};
  Cell extent_{0, 0, 0};
  std::uint32_t start_cell_ = 0;  // index_of(start_), index_of(goal_)
  std::uint32_t goal_cell_ = 0;
  static constexpr std::uint32_t kFirstTable = 4096U;
  std::uint32_t table_mask_ = 0;  // the state table's slots in use, minus 1
  std::uint32_t heap_size_ = 0;
  std::uint32_t relaxed_ = 0;
  std::uint32_t bucket_ = 0;     // the turn-free pass's lowest open bucket
  std::uint32_t scan_word_ = 0;  // where its scan of that bucket's plane stands
  std::uint32_t stop_bucket_ = 0;  // the pass ends after this bucket (set when the start is settled)
  std::uint32_t cap16_ = 0;        // the heuristic's cap, in 1/16 cells
  bool pass_complete_ = false;     // the pass reached every cell that reaches the goal
  bool direct_ = false;            // the direct search (no pass) is on
  std::uint32_t direct_budget_ = 0;  // its expansions
  bool compact_ = false;           // the store's costs are compact (FlyableCosts)
  std::uint32_t cells_ = 0;        // of the extent
  float climb_run2_ = 0.0F;        // (run / rise)^2 of the steepest climb allowed, 0: none
  float descent_run2_ = 0.0F;
  std::uint32_t bucket_words_ = 0;
  std::uint32_t planes_ = 0;        // bucket planes this lattice needs
  std::uint32_t shift_ = 0;         // a settled cost's unit: 2^shift_ / 16 cells
  std::uint32_t longest16_ = 0;     // the longest move, in 1/16 cells
  std::uint32_t bucket_count_[kMaxPlanes] = {};
  std::uint32_t pending_ = 0;  // open cells in all buckets
  std::uint32_t expanded_ = 0;
  std::uint32_t found_ = 0;  // meaningful once found(); zero bits, so a static planner stays in .bss
  State state_ = State::kIdle;
};

}  // namespace mpso
