// The 3x3x3 neighbourhood of a cell, numbered once for the whole core:
// neighbour d = 9 (dz + 1) + 3 (dy + 1) + (dx + 1), 13 being the cell itself.
#pragma once

#include <cstdint>

namespace mpso {

struct Offset {
  std::int8_t dx;
  std::int8_t dy;
  std::int8_t dz;
  std::int8_t axes;  // how many of dx, dy, dz are non-zero: 1 face, 2 edge, 3 corner
};

constexpr int kNeighbourCount = 27;
constexpr int kSelf = 13;

constexpr Offset neighbour_offset(int d) {
  const int dx = d % 3 - 1, dy = (d / 3) % 3 - 1, dz = d / 9 - 1;
  return Offset{static_cast<std::int8_t>(dx), static_cast<std::int8_t>(dy), static_cast<std::int8_t>(dz),
                static_cast<std::int8_t>((dx != 0 ? 1 : 0) + (dy != 0 ? 1 : 0) + (dz != 0 ? 1 : 0))};
}

// The 26 moves, face moves first in the order -x +x -y +y -z +z (so that a
// search that tries them in this order breaks ties the same way whether it
// uses 6 or 26 moves), then edges and corners in index order.
constexpr int kFaceMoveCount = 6;
constexpr int kMoveOrder[26] = {12, 14, 10, 16, 4, 22, 0, 1, 2, 3, 5, 6, 7, 8, 9,
                                11, 15, 17, 18, 19, 20, 21, 23, 24, 25, 26};

// The neighbours a move to d passes through: the cells of its bounding box
// other than the one it leaves (one for a face move, three for an edge,
// seven for a corner), as a bit set over d. A move is allowed under the
// segment rule exactly when all of them are free.
constexpr std::uint32_t move_box(int d) {
  const Offset o = neighbour_offset(d);
  const int s[3] = {o.dx, o.dy, o.dz};
  std::uint32_t bits = 0;
  for (int m = 1; m < 8; ++m) {
    int c[3] = {0, 0, 0};
    bool in_box = true;
    for (int a = 0; a < 3; ++a) {
      if ((m & (1 << a)) == 0) continue;
      in_box = in_box && s[a] != 0;
      c[a] = s[a];
    }
    if (in_box) bits |= 1U << (9 * (c[2] + 1) + 3 * (c[1] + 1) + c[0] + 1);
  }
  return bits;
}

struct MoveBoxes {
  std::uint32_t bits[kNeighbourCount];
};
constexpr MoveBoxes move_boxes() {
  MoveBoxes b{};
  for (int d = 0; d < kNeighbourCount; ++d) b.bits[d] = move_box(d);
  return b;
}
// move_box() of every neighbour, computed once at compile time.
inline constexpr MoveBoxes kMoveBoxes = move_boxes();

}  // namespace mpso
