// Bit-packed occupancy grid with a compile-time capacity and a run-time extent.
//
// The capacity (NX, NY, NZ) fixes the storage: one bit per cell in rows of
// 32-bit words (bit_plane.hpp), so 25x25x25 takes 625 words, 2,500 bytes. The extent (at most the capacity) is the world actually in
// use; every cell outside it reads as occupied, which makes "leaves the grid"
// and "hits an obstacle" the same test for the planner.
//
// changes() counts the calls that wrote the grid, so that a planner can tell
// that the grid it searches was edited under it (Status::kGridChanged).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/bit_plane.hpp"
#include "mpso/cell.hpp"
#include "mpso/status.hpp"

namespace mpso {

template <int NX, int NY, int NZ>
// NOLINTNEXTLINE(cppcoreguidelines-special-member-functions): plain bits, trivially destructible; moves are copies, and copy assignment counts a change
class OccupancyGrid {
  static_assert(NX > 0 && NY > 0 && NZ > 0, "grid capacity must be positive");
  // The segment walk works in 1/256 cell units in int32: 8192 cells * 256 =
  // 2^21 per axis keeps every crossing-time difference below 2^29 (segment_walk.hpp).
  static_assert(NX <= 8192 && NY <= 8192 && NZ <= 8192, "grid capacity too large for exact segment arithmetic");

 public:
  static constexpr int kCapacityX = NX;
  static constexpr int kCapacityY = NY;
  static constexpr int kCapacityZ = NZ;
  static constexpr std::size_t kCellCount = static_cast<std::size_t>(NX) * NY * NZ;
  using Plane = BitPlane<NX, NY, NZ>;
  static constexpr std::size_t kByteCount = Plane::kByteCount;

  // Starts empty with the full capacity as its extent.
  constexpr OccupancyGrid() = default;
  constexpr OccupancyGrid(const OccupancyGrid&) = default;
  // Assigning another grid's contents is a change of this grid: a planner
  // searching it must see a new count, whatever the other grid's count is.
  OccupancyGrid& operator=(const OccupancyGrid& other) {
    if (this != &other) {
      unused_ = other.unused_;
      bits_ = other.bits_;
    }
    ++changes_;
    return *this;
  }

  // Sets the extent and clears every cell. Returns kInvalidExtent (and changes
  // nothing) when an extent is below 1 or above the capacity.
  Status reset(int ex, int ey, int ez) {
    if (ex < 1 || ey < 1 || ez < 1 || ex > NX || ey > NY || ez > NZ) return Status::kInvalidExtent;
    unused_.x = NX - ex;
    unused_.y = NY - ey;
    unused_.z = NZ - ez;
    clear();
    return Status::kOk;
  }

  void clear() {
    ++changes_;
    bits_.clear();
  }

  // Incremented by every call that writes cells or the extent: set() of a
  // cell inside the extent, fill_box() of a box that is not empty after
  // clipping, clear(), a successful reset(), inflate() with a clearance, and
  // assignment. Calls that write nothing leave it. Zero for a new grid (so a
  // static grid stays in .bss); it wraps after 2^32 writes, so "unchanged"
  // means "not written 2^32 times over" between two looks.
  constexpr std::uint32_t changes() const { return changes_; }

  constexpr Cell extent() const { return Cell{NX - unused_.x, NY - unused_.y, NZ - unused_.z}; }

  constexpr bool contains(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < NX - unused_.x && y < NY - unused_.y && z < NZ - unused_.z;
  }
  constexpr bool contains(const Cell& c) const { return contains(c.x, c.y, c.z); }

  // True for occupied cells and for every cell outside the extent.
  constexpr bool blocked(int x, int y, int z) const {
    if (!contains(x, y, z)) return true;
    return bits_.get(x, y, z);
  }
  constexpr bool blocked(const Cell& c) const { return blocked(c.x, c.y, c.z); }

  // Marks one cell; cells outside the extent are ignored (they are blocked anyway).
  void set(int x, int y, int z, bool occupied = true) {
    if (!contains(x, y, z)) return;
    ++changes_;
    mark(x, y, z, occupied);
  }
  void set(const Cell& c, bool occupied = true) { set(c.x, c.y, c.z, occupied); }

