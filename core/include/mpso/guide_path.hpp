// A guide route for the swarm when it cannot find a collision-free path by
// itself (walls with small windows, dense cities): a breadth-first wave from
// the goal over free cells, kept in 2 bits per cell (distance mod 3, Lee's
// trick, so the route can be traced back without storing distances), then
// traced from the start and pulled straight by line-of-sight checks.
//
// Memory: the caller's GuideScratch, three bit grids of the world's capacity.
// Work: each reached cell is expanded once (six neighbour tests), plus one
// byte-wise scan per wave layer of the z-slab the wave covers (layers <=
// route length in face steps); one layer per call so a planner can spread
// it over ticks.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid>
struct GuideScratch {
  Grid low;       // label bit 0
  Grid high;      // label bit 1; label 0 = not reached, 1..3 = (distance mod 3) + 1
  Grid frontier;  // cells labelled by the last layer: only they can grow the wave
};

template <class Grid>
class GuideWave {
 public:
  // Starts the wave at `goal`. The scratch is cleared to the grid's extent.
  void begin(const Grid& grid, const Cell& goal, GuideScratch<Grid>& scratch) {
    grid_ = &grid;
    s_ = &scratch;
    const Cell e = grid.extent();
    s_->low.reset(e.x, e.y, e.z);
    s_->high.reset(e.x, e.y, e.z);
    s_->frontier.reset(e.x, e.y, e.z);
    set_label(goal, 1);
    s_->frontier.set(goal);
    lo_ = goal;
    hi_ = goal;
    layer_ = 0;
    done_ = false;
    reached_start_ = false;
  }

  // Grows the wave by one layer. Returns true while more layers are needed;
  // false once `start` is reached or the wave stopped growing (unreachable).
  bool grow(const Cell& start) {
    if (done_) return false;
    const int from = static_cast<int>(layer_ % 3U) + 1;
    const int to = static_cast<int>((layer_ + 1U) % 3U) + 1;
    // The last layer lies inside the bounding box of the labelled cells.
    const Cell lo = lo_, hi = hi_;
    // Each cell of the last layer labels its free, unlabelled face neighbours.
    // Cells labelled now carry `to`, never `from`, so they do not spread twice.
    // The last layer (label `from` and still on the frontier) is found eight
    // cells at a time from the bits, within the z-slab of the bounding box.
    const std::uint8_t* low = s_->low.raw_bits();
    const std::uint8_t* high = s_->high.raw_bits();
    const std::uint8_t* front = s_->frontier.raw_bits();
    const std::size_t first = Grid::linear_index(0, 0, lo.z) / 8U;
    const std::size_t last = (Grid::linear_index(Grid::kCapacityX - 1, Grid::kCapacityY - 1, hi.z)) / 8U;
    constexpr auto kRow = static_cast<std::size_t>(Grid::kCapacityX);
    constexpr auto kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
    bool grew = false;
    for (std::size_t byte = first; byte <= last; ++byte) {
      const auto l = static_cast<unsigned>((from & 1) != 0 ? low[byte] : static_cast<std::uint8_t>(~low[byte]));
      const auto h = static_cast<unsigned>((from & 2) != 0 ? high[byte] : static_cast<std::uint8_t>(~high[byte]));
      const unsigned match = l & h & static_cast<unsigned>(front[byte]);
      if (match == 0U) continue;
      for (unsigned bit = 0; bit < 8U; ++bit) {
        if ((match & (1U << bit)) == 0U) continue;
        const std::size_t i = byte * 8U + bit;
        const auto x = static_cast<int>(i % kRow);
        const auto y = static_cast<int>((i / kRow) % static_cast<std::size_t>(Grid::kCapacityY));
        const auto z = static_cast<int>(i / kPlane);
        s_->frontier.set(x, y, z, false);
        const Cell n[6] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
        for (const Cell& q : n) {
          if (grid_->blocked(q) || label(q.x, q.y, q.z) != 0) continue;
          set_label(q, to);
          s_->frontier.set(q);
          widen(q);
          grew = true;
        }
      }
    }
    ++layer_;
    reached_start_ = label(start.x, start.y, start.z) != 0;
    done_ = reached_start_ || !grew;
    return !done_;
  }

