// A guide route for the swarm (walls with small windows, dense cities): a
// breadth-first wave from the goal over free cells, kept in 2 bits per cell
// (distance mod 3 + 1, Lee's trick, so the route can be traced back without
// stored distances), then traced from the start and pulled straight by
// line-of-sight checks.
//
// Two kinds of wave: face moves only (6 neighbours, city-block distance) or
// every move of the 3x3x3 neighbourhood whose bounding box is free (26
// neighbours, the Moving AI no-corner-cutting rule, chessboard distance).
// Neither metric is Euclidean: the first overrates diagonal travel, the
// second underrates it, so around a building they often pick different
// sides; the planner traces both and lets the swarm keep the shorter.
//
// Bit-parallel: a layer is computed a row word at a time (32 cells along x)
// from the label and occupancy words of the 3x3 neighbouring rows, with
// shifts for the x moves; see grow(). The labels also mark "reached", and the
// cells carrying the current layer's label are the only ones that can reach
// an unlabelled cell (older cells with the same label, three layers back,
// have no unlabelled neighbours left), so no frontier plane is needed.
//
// Memory: the caller's GuideScratch, two bit planes of the grid's capacity.
// Work: begin() clears both planes; each grow() (one layer, one unit of
// work) visits every row word of the labelled cells' bounding box grown by
// one cell: about 30 word operations per row word for a face wave, 120 for a
// 26-move wave. A wave needs as many layers as the start's distance.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/bit_plane.hpp"
#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/neighbours.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// Label bit planes in the grid's layout: label = low + 2 high; 0 = not
// reached, 1..3 = (distance mod 3) + 1.
template <class Grid>
struct GuideScratch {
  typename Grid::Plane low{};
  typename Grid::Plane high{};
};

enum class GuideMoves : std::uint8_t { kFaces, kAll };

template <class Grid>
class GuideWave {
  using Plane = typename Grid::Plane;
  using Word = typename Plane::Word;
  static constexpr int kWords = Plane::kWordsPerRow;
  static constexpr int kTop = Plane::kWordBits - 1;

 public:
  // Starts the wave at `goal`. The scratch is cleared.
  void begin(const Grid& grid, const Cell& goal, GuideScratch<Grid>& scratch, GuideMoves moves = GuideMoves::kFaces) {
    grid_ = &grid;
    s_ = &scratch;
    moves_ = moves;
    extent_ = grid.extent();
    s_->low.clear();
    s_->high.clear();
    set_label(Plane::bit_index(goal.x, goal.y, goal.z), 1);
    lo_ = Cell{goal.x / Plane::kWordBits, goal.y, goal.z};  // x as a word index
    hi_ = lo_;
    layer_ = 0;
    done_ = false;
    reached_start_ = false;
  }

  // Grows the wave by one layer. Returns true while more layers are needed;
  // false once `start` is reached or the wave stopped growing (unreachable).
  bool grow(const Cell& start) {
    if (done_) return false;
    const unsigned from = layer_ % 3U + 1U;
    const unsigned to = (layer_ + 1U) % 3U + 1U;
    const int last_word = (extent_.x - 1) / Plane::kWordBits;
    const Cell lo{lo_.x > 0 ? lo_.x - 1 : 0, lo_.y > 0 ? lo_.y - 1 : 0, lo_.z > 0 ? lo_.z - 1 : 0};
    const Cell hi{hi_.x < last_word ? hi_.x + 1 : last_word, hi_.y + 1 < extent_.y ? hi_.y + 1 : hi_.y,
                  hi_.z + 1 < extent_.z ? hi_.z + 1 : hi_.z};
    bool grew = false;
    // Labels written in this pass carry `to`, never `from`, so a row updated
    // before its neighbours does not change what they read as the last layer.
    for (int z = lo.z; z <= hi.z; ++z) {
      for (int y = lo.y; y <= hi.y; ++y) {
        for (int w = lo.x; w <= hi.x; ++w) {
          const Word fresh = (moves_ == GuideMoves::kFaces ? face_layer(w, y, z, from) : box_layer(w, y, z, from)) &
                             ~reached(w, y, z);
          if (fresh == 0U) continue;
          const std::size_t i = Plane::row_word(y, z) + static_cast<std::size_t>(w);
          if ((to & 1U) != 0U) s_->low.word(i) |= fresh;
          if ((to & 2U) != 0U) s_->high.word(i) |= fresh;
          note(Cell{w, y, z});
          grew = true;
        }
      }
    }
    ++layer_;
    reached_start_ = label(Plane::bit_index(start.x, start.y, start.z)) != 0;
    done_ = reached_start_ || !grew;
    return !done_;
  }

  bool reached_start() const { return reached_start_; }
  // Layers grown so far: once the start is reached, its distance from the
  // goal in moves of the wave's kind.
  std::uint32_t layers() const { return layer_; }

