// A guide route for the swarm when it cannot find a collision-free path by
// itself (walls with small windows, dense cities): a breadth-first wave from
// the goal over free cells, kept in 2 bits per cell (distance mod 3, Lee's
// trick, so the route can be traced back without storing distances), then
// traced from the start and pulled straight by line-of-sight checks.
//
// Memory: the caller's GuideScratch, two bit grids of the world's capacity.
// Work: one sweep over the extent per wave layer (layers <= route length in
// face steps), done one layer per call so a planner can spread it over ticks.
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid>
struct GuideScratch {
  Grid low;   // label bit 0
  Grid high;  // label bit 1; label 0 = not reached, 1..3 = (distance mod 3) + 1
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
    set_label(goal, 1);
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
    const Cell e = grid_->extent();
    bool grew = false;
    for (int z = 0; z < e.z; ++z)
      for (int y = 0; y < e.y; ++y)
        for (int x = 0; x < e.x; ++x) {
          if (label(x, y, z) != 0 || grid_->blocked(x, y, z)) continue;
          if (label(x - 1, y, z) == from || label(x + 1, y, z) == from || label(x, y - 1, z) == from ||
              label(x, y + 1, z) == from || label(x, y, z - 1) == from || label(x, y, z + 1) == from) {
            set_label(Cell{x, y, z}, to);
            grew = true;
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
  // Writes up to `capacity` interior points (start and goal excluded) and
  // returns their count, or -1 when the wave did not reach the start or the
  // route needs more turning points than `capacity`.
  int turning_points(const Cell& start, const Cell& goal, Vec3* out, int capacity) const {
    if (!reached_start_) return -1;
    Cell anchor = start, here = start, visible = start;
    int count = 0;
    // A traced step always lowers the distance by one: layer_ steps at most.
    for (std::uint32_t steps = 0; steps <= layer_ && here != goal; ++steps) {
      const Cell next = downhill(here);
      if (segment_free(*grid_, centre(anchor), centre(next))) {
        visible = next;
      } else {
        if (count == capacity) return -1;
        out[count++] = cell_centre(visible);
        anchor = visible;
        visible = next;
      }
      here = next;
    }
    return here == goal ? count : -1;
  }

 private:
  int label(int x, int y, int z) const {
    if (!s_->low.contains(x, y, z)) return 0;
    return (s_->low.blocked(x, y, z) ? 1 : 0) | (s_->high.blocked(x, y, z) ? 2 : 0);
  }
  void set_label(const Cell& c, int v) {
    s_->low.set(c, (v & 1) != 0);
    s_->high.set(c, (v & 2) != 0);
  }
  // A face neighbour one layer closer to the goal (labels differ by one mod 3).
  Cell downhill(const Cell& c) const {
    const int l = label(c.x, c.y, c.z);
    const int want = l == 1 ? 3 : l - 1;
    const Cell n[6] = {{c.x - 1, c.y, c.z}, {c.x + 1, c.y, c.z}, {c.x, c.y - 1, c.z},
                       {c.x, c.y + 1, c.z}, {c.x, c.y, c.z - 1}, {c.x, c.y, c.z + 1}};
    for (const Cell& q : n)
      if (label(q.x, q.y, q.z) == want) return q;
    return c;  // unreachable for a traced cell; the caller's step bound ends the loop
  }
  static LatticePoint centre(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }

  const Grid* grid_ = nullptr;
  GuideScratch<Grid>* s_ = nullptr;
  std::uint32_t layer_ = 0;
  bool done_ = true;
  bool reached_start_ = false;
};

}  // namespace mpso