  bool reached_start() const { return reached_start_; }

  // Traces the route from start to goal and keeps only its turning points:
  // from each anchor, the farthest route cell still in line of sight.
  // Writes at most `capacity` interior points (start and goal excluded) and
  // returns their count, or -1 when the wave did not reach the start. A route
  // with more turns than `capacity` keeps every k-th turn (k as small as
  // fits): no longer collision-free, but in the right corridor for the swarm.
  int turning_points(const Cell& start, const Cell& goal, Vec3* out, int capacity) const {
    if (!reached_start_ || capacity < 1) return -1;
    const int turns = trace(start, goal, nullptr, 1, 0);
    if (turns < 0) return -1;
    const int stride = turns <= capacity ? 1 : (turns + capacity - 1) / capacity;
    return trace(start, goal, out, stride, capacity);
  }

 private:
  // One walk down the wave; stores every `stride`-th turn into out (when not
  // null, at most `capacity`), returns the number of turns stored or seen.
  int trace(const Cell& start, const Cell& goal, Vec3* out, int stride, int capacity) const {
    Cell anchor = start, here = start, visible = start;
    int seen = 0, stored = 0;
    // A traced step always lowers the distance by one: layer_ steps at most.
    for (std::uint32_t steps = 0; steps <= layer_ && here != goal; ++steps) {
      const Cell next = downhill(here, goal);
      if (segment_free(*grid_, centre(anchor), centre(next))) {
        visible = next;
      } else {
        ++seen;
        if (out != nullptr && seen % stride == 0 && stored < capacity) out[stored++] = cell_centre(visible);
        anchor = visible;
        visible = next;
      }
      here = next;
    }
    if (here != goal) return -1;
    return out != nullptr ? stored : seen;
  }

  int label(int x, int y, int z) const {
    if (!s_->low.contains(x, y, z)) return 0;
    return (s_->low.blocked(x, y, z) ? 1 : 0) | (s_->high.blocked(x, y, z) ? 2 : 0);
  }
  void widen(const Cell& c) {
    if (c.x < lo_.x) lo_.x = c.x;
    if (c.y < lo_.y) lo_.y = c.y;
    if (c.z < lo_.z) lo_.z = c.z;
    if (c.x > hi_.x) hi_.x = c.x;
    if (c.y > hi_.y) hi_.y = c.y;
    if (c.z > hi_.z) hi_.z = c.z;
  }
  void set_label(const Cell& c, int v) {
    s_->low.set(c, (v & 1) != 0);
    s_->high.set(c, (v & 2) != 0);
  }
  // A face neighbour one layer closer to the goal (labels differ by one mod 3).
  // Of the many shortest face-step routes, prefer the step along the axis
  // with the most way still to go, so the route stays near the straight
  // line to the goal, as the Euclidean shortest path tends to.
  Cell downhill(const Cell& c, const Cell& goal) const {
    const int l = label(c.x, c.y, c.z);
    const int want = l == 1 ? 3 : l - 1;
    const int remaining[3] = {goal.x - c.x, goal.y - c.y, goal.z - c.z};
    Cell best = c;
    int best_score = INT32_MIN;
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign = -1; sign <= 1; sign += 2) {
        Cell q = c;
        (axis == 0 ? q.x : axis == 1 ? q.y : q.z) += sign;
        if (label(q.x, q.y, q.z) != want) continue;
        const int score = sign * remaining[axis];
        if (score > best_score) {
          best_score = score;
          best = q;
        }
      }
    }
    return best;  // c itself only off the wave; the caller's step bound ends the loop
  }
  static LatticePoint centre(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }

  const Grid* grid_ = nullptr;
  GuideScratch<Grid>* s_ = nullptr;
  Cell lo_{0, 0, 0};  // bounding box of the labelled cells
  Cell hi_{0, 0, 0};
  std::uint32_t layer_ = 0;
  bool done_ = true;
  bool reached_start_ = false;
};

}  // namespace mpso