  // Number of turning points of the traced route (start and goal excluded),
  // or -1 when the wave did not reach the start.
  int turn_count(const Cell& start, const Cell& goal) const {
    return reached_start_ ? trace(start, goal, nullptr, 0, 0) : -1;
  }

  // Traces the route from start to goal and keeps only its turning points:
  // from each anchor, the farthest route cell still in line of sight.
  // Writes at most `capacity` interior points (start and goal excluded) and
  // returns their count, or -1 when the wave did not reach the start. All of
  // them (turn_count()) give a collision-free path. A route with more turns
  // than `capacity` keeps `capacity` of them, evenly spread: no longer
  // collision-free where a turn was dropped, but in the right corridor.
  // `total`, when given, receives turn_count().
  int turning_points(const Cell& start, const Cell& goal, Vec3* out, int capacity, int* total = nullptr) const {
    if (!reached_start_ || capacity < 1) return -1;
    const int turns = trace(start, goal, nullptr, 0, 0);
    if (total != nullptr) *total = turns;
    if (turns < 0) return -1;
    return trace(start, goal, out, turns, capacity);
  }

 private:
  // --- one row word of a layer ---------------------------------------------

  // Word w of row (y, z) of the cells labelled `l`; 0 outside the extent.
  Word labelled(int w, int y, int z, unsigned l) const {
    if (!in_rows(w, y, z)) return 0U;
    const std::size_t i = Plane::row_word(y, z) + static_cast<std::size_t>(w);
    const Word lo = s_->low.word(i), hi = s_->high.word(i);
    return ((l & 1U) != 0U ? lo : ~lo) & ((l & 2U) != 0U ? hi : ~hi) & Plane::row_mask(w, extent_.x);
  }
  Word reached(int w, int y, int z) const {
    const std::size_t i = Plane::row_word(y, z) + static_cast<std::size_t>(w);
    return s_->low.word(i) | s_->high.word(i);
  }
  // Free cells of the extent; 0 outside it.
  Word free_word(int w, int y, int z) const {
    if (!in_rows(w, y, z)) return 0U;
    return ~grid_->plane().word(Plane::row_word(y, z) + static_cast<std::size_t>(w)) & Plane::row_mask(w, extent_.x);
  }
  bool in_rows(int w, int y, int z) const {
    return w >= 0 && w < kWords && y >= 0 && y < extent_.y && z >= 0 && z < extent_.z;
  }
  // Bit x of the result is bit x - 1 (up) or x + 1 (down) of the row whose
  // words w - 1, w, w + 1 are v[0], v[1], v[2]: a move of +1 or -1 along x.
  static Word up(const Word v[3]) { return (v[1] << 1U) | (v[0] >> kTop); }
  static Word down(const Word v[3]) { return (v[1] >> 1U) | (v[2] << kTop); }

  // Face moves: free cells next to a labelled cell along x, y or z.
  Word face_layer(int w, int y, int z, unsigned from) const {
    const Word f[3] = {labelled(w - 1, y, z, from), labelled(w, y, z, from), labelled(w + 1, y, z, from)};
    const Word near = up(f) | down(f) | labelled(w, y - 1, z, from) | labelled(w, y + 1, z, from) |
                      labelled(w, y, z - 1, from) | labelled(w, y, z + 1, from);
    return near & free_word(w, y, z);
  }

  // All 26 moves with a free bounding box. For a move (dx, dy, dz) into row
  // t = (y, z) from row s = (y - dy, z - dz), the box's rows are R = {t,
  // (y - dy, z), (y, z - dz), s}; with A = the cells free in every row of R,
  // the move lands on bit x exactly when A holds x and x - dx and s is
  // labelled at x - dx. Over the three dx at once: A & spread_x(F_s & A).
  Word box_layer(int w, int y, int z, unsigned from) const {
    Word fr[3][3][3];  // [dz + 1][dy + 1][w offset + 1] for row (y + dy, z + dz)
    Word lab[3][3][3];
    for (int dz = 0; dz < 3; ++dz)
      for (int dy = 0; dy < 3; ++dy)
        for (int k = 0; k < 3; ++k) {
          fr[dz][dy][k] = free_word(w + k - 1, y + dy - 1, z + dz - 1);
          lab[dz][dy][k] = labelled(w + k - 1, y + dy - 1, z + dz - 1, from);
        }
    Word out = 0U;
    for (int sz = 0; sz < 3; ++sz) {    // source row offset -dz + 1
      for (int sy = 0; sy < 3; ++sy) {  // source row offset -dy + 1
        Word g[3];
        Word a_here = 0U;
        for (int k = 0; k < 3; ++k) {
          const Word a = fr[1][1][k] & fr[1][sy][k] & fr[sz][1][k] & fr[sz][sy][k];
          g[k] = lab[sz][sy][k] & a;
          if (k == 1) a_here = a;
        }
        out |= a_here & (g[1] | up(g) | down(g));
      }
    }
    return out;
  }

