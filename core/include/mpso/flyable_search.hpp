// A route that knows the flight limits (issue 17): a search over
// (cell, heading) states of a lattice of motion primitives, as lattice
// planners (Pivtoraiko and Kelly) and hybrid A* do, so that a climb between
// two walls can zig-zag where a grid route would go straight up.
//
// The lattice (flyable_lattice.hpp): moves between cell centres along the
// primitive vectors of a block [-K, K]^3 within the climb and descent
// limits, states (cell, heading) joined within the turn limit.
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
// line has), at most kDirectExpansions (512; 1,024 before the pass was
// directed) expansions or until the store is full; in open worlds
// (floating slabs, most short routes) it finds the route for a fraction of
// a pass's cost. Then, if it did not end, the search starts over on the
// exact cost to the goal without the turn limit, from a turn-free pass over
// cells (Dial's algorithm with buckets of one cell, costs in 1/16 cells
// rounded down, so it never overestimates; with wide costs directed towards
// the start, as A*); a cell from which even that pass cannot reach the goal
// is never entered, and a start it cannot reach ends the search at once,
// proven (the vertical shaft: no state is expanded after the direct
// search's budget). Exhaustion in either phase is a proof.
//
// Memory: the caller's FlyableStore (flyable_store.hpp), any capacity.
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
// longest cost); the directed pass (wide costs, flyable_pass.hpp) may take
// a cell again within its bucket, at most 16 times (each time at least
// 1/16 cell cheaper), so 16 C cell steps at most; it stops 2 cells past
// the start's bucket, which on 64^3 cities leaves most of the map. route()
// then costs at most L * 32 segment walks of at most the route's length
// each (L the lattice route's moves).
//
// The parts: this file holds the class, its direct search and its A*
// expansion (begin(), step()) and the route; the members defined out of
// the class are in the files it includes at its end: the turn-free pass
// and the heuristic (flyable_pass.hpp), the moves' swept cells
// (flyable_moves.hpp), the state table and the open heap
// (flyable_states.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flight_limits.hpp"
#include "mpso/flyable_lattice.hpp"
#include "mpso/flyable_store.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid>
class FlyableSearch {
 public:
  static constexpr std::uint32_t kNoNode = 0xFFFFFFFFU;
  static constexpr std::uint16_t kNoHeading = 0xFFFFU;
  static constexpr float kWeight = 1.1F;       // on the distance to the goal: see the file comment
  static constexpr std::uint32_t kDirectExpansions = 512U;  // before the turn-free pass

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
  void begin_pass();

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
  float heuristic(std::uint32_t cell) const;
  bool is_settled(std::uint32_t cell) const;
  bool is_open_wide(std::uint32_t cell) const;
  bool is_open_in(std::uint32_t cell, std::uint32_t b) const;
  std::uint32_t to_start16(const Cell& c) const;
  std::uint32_t bound16(const Cell& c) const;
  static constexpr std::uint32_t kDirectedLongest16 = 61U;  // 3.8 cells: the 5x5x5 block's (2, 2, 2) is 55
  std::uint32_t open_cost(std::uint32_t cell) const;

  std::uint32_t plane_of(std::uint32_t b) const;
  std::uint32_t* plane(std::uint32_t b) const;
  void bucket_add(std::uint32_t cell, std::uint32_t b);
  void bucket_remove(std::uint32_t cell, std::uint32_t b);

  void relax_one();
  void relax_wide(std::uint32_t ci);
  void relax_compact(std::uint32_t ci);
  void settled_set(std::uint32_t cell);
  bool inside(const Cell& c) const {
    return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < extent_.x && c.y < extent_.y && c.z < extent_.z;
  }
  // Every cell one move away from c is inside (the pass then skips inside()).
  bool interior(const Cell& c) const {
    const int r = lattice_.half();
    return c.x >= r && c.y >= r && c.z >= r && c.x < extent_.x - r && c.y < extent_.y - r && c.z < extent_.z - r;
  }

  static LatticePoint lattice_point(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }
  bool free_move(std::int64_t a_bit, const Cell& a, const Cell& b, int j) const;
  static std::int64_t plane_bit(const Cell& c);

  // A grid of one occupied cell: the probe that finds the cells a move touches.
  struct OneCell {
    Cell size;
    Cell occupied;
    Cell extent() const { return size; }
    bool blocked(int x, int y, int z) const { return x == occupied.x && y == occupied.y && z == occupied.z; }
  };

  void sweep_moves();
  template <class Plane> static std::int32_t bit_offset(int dx, int dy, int dz);
  static int lower(int d);
  static int upper(int d);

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
  std::uint32_t slot_of(std::uint32_t cell, std::uint16_t heading) const;
  std::uint32_t find(std::uint32_t cell, std::uint16_t heading) const;
  void enter(std::uint32_t number);
  void reset_table(std::uint32_t slots);
  std::uint32_t add(std::uint32_t cell, std::uint16_t heading, std::uint32_t parent, float g);

  // --- the open list: a binary heap of node numbers -------------------------
  bool heap_less(std::uint32_t a, std::uint32_t b) const;
  void place(std::uint32_t pos, std::uint32_t n);
  void push(std::uint32_t n);
  void sift_up(std::uint32_t pos);
  std::uint32_t pop();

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
  bool directed_ = false;          // the pass's buckets add the bound from the start (flyable_pass.hpp)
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

// The members defined out of the class, one part of the search each.
#include "mpso/flyable_pass.hpp"
#include "mpso/flyable_moves.hpp"
#include "mpso/flyable_states.hpp"
