// A guide route for the swarm when it cannot find a collision-free path by
// itself (walls with small windows, dense cities): a breadth-first wave from
// the goal over free cells, kept in 2 bits per cell (distance mod 3, Lee's
// trick, so the route can be traced back without storing distances), then
// traced from the start and pulled straight by line-of-sight checks.
//
// Two kinds of wave: face moves only (6 neighbours, city-block distance) or
// every move of the 3x3x3 neighbourhood whose bounding box is free (26
// neighbours, the Moving AI no-corner-cutting rule, chessboard distance).
// Neither metric is Euclidean: the first overrates diagonal travel, the
// second underrates it, so around a building they often pick different
// sides; the planner traces both and lets the swarm keep the shorter.
//
// Memory: the caller's GuideScratch, three bit planes of the grid's capacity.
// Work: each reached cell is expanded once (6 or 26 neighbour tests on the
// raw bits), plus one byte-wise scan per wave layer of the z-slab the wave
// covers; one layer per call so a planner can spread it over ticks.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// Bit planes in the grid's linear cell order (Grid::linear_index).
template <class Grid>
struct GuideScratch {
  std::uint8_t low[Grid::kByteCount]{};       // label bit 0
  std::uint8_t high[Grid::kByteCount]{};      // label bit 1; label 0 = not reached, 1..3 = (distance mod 3) + 1
  std::uint8_t frontier[Grid::kByteCount]{};  // cells labelled by the last layer: only they can grow the wave
};

enum class GuideMoves : std::uint8_t { kFaces, kAll };

namespace detail {

// The cells a move to neighbour d touches: its bounding box without the
// cell it leaves (one cell for a face move, three for an edge, seven for a
// corner), as bits of free_around().
struct MoveBoxes {
  std::uint32_t bits[27];
};
constexpr MoveBoxes move_boxes() {
  MoveBoxes t{};
  for (int d = 0; d < 27; ++d) {
    const int s[3] = {d % 3 - 1, (d / 3) % 3 - 1, d / 9 - 1};
    for (int m = 1; m < 8; ++m) {
      int o[3] = {0, 0, 0};
      bool in_box = true;
      for (int a = 0; a < 3; ++a) {
        if ((m & (1 << a)) == 0) continue;
        in_box = in_box && s[a] != 0;
        o[a] = s[a];
      }
      if (in_box) t.bits[d] |= 1U << (9 * (o[2] + 1) + 3 * (o[1] + 1) + o[0] + 1);
    }
  }
  return t;
}

}  // namespace detail

template <class Grid>
class GuideWave {
 public:
  // Starts the wave at `goal`. The scratch is cleared.
  void begin(const Grid& grid, const Cell& goal, GuideScratch<Grid>& scratch, GuideMoves moves = GuideMoves::kFaces) {
    grid_ = &grid;
    s_ = &scratch;
    moves_ = moves;
    extent_ = grid.extent();
    for (std::size_t b = 0; b < Grid::kByteCount; ++b) {
      s_->low[b] = 0U;
      s_->high[b] = 0U;
      s_->frontier[b] = 0U;
    }
    const std::size_t g = index(goal);
    set_label(g, 1);
    set_bit(s_->frontier, g);
    lo_z_ = goal.z;
    hi_z_ = goal.z;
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
    // Each cell of the last layer labels its free, unlabelled neighbours.
    // Cells labelled now carry `to`, never `from`, so they do not spread twice.
    // The last layer (label `from` and still on the frontier) is found eight
    // cells at a time from the bits, within the z-slab it occupies.
    const std::size_t first = Grid::linear_index(0, 0, lo_z_) / 8U;
    const std::size_t last = Grid::linear_index(Grid::kCapacityX - 1, Grid::kCapacityY - 1, hi_z_) / 8U;
    bool grew = false;
    for (std::size_t byte = first; byte <= last; ++byte) {
      const auto l = static_cast<unsigned>((from & 1) != 0 ? s_->low[byte] : static_cast<std::uint8_t>(~s_->low[byte]));
      const auto h = static_cast<unsigned>((from & 2) != 0 ? s_->high[byte] : static_cast<std::uint8_t>(~s_->high[byte]));
      const unsigned match = l & h & static_cast<unsigned>(s_->frontier[byte]);
      if (match == 0U) continue;
      s_->frontier[byte] = static_cast<std::uint8_t>(s_->frontier[byte] & ~match);
      for (unsigned bit = 0; bit < 8U; ++bit) {
        if ((match & (1U << bit)) == 0U) continue;
        const std::size_t i = byte * 8U + bit;
        const Cell c = cell_of(i);
        grew = (moves_ == GuideMoves::kFaces ? spread_faces(c, i, to) : spread_all(c, i, to)) || grew;
      }
    }
    ++layer_;
    reached_start_ = label(index(start)) != 0;
    done_ = reached_start_ || !grew;
    return !done_;
  }

