// fill_grid (issue 12): the cost is bounded by the grid, not by what the
// boxes claim. The sweep must mark exactly the cells a box-by-box fill
// marks, and the work is counted by a grid that counts its writes.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "mpso/occupancy_grid.hpp"
#include "mpso_host/scenario.hpp"

namespace {

// A grid that counts what it is asked to write: cells, and calls. It also
// checks the fill's contract: every box it gets is clipped and not inverted.
struct CountingGrid {
  int n[3] = {0, 0, 0};
  std::vector<unsigned char> cell;
  unsigned long long written = 0, fills = 0, sets = 0;
  bool outside = false;  // a box or cell beyond the extent, or inverted, reached the grid

  mpso::Status reset(int x, int y, int z) {
    n[0] = x;
    n[1] = y;
    n[2] = z;
    cell.assign(static_cast<std::size_t>(x) * static_cast<std::size_t>(y) * static_cast<std::size_t>(z), 0);
    return mpso::Status::kOk;
  }
  std::size_t at(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(n[0]) +
           static_cast<std::size_t>(x);
  }
  bool inside(const mpso::Cell& c) const { return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < n[0] && c.y < n[1] && c.z < n[2]; }
  void fill_box(const mpso::CellBox& b) {
    ++fills;
    if (!inside(b.min) || !inside(b.max) || b.min.x > b.max.x || b.min.y > b.max.y || b.min.z > b.max.z) {
      outside = true;
      return;
    }
    for (int z = b.min.z; z <= b.max.z; ++z)
      for (int y = b.min.y; y <= b.max.y; ++y)
        for (int x = b.min.x; x <= b.max.x; ++x) {
          cell[at(x, y, z)] = 1;
          ++written;
        }
  }
  void set(const mpso::Cell& c) {
    ++sets;
    if (inside(c)) cell[at(c.x, c.y, c.z)] = 1;
  }
  std::size_t occupied() const {
    std::size_t k = 0;
    for (const unsigned char c : cell) k += c;
    return k;
  }
};

// Boxes anywhere around an extent: overlapping, partly or wholly outside,
// inverted on some axis, single cells, whole-grid slabs.
std::vector<mpso::CellBox> random_boxes(std::mt19937& rng, const int ext[3], int count) {
  std::vector<mpso::CellBox> boxes;
  for (int i = 0; i < count; ++i) {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      std::uniform_int_distribution<int> coord(-6, ext[a] + 5);
      lo[a] = coord(rng);
      hi[a] = rng() % 4U == 0U ? lo[a] : coord(rng);
      if (rng() % 6U != 0U && lo[a] > hi[a]) std::swap(lo[a], hi[a]);  // most boxes upright, some inverted
    }
    boxes.push_back(mpso::CellBox{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}});
  }
  return boxes;
}

}  // namespace

TEST_CASE("fill: the sweep marks exactly the cells of a box-by-box fill") {
  std::mt19937 rng(12);
  static mpso::OccupancyGrid<40, 40, 40> by_box, by_sweep;
  const int extents[][3] = {{1, 1, 1}, {40, 40, 40}, {37, 29, 23}, {1, 40, 7}, {33, 1, 1}, {5, 6, 40}};
  int trials = 0;
  for (const auto& ext : extents) {
    for (int round = 0; round < 40; ++round) {
      const std::vector<mpso::CellBox> boxes = random_boxes(rng, ext, 1 + static_cast<int>(rng() % 60U));
      REQUIRE(by_box.reset(ext[0], ext[1], ext[2]) == mpso::Status::kOk);
      REQUIRE(by_sweep.reset(ext[0], ext[1], ext[2]) == mpso::Status::kOk);
      mpso_host::fill_boxes_one_by_one(boxes, ext, by_box);
      mpso_host::fill_boxes_by_sweep(boxes, ext, by_sweep);
      bool same = true;
      for (int z = 0; z < ext[2]; ++z)
        for (int y = 0; y < ext[1]; ++y)
          for (int x = 0; x < ext[0]; ++x) same = same && by_box.blocked(x, y, z) == by_sweep.blocked(x, y, z);
      CHECK_MESSAGE(same, "extent ", ext[0], "x", ext[1], "x", ext[2], ", round ", round);
      ++trials;
    }
  }
  CHECK(trials == 240);
}

TEST_CASE("fill: the sweep writes every covered cell once, in one fill per run") {
  std::mt19937 rng(5);
  const int ext[3] = {31, 17, 13};
  for (int round = 0; round < 30; ++round) {
    const std::vector<mpso::CellBox> boxes = random_boxes(rng, ext, 1 + static_cast<int>(rng() % 80U));
    CountingGrid g;
    (void)g.reset(ext[0], ext[1], ext[2]);
    mpso_host::fill_boxes_by_sweep(boxes, ext, g);
    CHECK_FALSE(g.outside);
    CHECK(g.written == g.occupied());
    // A run ends at an uncovered cell or the row's end: at most (X + 1) / 2 per row.
    CHECK(g.fills <= static_cast<unsigned long long>((ext[0] + 1) / 2 * ext[1] * ext[2]));
  }
}

TEST_CASE("fill: 1,000 copies of a grid-sized box cost one grid of writes, not 1,000") {
  mpso_host::Scenario s;
  s.extent[0] = 48;
  s.extent[1] = 40;
  s.extent[2] = 32;
  const unsigned long long cells = 48ULL * 40ULL * 32ULL;
  // Most of the grid, as the file (256 x 256 x 255 in 256^3), and a
  // few that reach outside (clipped) or are inverted (nothing).
  s.boxes.assign(1000, mpso::CellBox{{0, 0, 0}, {47, 39, 30}});
  s.boxes.push_back(mpso::CellBox{{-100, -100, 31}, {100, 3, 100}});
  s.boxes.push_back(mpso::CellBox{{5, 5, 5}, {4, 9, 9}});
  s.cells.push_back(mpso::Cell{47, 39, 31});
  CountingGrid g;
  REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
  CHECK_FALSE(g.outside);
  CHECK(g.written <= cells);
  CHECK(g.fills <= 40ULL * 32ULL);  // one run per row at most: every row is covered from x = 0 to its end
  CHECK(g.occupied() == 48U * 40U * 31U + 48U * 4U + 1U);
  CHECK(g.sets == 1U);

  // The same cells in the core's grid.
  static mpso::OccupancyGrid<64, 64, 64> core;
  REQUIRE(mpso_host::fill_grid(s, core) == mpso::Status::kOk);
  CHECK(core.occupied_count() == g.occupied());
}

TEST_CASE("fill: boxes whose volumes add up to at most the grid are filled one by one") {
  mpso_host::Scenario s;
  s.extent[0] = s.extent[1] = s.extent[2] = 20;
  for (int i = 0; i < 10; ++i) s.boxes.push_back(mpso::CellBox{{i, 0, 0}, {i, 19, 19}});  // 10 walls of 400 cells
  s.boxes.push_back(mpso::CellBox{{0, 0, 0}, {0, 19, 19}});                               // and one again
  s.boxes.push_back(mpso::CellBox{{30, 30, 30}, {40, 40, 40}});                           // outside: nothing
  CountingGrid g;
  REQUIRE(mpso_host::fill_grid(s, g) == mpso::Status::kOk);
  CHECK_FALSE(g.outside);
  CHECK(g.fills == 11U);
  CHECK(g.written == 11U * 400U);
  CHECK(g.occupied() == 10U * 400U);
}
