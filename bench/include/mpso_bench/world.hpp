// The benchmark's view of a world, and a run-time sized bit grid for the
// host planners (A*, Theta*, OMPL). The core planner gets the same cells in an
// mpso::OccupancyGrid of a fixed capacity (see main.cpp); every returned path
// is verified on that core grid, so the two grids cross-check each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso/cell.hpp"

namespace mpso_bench {

struct World {
  std::string name;
  std::string family;   // paper, urban, walls, sealed, movingai, scaling
  int extent[3] = {0, 0, 0};
  mpso::Cell start{0, 0, 0};
  mpso::Cell goal{0, 0, 0};
  std::vector<mpso::CellBox> boxes;  // inclusive boxes, clipped to the extent when filled
  std::vector<mpso::Cell> cells;     // single cells (Moving AI)
  double listed_optimum = 0.0;       // Moving AI: the listed 26-connected optimum, else 0
  bool expect_path = true;           // false for sealed goals
};

// One bit per cell, extent set at run time; outside the extent is blocked.
class BitGrid {
 public:
  void reset(int ex, int ey, int ez) {
    extent_ = mpso::Cell{ex, ey, ez};
    const std::size_t n = static_cast<std::size_t>(ex) * static_cast<std::size_t>(ey) * static_cast<std::size_t>(ez);
    bits_.assign((n + 63U) / 64U, 0U);
  }
  const mpso::Cell& extent() const { return extent_; }
  bool contains(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < extent_.x && y < extent_.y && z < extent_.z;
  }
  bool contains(const mpso::Cell& c) const { return contains(c.x, c.y, c.z); }
  bool blocked(int x, int y, int z) const {
    if (!contains(x, y, z)) return true;
    const std::size_t i = index(x, y, z);
    return ((bits_[i >> 6U] >> (i & 63U)) & 1U) != 0U;
  }
  bool blocked(const mpso::Cell& c) const { return blocked(c.x, c.y, c.z); }
  void set(int x, int y, int z) {
    if (!contains(x, y, z)) return;
    const std::size_t i = index(x, y, z);
    bits_[i >> 6U] |= std::uint64_t{1} << (i & 63U);
  }
  std::size_t bytes() const { return bits_.size() * sizeof(std::uint64_t); }

 private:
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(extent_.y) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(extent_.x) +
           static_cast<std::size_t>(x);
  }
  mpso::Cell extent_{0, 0, 0};
  std::vector<std::uint64_t> bits_;
};

// Fills any grid with reset(ex, ey, ez) and set(x, y, z) from a world.
template <class Grid>
void fill(const World& w, Grid& grid) {
  grid.reset(w.extent[0], w.extent[1], w.extent[2]);
  for (const mpso::CellBox& b : w.boxes)
    for (int z = b.min.z; z <= b.max.z; ++z)
      for (int y = b.min.y; y <= b.max.y; ++y)
        for (int x = b.min.x; x <= b.max.x; ++x) grid.set(x, y, z);
  for (const mpso::Cell& c : w.cells) grid.set(c.x, c.y, c.z);
}

}  // namespace mpso_bench