  bool reached_start() const { return reached_start_; }
  // Layers grown so far: once the start is reached, its distance from the
  // goal in moves of the wave's kind.
  std::uint32_t layers() const { return layer_; }

  // Traces the route from start to goal and keeps only its turning points:
  // from each anchor, the farthest route cell still in line of sight.
  // Writes at most `capacity` interior points (start and goal excluded) and
  // returns their count, or -1 when the wave did not reach the start. A route
  // with more turns than `capacity` keeps `capacity` of them, evenly spread:
  // no longer collision-free where a turn was dropped, but in the right
  // corridor for the swarm.
  int turning_points(const Cell& start, const Cell& goal, Vec3* out, int capacity) const {
    if (!reached_start_ || capacity < 1) return -1;
    const int turns = trace(start, goal, nullptr, 0, 0);
    if (turns < 0) return -1;
    return trace(start, goal, out, turns, capacity);
  }

 private:
  // Neighbour d = 9 (dz + 1) + 3 (dy + 1) + (dx + 1); 13 is the cell itself.
  // Face moves come first, in the order -x +x -y +y -z +z, so that ties in
  // downhill() go the same way for both kinds of wave.
  static constexpr int kOffsets[26] = {12, 14, 10, 16, 4, 22, 0, 1, 2, 3, 5, 6, 7, 8, 9,
                                       11, 15, 17, 18, 19, 20, 21, 23, 24, 25, 26};
  static constexpr std::uint32_t kFaceBits = (1U << 4) | (1U << 10) | (1U << 12) | (1U << 14) | (1U << 16) | (1U << 22);

  static constexpr detail::MoveBoxes kBoxes = detail::move_boxes();

  // Labels the free, unlabelled face neighbours of cell c (linear index i);
  // true when there was one.
  bool spread_faces(const Cell& c, std::size_t i, int to) {
    constexpr auto kRow = static_cast<std::size_t>(Grid::kCapacityX);
    constexpr auto kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
    // -x +x -y +y -z +z; "- n" as unsigned wrap-around, which adds correctly.
    const std::size_t step[6] = {~std::size_t{0}, 1U, ~kRow + 1U, kRow, ~kPlane + 1U, kPlane};
    const bool inside[6] = {c.x > 0, c.x + 1 < extent_.x, c.y > 0, c.y + 1 < extent_.y, c.z > 0, c.z + 1 < extent_.z};
    const std::uint8_t* occupied = grid_->raw_bits();
    bool grew = false;
    for (int f = 0; f < 6; ++f) {
      if (!inside[f]) continue;
      const std::size_t q = i + step[f];
      if (bit_of(occupied, q) || bit_of(s_->low, q) || bit_of(s_->high, q)) continue;
      set_label(q, to);
      set_bit(s_->frontier, q);
      note_z(c.z + (f == 4 ? -1 : f == 5 ? 1 : 0));
      grew = true;
    }
    return grew;
  }

