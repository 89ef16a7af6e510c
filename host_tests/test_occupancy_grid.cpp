#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>

#include "mpso/occupancy_grid.hpp"
#include "mpso/xorshift.hpp"

using Grid25 = mpso::OccupancyGrid<25, 25, 25>;
using Small = mpso::OccupancyGrid<7, 5, 3>;

static Grid25 g_grid;  // large objects live in static storage, as on a target

TEST_CASE("grid storage is one bit per cell, rows padded to 32-bit words") {
  CHECK(Grid25::kCellCount == 15625U);
  CHECK(Grid25::kByteCount == 2500U);  // 25 x 25 rows of one word
  CHECK(sizeof(Grid25) == 2500U + sizeof(mpso::Cell) + sizeof(std::uint32_t));  // bits, extent, change count
  CHECK(Small::kByteCount == 60U);
  CHECK(mpso::OccupancyGrid<64, 2, 1>::kByteCount == 16U);  // two words a row, no padding
  CHECK(mpso::OccupancyGrid<65, 1, 1>::kByteCount == 12U);
}

TEST_CASE("bit plane: cell (x, y, z) is bit x % 32 of word x / 32 of its row") {
  static mpso::OccupancyGrid<70, 3, 2> g;
  using Plane = mpso::OccupancyGrid<70, 3, 2>::Plane;
  CHECK(Plane::kWordsPerRow == 3);
  g.set(33, 2, 1);
  CHECK(g.plane().word(Plane::row_word(2, 1) + 1U) == (1U << 1U));
  CHECK(Plane::bit_index(33, 2, 1) == (Plane::row_word(2, 1) + 1U) * 32U + 1U);
  CHECK(Plane::row_mask(0, 70) == 0xFFFFFFFFU);
  CHECK(Plane::row_mask(2, 70) == 0x3FU);
  CHECK(Plane::row_mask(3, 70) == 0U);
  g.set(33, 2, 1, false);
  CHECK(g.occupied_count() == 0U);
}

TEST_CASE("a default grid is all zero bytes, so static grids go to .bss, not .data") {
  // A constant-initialised static holds exactly the constructor's bytes.
  static const Small g{};
  unsigned char expected[sizeof(Small)] = {};
  CHECK(std::memcmp(&g, expected, sizeof(Small)) == 0);
  CHECK(g.extent() == mpso::Cell{7, 5, 3});  // and still means the full capacity
}

TEST_CASE("set, test and clear cells; outside the extent is blocked") {
  Small g;
  CHECK(g.extent() == mpso::Cell{7, 5, 3});
  CHECK_FALSE(g.blocked(0, 0, 0));
  g.set(6, 4, 2);
  CHECK(g.blocked(6, 4, 2));
  CHECK_FALSE(g.blocked(5, 4, 2));
  CHECK(g.occupied_count() == 1U);
  g.set(6, 4, 2, false);
  CHECK_FALSE(g.blocked(6, 4, 2));
  CHECK(g.blocked(-1, 0, 0));
  CHECK(g.blocked(7, 0, 0));
  CHECK(g.blocked(0, 5, 0));
  CHECK(g.blocked(0, 0, 3));
  g.set(100, 0, 0);  // ignored, not written out of bounds
  CHECK(g.occupied_count() == 0U);
}

TEST_CASE("extent can shrink below capacity and is validated") {
  Small g;
  CHECK(g.reset(0, 5, 3) == mpso::Status::kInvalidExtent);
  CHECK(g.reset(8, 5, 3) == mpso::Status::kInvalidExtent);
  CHECK(g.reset(7, 5, -1) == mpso::Status::kInvalidExtent);
  CHECK(g.extent() == mpso::Cell{7, 5, 3});  // unchanged by a refused reset
  REQUIRE(g.reset(4, 2, 1) == mpso::Status::kOk);
  CHECK_FALSE(g.blocked(3, 1, 0));
  CHECK(g.blocked(4, 1, 0));
  CHECK(g.blocked(3, 2, 0));
  CHECK(g.blocked(0, 0, 1));
}

TEST_CASE("fill_box is inclusive and clipped") {
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  g_grid.fill_box({{10, 10, 0}, {14, 14, 20}});
  CHECK(g_grid.occupied_count() == 5U * 5U * 21U);
  CHECK(g_grid.blocked(10, 10, 0));
  CHECK(g_grid.blocked(14, 14, 20));
  CHECK_FALSE(g_grid.blocked(14, 14, 21));
  CHECK_FALSE(g_grid.blocked(9, 10, 0));
  g_grid.clear();
  g_grid.fill_box({{-5, 20, 23}, {2, 40, 99}});
  CHECK(g_grid.occupied_count() == 3U * 5U * 2U);
  g_grid.clear();
  g_grid.fill_box({{5, 5, 5}, {4, 5, 5}});  // inverted: nothing
  CHECK(g_grid.occupied_count() == 0U);
}

// The reference for fill_box: cell by cell, through set().
template <class G>
void fill_box_by_cells(G& g, const mpso::CellBox& box, bool occupied) {
  for (int z = box.min.z; z <= box.max.z; ++z)
    for (int y = box.min.y; y <= box.max.y; ++y)
      for (int x = box.min.x; x <= box.max.x; ++x) g.set(x, y, z, occupied);
}

