// Two grids of one world, cell by cell: the same extent (required), and the
// number of cells blocked in one and free in the other (0 when a round trip
// or a second source gives the same world).
#pragma once

#include <doctest/doctest.h>

#include "mpso/cell.hpp"

namespace mpso_test {

template <class GridA, class GridB>
int differing_cells(const GridA& a, const GridB& b) {
  REQUIRE(b.extent() == a.extent());
  const mpso::Cell e = a.extent();
  int differing = 0;
  for (int z = 0; z < e.z; ++z)
    for (int y = 0; y < e.y; ++y)
      for (int x = 0; x < e.x; ++x) differing += a.blocked(x, y, z) != b.blocked(x, y, z) ? 1 : 0;
  return differing;
}

}  // namespace mpso_test