  // The same for every neighbour whose move has a free bounding box.
  bool spread_all(const Cell& c, std::size_t i, int to) {
    const std::uint32_t free = free_around(c);
    const std::uint32_t candidates = free & ~labelled_around(c, i);
    bool grew = false;
    for (const int d : kOffsets) {
      if ((candidates & (1U << d)) == 0U || !allowed(d, free)) continue;
      const std::size_t q = i + offset(d);  // in the extent: free_around() saw it free
      set_label(q, to);
      set_bit(s_->frontier, q);
      note_z(c.z + d / 9 - 1);
      grew = true;
    }
    return grew;
  }

  void note_z(int z) {
    if (z < lo_z_) lo_z_ = z;
    if (z > hi_z_) hi_z_ = z;
  }

  bool allowed(int d, std::uint32_t free) const {
    const std::uint32_t box = kBoxes.bits[d];
    return (moves_ == GuideMoves::kAll || (kFaceBits & (1U << d)) != 0U) && (free & box) == box;
  }

  // Bit d set when neighbour d is inside the extent and free (face
  // neighbours only for a face wave: the others are never asked for).
  std::uint32_t free_around(const Cell& c) const {
    const std::uint8_t* occupied = grid_->raw_bits();
    const std::size_t i = index(c);
    if (all_inside(c)) return ~block_around(occupied, i) & ((1U << 27) - 1U) & ~(1U << 13);
    std::uint32_t free = 0;
    for (const int d : kOffsets) {
      if (moves_ == GuideMoves::kFaces && (kFaceBits & (1U << d)) == 0U) break;  // faces come first
      const int x = c.x + d % 3 - 1, y = c.y + (d / 3) % 3 - 1, z = c.z + d / 9 - 1;
      if (x < 0 || y < 0 || z < 0 || x >= extent_.x || y >= extent_.y || z >= extent_.z) continue;
      if (!bit_of(occupied, i + offset(d))) free |= 1U << d;
    }
    return free;
  }

  // Bit d set when neighbour d carries a label (26-move wave only; a face
  // wave reads its six neighbours in spread_faces()).
  std::uint32_t labelled_around(const Cell& c, std::size_t i) const {
    if (all_inside(c)) return block_around(s_->low, i) | block_around(s_->high, i);
    std::uint32_t labelled = 0;
    for (const int d : kOffsets) {
      const int x = c.x + d % 3 - 1, y = c.y + (d / 3) % 3 - 1, z = c.z + d / 9 - 1;
      if (x < 0 || y < 0 || z < 0 || x >= extent_.x || y >= extent_.y || z >= extent_.z) continue;
      if (label(i + offset(d)) != 0) labelled |= 1U << d;
    }
    return labelled;
  }
  // A 26-move wave cell whose whole 3x3x3 neighbourhood lies in the extent.
  bool all_inside(const Cell& c) const {
    return moves_ == GuideMoves::kAll && c.x > 0 && c.y > 0 && c.z > 0 && c.x + 1 < extent_.x &&
           c.y + 1 < extent_.y && c.z + 1 < extent_.z;
  }
  // The 27 bits of a plane around cell i, read as nine rows of three.
  static std::uint32_t block_around(const std::uint8_t* plane, std::size_t i) {
    std::uint32_t bits27 = 0;
    for (int row = 0; row < 9; ++row) {
      const std::size_t j = i + offset(3 * row);  // the row's x - 1 cell
      const std::size_t b = j >> 3U;
      auto bits = static_cast<unsigned>(plane[b]);
      if ((j & 7U) > 5U) bits |= static_cast<unsigned>(plane[b + 1U]) << 8U;  // inside: b + 1 exists
      bits27 |= ((bits >> (j & 7U)) & 7U) << (3 * row);
    }
    return bits27;
  }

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

