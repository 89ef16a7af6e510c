// Integer cell coordinates. Cell (x, y, z) is the unit cube centred on the
// point (x, y, z), so a grid of extent N covers [-0.5, N - 0.5] on that axis.
#pragma once

#include <cstdint>

namespace mpso {

struct Cell {
  std::int32_t x;
  std::int32_t y;
  std::int32_t z;
};

constexpr bool operator==(const Cell& a, const Cell& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
constexpr bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }

// Inclusive box of cells, as in the scenario files.
struct CellBox {
  Cell min;
  Cell max;
};

}  // namespace mpso
