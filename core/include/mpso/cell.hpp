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

// The smallest box holding a and b, grown by margin.x, .y, .z cells on
// each side of its axis (a negative margin is taken as 0).
constexpr CellBox box_around(const Cell& a, const Cell& b, const Cell& margin) {
  const Cell m{margin.x > 0 ? margin.x : 0, margin.y > 0 ? margin.y : 0, margin.z > 0 ? margin.z : 0};
  return CellBox{{(a.x < b.x ? a.x : b.x) - m.x, (a.y < b.y ? a.y : b.y) - m.y, (a.z < b.z ? a.z : b.z) - m.z},
                 {(a.x > b.x ? a.x : b.x) + m.x, (a.y > b.y ? a.y : b.y) + m.y, (a.z > b.z ? a.z : b.z) + m.z}};
}

// The cells in both boxes: empty (some min > max) when there are none.
constexpr CellBox box_intersection(const CellBox& a, const CellBox& b) {
  return CellBox{{a.min.x > b.min.x ? a.min.x : b.min.x, a.min.y > b.min.y ? a.min.y : b.min.y,
                  a.min.z > b.min.z ? a.min.z : b.min.z},
                 {a.max.x < b.max.x ? a.max.x : b.max.x, a.max.y < b.max.y ? a.max.y : b.max.y,
                  a.max.z < b.max.z ? a.max.z : b.max.z}};
}

}  // namespace mpso