  // Marks an inclusive box, clipped to the extent; an inverted box marks nothing.
  // Whole row words at a time: a box costs its rows times the words its x
  // range spans, not its cell count.
  void fill_box(const CellBox& box, bool occupied = true) {
    const Cell ext = extent();
    const int x0 = clamp_lo(box.min.x), x1 = clamp_hi(box.max.x, ext.x);
    const int y0 = clamp_lo(box.min.y), y1 = clamp_hi(box.max.y, ext.y);
    const int z0 = clamp_lo(box.min.z), z1 = clamp_hi(box.max.z, ext.z);
    if (x0 > x1 || y0 > y1 || z0 > z1) return;
    ++changes_;
    const int w0 = x0 / Plane::kWordBits, w1 = x1 / Plane::kWordBits;
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        const std::size_t row = Plane::row_word(y, z);
        for (int w = w0; w <= w1; ++w) {
          // The bits of [x0, x1] in word w: below x1 + 1 and not below x0.
          const Word m = Plane::row_mask(w, x1 + 1) & ~Plane::row_mask(w, x0);
          Word& word = bits_.word(row + static_cast<std::size_t>(w));
          word = occupied ? (word | m) : (word & ~m);
        }
      }
  }

  // Grows every obstacle by `clearance` cells in each axis direction (a cube,
  // Chebyshev dilation), so a path planned on the result keeps that clearance.
  // Done in place, one axis at a time, with a line buffer on the stack.
  Status inflate(int clearance) {
    constexpr int kMaxLine = NX > NY ? (NX > NZ ? NX : NZ) : (NY > NZ ? NY : NZ);
    if (clearance < 0 || clearance > kMaxLine) return Status::kInvalidParameter;
    if (clearance == 0) return Status::kOk;
    ++changes_;
    bool line[static_cast<std::size_t>(kMaxLine)];
    const Cell ext = extent();
    for (int axis = 0; axis < 3; ++axis) {
      const int len = axis == 0 ? ext.x : axis == 1 ? ext.y : ext.z;
      const int na = axis == 0 ? ext.y : ext.x;
      const int nb = axis == 2 ? ext.y : ext.z;
      for (int b = 0; b < nb; ++b) {
        for (int a = 0; a < na; ++a) {
          for (int i = 0; i < len; ++i) line[i] = occupied_on_line(axis, i, a, b);
          // Sliding window count of occupied cells in [i - clearance, i + clearance].
          int window = 0;
          for (int i = 0; i < clearance && i < len; ++i) window += line[i] ? 1 : 0;
          for (int i = 0; i < len; ++i) {
            const int enter = i + clearance;
            const int leave = i - clearance - 1;
            if (enter < len && line[enter]) ++window;
            if (leave >= 0 && line[leave]) --window;
            if (window > 0) set_on_line(axis, i, a, b);
          }
        }
      }
    }
    return Status::kOk;
  }

  // The occupancy bits, for row-at-a-time scans. Bits of cells outside the
  // extent (and row padding) are clear: set() ignores them and reset() clears
  // everything, so a scan masks rows with Plane::row_mask and stays in the extent.
  constexpr const Plane& plane() const { return bits_; }

  // Number of occupied cells inside the extent.
  std::size_t occupied_count() const {
    std::size_t n = 0;
    const Cell ext = extent();
    for (int z = 0; z < ext.z; ++z)
      for (int y = 0; y < ext.y; ++y)
        for (int x = 0; x < ext.x; ++x) n += blocked(x, y, z) ? 1U : 0U;
    return n;
  }

 private:
  using Word = typename Plane::Word;

  static constexpr int clamp_lo(int v) { return v < 0 ? 0 : v; }
  static constexpr int clamp_hi(int v, int extent) { return v >= extent ? extent - 1 : v; }

  // One cell inside the extent, not counted: the public writers count once per call.
  void mark(int x, int y, int z, bool occupied) {
    const std::size_t i = Plane::bit_index(x, y, z);
    if (occupied) bits_.set(i);
    else bits_.reset(i);
  }

  // Line `axis` through (a, b) in the other two axes, in (x, y, z) order.
  bool occupied_on_line(int axis, int i, int a, int b) const {
    return axis == 0 ? blocked(i, a, b) : axis == 1 ? blocked(a, i, b) : blocked(a, b, i);
  }
  void set_on_line(int axis, int i, int a, int b) {
    if (axis == 0) mark(i, a, b, true);
    else if (axis == 1) mark(a, i, b, true);
    else mark(a, b, i, true);
  }

  // Capacity minus extent, so that a default grid (full extent, all free) is
  // all zero bytes and a static grid lands in .bss, not in flash-backed .data.
  Cell unused_{0, 0, 0};
  Plane bits_{};
  std::uint32_t changes_ = 0;
};

}  // namespace mpso
