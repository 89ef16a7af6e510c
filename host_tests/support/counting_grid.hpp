// A grid wrapper that counts every cell the core reads, for the bounded-work
// tests and the fuzzer (and, having no plane(), the segment walk's test of its
// blocked() path): "voxel steps" are calls of blocked(). It offers the
// exact interface the core templates use (extent, contains, blocked).
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"

namespace mpso_test {

template <class Grid>
class CountingGrid {
 public:
  explicit CountingGrid(const Grid& grid) : grid_(&grid) {}

  mpso::Cell extent() const { return grid_->extent(); }
  bool contains(int x, int y, int z) const { return grid_->contains(x, y, z); }
  bool contains(const mpso::Cell& c) const { return grid_->contains(c); }
  bool blocked(int x, int y, int z) const {
    ++reads_;
    return grid_->blocked(x, y, z);
  }
  bool blocked(const mpso::Cell& c) const { return blocked(c.x, c.y, c.z); }

  std::uint64_t reads() const { return reads_; }
  void reset_reads() const { reads_ = 0U; }

 private:
  const Grid* grid_;
  mutable std::uint64_t reads_ = 0U;
};

}  // namespace mpso_test