  // A neighbour one layer closer to the goal (labels differ by one mod 3).
  // Of the many shortest routes, prefer the step that points most nearly at
  // the goal, so the route stays near the straight line to it, as the
  // Euclidean shortest path tends to.
  Cell downhill(const Cell& c, const Cell& goal) const {
    const int l = label(index(c));
    const int want = l == 1 ? 3 : l - 1;
    const float r[3] = {static_cast<float>(goal.x - c.x), static_cast<float>(goal.y - c.y),
                        static_cast<float>(goal.z - c.z)};
    const std::uint32_t free = free_around(c);
    const std::size_t i = index(c);
    Cell best = c;
    float best_score = 0.0F;
    bool found = false;
    for (const int d : kOffsets) {
      if (!allowed(d, free) || label(i + offset(d)) != want) continue;
      const int s[3] = {d % 3 - 1, (d / 3) % 3 - 1, d / 9 - 1};
      const int axes = (s[0] != 0 ? 1 : 0) + (s[1] != 0 ? 1 : 0) + (s[2] != 0 ? 1 : 0);
      // Exact float constants: the score, and so the route, has the same bits on every target.
      const float inv_norm = axes == 1 ? 1.0F : axes == 2 ? 0.70710678F : 0.57735027F;
      float dot = static_cast<float>(s[0]) * r[0];
      dot = dot + static_cast<float>(s[1]) * r[1];
      dot = dot + static_cast<float>(s[2]) * r[2];
      const float score = dot * inv_norm;
      if (!found || score > best_score) {
        found = true;
        best_score = score;
        best = Cell{c.x + s[0], c.y + s[1], c.z + s[2]};
      }
    }
    return best;  // c itself only off the wave; the caller's step bound ends the loop
  }

  static std::size_t index(const Cell& c) { return Grid::linear_index(c.x, c.y, c.z); }
  static Cell cell_of(std::size_t i) {
    constexpr auto kRow = static_cast<std::size_t>(Grid::kCapacityX);
    constexpr auto kPlane = kRow * static_cast<std::size_t>(Grid::kCapacityY);
    return Cell{static_cast<int>(i % kRow), static_cast<int>((i / kRow) % static_cast<std::size_t>(Grid::kCapacityY)),
                static_cast<int>(i / kPlane)};
  }
  // Linear offset of neighbour d; unsigned wrap-around adds it correctly.
  static std::size_t offset(int d) {
    constexpr auto kRow = static_cast<std::ptrdiff_t>(Grid::kCapacityX);
    constexpr auto kPlane = kRow * static_cast<std::ptrdiff_t>(Grid::kCapacityY);
    const std::ptrdiff_t o = (d % 3 - 1) + ((d / 3) % 3 - 1) * kRow + (d / 9 - 1) * kPlane;
    return static_cast<std::size_t>(o);
  }
  static bool bit_of(const std::uint8_t* plane, std::size_t i) {
    return ((static_cast<unsigned>(plane[i >> 3U]) >> (i & 7U)) & 1U) != 0U;
  }
  static void set_bit(std::uint8_t* plane, std::size_t i) {
    plane[i >> 3U] = static_cast<std::uint8_t>(static_cast<unsigned>(plane[i >> 3U]) | (1U << (i & 7U)));
  }
  int label(std::size_t i) const { return (bit_of(s_->low, i) ? 1 : 0) | (bit_of(s_->high, i) ? 2 : 0); }
  void set_label(std::size_t i, int v) {
    if ((v & 1) != 0) set_bit(s_->low, i);
    if ((v & 2) != 0) set_bit(s_->high, i);
  }
  static LatticePoint centre(const Cell& c) {
    return LatticePoint{c.x * kLatticeScale, c.y * kLatticeScale, c.z * kLatticeScale};
  }

  const Grid* grid_ = nullptr;
  GuideScratch<Grid>* s_ = nullptr;
  Cell extent_{0, 0, 0};
  int lo_z_ = 0;  // z-slab of the labelled cells
  int hi_z_ = 0;
  std::uint32_t layer_ = 0;
  GuideMoves moves_ = GuideMoves::kFaces;
  bool done_ = true;
  bool reached_start_ = false;
};

}  // namespace mpso