TEST_CASE("fill_box by row words sets exactly the bits a cell-by-cell fill sets") {
  // Three words a row with padding (70 = 2 x 32 + 6), and extents that end
  // inside a word and on a word boundary: every mask edge case.
  using Wide = mpso::OccupancyGrid<70, 6, 4>;
  static Wide fast, slow;
  mpso::Xorshift32 rng(12U);
  const mpso::Cell extents[] = {{70, 6, 4}, {64, 5, 3}, {33, 6, 4}, {32, 1, 1}, {1, 6, 2}, {45, 4, 4}};
  std::uint64_t boxes = 0;
  for (const mpso::Cell& e : extents) {
    REQUIRE(fast.reset(e.x, e.y, e.z) == mpso::Status::kOk);
    REQUIRE(slow.reset(e.x, e.y, e.z) == mpso::Status::kOk);
    for (int i = 0; i < 400; ++i) {
      // Corners from -10 to capacity + 10: clipped on any side, and inverted
      // on an axis whenever min > max.
      const auto coord = [&rng](int cap) { return static_cast<int>(rng.below(static_cast<std::uint32_t>(cap) + 21U)) - 10; };
      const mpso::CellBox box{{coord(70), coord(6), coord(4)}, {coord(70), coord(6), coord(4)}};
      const bool occupied = rng.below(3U) != 0U;  // mostly marking, so clearing has bits to clear
      fast.fill_box(box, occupied);
      fill_box_by_cells(slow, box, occupied);
      ++boxes;
      for (std::size_t w = 0; w < Wide::Plane::kWordCount; ++w) {
        CAPTURE(e.x);
        CAPTURE(i);
        CAPTURE(w);
        REQUIRE(fast.plane().word(w) == slow.plane().word(w));
      }
    }
    CHECK(fast.occupied_count() == slow.occupied_count());
  }
  CHECK(boxes == 6U * 400U);
}

TEST_CASE("the change count: one per call that writes, none for a call that writes nothing") {
  static Small g;
  REQUIRE(g.reset(7, 5, 3) == mpso::Status::kOk);
  std::uint32_t n = g.changes();
  const auto changed = [&n](const Small& grid) {
    const bool moved = grid.changes() != n;
    n = grid.changes();
    return moved;
  };
  g.set(1, 1, 1);
  CHECK(changed(g));
  g.set(1, 1, 1);  // the same value again is still a write
  CHECK(changed(g));
  g.set(1, 1, 1, false);
  CHECK(changed(g));
  g.set(7, 0, 0);  // outside the extent: ignored
  CHECK_FALSE(changed(g));
  g.fill_box({{0, 0, 0}, {6, 4, 2}});
  CHECK(g.changes() == n + 1U);  // one per call, not one per cell
  CHECK(changed(g));
  g.fill_box({{5, 0, 0}, {4, 4, 2}});  // inverted
  CHECK_FALSE(changed(g));
  g.fill_box({{-9, -9, -9}, {-1, 4, 2}});  // clipped away
  CHECK_FALSE(changed(g));
  g.clear();
  CHECK(changed(g));
  CHECK(g.reset(8, 5, 3) == mpso::Status::kInvalidExtent);  // refused: changes nothing
  CHECK_FALSE(changed(g));
  CHECK(g.reset(7, 5, 3) == mpso::Status::kOk);
  CHECK(changed(g));
  CHECK(g.inflate(0) == mpso::Status::kOk);
  CHECK_FALSE(changed(g));
  CHECK(g.inflate(-1) == mpso::Status::kInvalidParameter);
  CHECK_FALSE(changed(g));
  g.set(3, 2, 1);
  CHECK(changed(g));
  CHECK(g.inflate(1) == mpso::Status::kOk);
  CHECK(g.occupied_count() == 27U);
  CHECK(g.changes() == n + 1U);  // one per call here too
  CHECK(changed(g));
  // Assigning a grid whose count equals this one's is still a change.
  static Small other;
  other.set(3, 3, 2);
  for (int i = 0; i < 100 && other.changes() < g.changes(); ++i) other.set(0, 0, 0, false);
  REQUIRE(other.changes() == g.changes());
  g = other;
  CHECK(g.blocked(3, 3, 2));
  CHECK(changed(g));
  // A copy starts with the count of what it copies; a new grid with zero.
  const Small copy(g);
  CHECK(copy.changes() == g.changes());
  CHECK(Small{}.changes() == 0U);
}

TEST_CASE("inflate equals a brute-force cube dilation") {
  mpso::Xorshift32 rng(7);
  for (int clearance = 0; clearance <= 3; ++clearance) {
    Small g, original;
    for (int i = 0; i < 6; ++i) {
      const int x = static_cast<int>(rng.below(7)), y = static_cast<int>(rng.below(5)), z = static_cast<int>(rng.below(3));
      g.set(x, y, z);
      original.set(x, y, z);
    }
    REQUIRE(g.inflate(clearance) == mpso::Status::kOk);
    for (int z = 0; z < 3; ++z)
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
          bool near = false;
          for (int dz = -clearance; dz <= clearance; ++dz)
            for (int dy = -clearance; dy <= clearance; ++dy)
              for (int dx = -clearance; dx <= clearance; ++dx)
                near = near || (original.contains(x + dx, y + dy, z + dz) && original.blocked(x + dx, y + dy, z + dz));
          CAPTURE(clearance);
          CAPTURE(x);
          CAPTURE(y);
          CAPTURE(z);
          CHECK(g.blocked(x, y, z) == near);
        }
  }
  Small g;
  CHECK(g.inflate(-1) == mpso::Status::kInvalidParameter);
  CHECK(g.inflate(8) == mpso::Status::kInvalidParameter);
}