  void note(const Cell& c) {  // c.x is a word index
    if (c.x < lo_.x) lo_.x = c.x;
    if (c.x > hi_.x) hi_.x = c.x;
    if (c.y < lo_.y) lo_.y = c.y;
    if (c.y > hi_.y) hi_.y = c.y;
    if (c.z < lo_.z) lo_.z = c.z;
    if (c.z > hi_.z) hi_.z = c.z;
  }

  // --- the route ----------------------------------------------------------

  // One walk down the wave. With `out`, of the route's `turns` turns the k-th
  // (from 1) is stored when k * capacity / turns steps up: all of them when
  // they fit, else `capacity` spread evenly. Returns the number stored, or
  // without `out` the number of turns.
  int trace(const Cell& start, const Cell& goal, Vec3* out, int turns, int capacity) const {
    Cell anchor = start, here = start, visible = start;
    int seen = 0, stored = 0;
    // A traced step always lowers the distance by one: layer_ steps at most.
    for (std::uint32_t steps = 0; steps <= layer_ && here != goal; ++steps) {
      const Cell next = downhill(here, goal);
      if (segment_free(*grid_, centre(anchor), centre(next))) {
        visible = next;
      } else {
        ++seen;
        const bool keep = turns <= capacity || (static_cast<std::int64_t>(seen) * capacity) / turns >
                                                   (static_cast<std::int64_t>(seen - 1) * capacity) / turns;
        if (out != nullptr && keep && stored < capacity) out[stored++] = cell_centre(visible);
        anchor = visible;
        visible = next;
      }
      here = next;
    }
    if (here != goal) return -1;
    return out != nullptr ? stored : seen;
  }

  // Bit d set when neighbour d is inside the extent and free.
  std::uint32_t free_around(const Cell& c) const {
    std::uint32_t free = 0;
    for (int d = 0; d < kNeighbourCount; ++d) {
      const Offset o = neighbour_offset(d);
      if (d != kSelf && !grid_->blocked(c.x + o.dx, c.y + o.dy, c.z + o.dz)) free |= 1U << d;
    }
    return free;
  }

  bool allowed(int d, std::uint32_t free) const {
    const std::uint32_t box = kMoveBoxes.bits[d];
    return (moves_ == GuideMoves::kAll || neighbour_offset(d).axes == 1) && (free & box) == box;
  }

  // A neighbour one layer closer to the goal (labels differ by one mod 3).
  // Of the many shortest routes, prefer the step that points most nearly at
  // the goal, so the route stays near the straight line to it, as the
  // Euclidean shortest path tends to.
  Cell downhill(const Cell& c, const Cell& goal) const {
    const int l = label(Plane::bit_index(c.x, c.y, c.z));
    const int want = l == 1 ? 3 : l - 1;
    const float r[3] = {static_cast<float>(goal.x - c.x), static_cast<float>(goal.y - c.y),
                        static_cast<float>(goal.z - c.z)};
    const std::uint32_t free = free_around(c);
    Cell best = c;
    float best_score = 0.0F;
    bool found = false;
    for (const int d : kMoveOrder) {
      if (!allowed(d, free)) continue;
      const Offset o = neighbour_offset(d);
      const Cell n{c.x + o.dx, c.y + o.dy, c.z + o.dz};
      if (label(Plane::bit_index(n.x, n.y, n.z)) != want) continue;
      // Exact float constants: the score, and so the route, has the same bits on every target.
      const float inv_norm = o.axes == 1 ? 1.0F : o.axes == 2 ? 0.70710678F : 0.57735027F;
      float dot = static_cast<float>(o.dx) * r[0];
      dot = dot + static_cast<float>(o.dy) * r[1];
      dot = dot + static_cast<float>(o.dz) * r[2];
      const float score = dot * inv_norm;
      if (!found || score > best_score) {
        found = true;
        best_score = score;
        best = n;
      }
    }
    return best;  // c itself only off the wave; the caller's step bound ends the loop
  }

  int label(std::size_t i) const { return (s_->low.get(i) ? 1 : 0) | (s_->high.get(i) ? 2 : 0); }
  void set_label(std::size_t i, int v) {
    if ((v & 1) != 0) s_->low.set(i);
    if ((v & 2) != 0) s_->high.set(i);
  }
  static LatticePoint centre(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }

  const Grid* grid_ = nullptr;
  GuideScratch<Grid>* s_ = nullptr;
  Cell extent_{0, 0, 0};
  Cell lo_{0, 0, 0};  // bounding box of the labelled cells, x in row words
  Cell hi_{0, 0, 0};
  std::uint32_t layer_ = 0;
  GuideMoves moves_ = GuideMoves::kFaces;
  bool done_ = true;
  bool reached_start_ = false;
};

}  // namespace mpso
