// The cost bound of a guide wave: the wave from the goal G labels, in layer
// k, only the cells c with k + h(c, S) <= limit, S the start and h the wave's
// own lower bound of a distance (city-block for face moves, chessboard for
// 26 moves). A bounded-cost breadth-first search, as in iterative deepening
// A* (Korf 1985), one bound per wave and every layer still bit-parallel. The
// wave applies it to whole row words (a word is computed when one of its
// cells meets it), which keeps a superset of those cells: all that follows
// holds for any superset that shrinks from layer to layer.
//
// Why the route does not change: a cell on a shortest route from G to S has
// d(G, c) + h(c, S) <= d(G, c) + d(c, S) = d(G, S), so with limit >= d(G, S)
// the wave labels every such cell in the layer of its true distance, and the
// trace from S (each step to a neighbour one layer closer) has at every step
// exactly the candidates it has in the unbounded wave: the same route, to
// the bit (the golden digests compare it). The labelled cells are a subgraph
// in which neighbours' labels differ by at most one, so Lee's mod-3 labels
// stay unambiguous. With limit < d(G, S) the start is not labelled (its layer
// would be at least d(G, S)), and the caller tries again with a larger limit.
//
// What it proves: a wave that stopped growing without withholding a cell
// (pruned() false) searched everything the unbounded wave searches; only such
// a wave proves the goal unreachable.
//
// The tube (WaveBound::tube) is a region, not a bound: a wave kept to it
// finds the shortest route inside it, which may be longer than the unbounded
// wave's or missing, so a wave it withheld cells from proves nothing either.
//
// Where its labels can lie: d(G, c) >= h(G, c), so h(G, c) + h(c, S) <= limit
// holds for every labelled cell (up to a word's width along x), a box around
// S and G (label_box()): the scratch outside it stays 0, and the next wave
// clears only that box.
#pragma once

#include <cstdint>

#include "mpso/cell.hpp"

namespace mpso {

struct WaveBound {
  Cell start{0, 0, 0};
  std::uint32_t limit = 0;
  // > 0: also only the cells of a tube around the segment from the goal to
  // the start, `tube` cells across on each side along the two axes other
  // than its longest (GuideWave::in_tube). A route that leaves it is not
  // found: the caller widens the tube like the limit.
  std::int32_t tube = 0;
};

namespace guide_bound_detail {
constexpr std::int32_t abs_diff(std::int32_t a, std::int32_t b) { return a > b ? a - b : b - a; }
}  // namespace guide_bound_detail

// h(a, b): the wave's lower bound of the distance between two cells.
constexpr std::uint32_t lower_bound_distance(const Cell& a, const Cell& b, bool chessboard) {
  using guide_bound_detail::abs_diff;
  const auto dx = static_cast<std::uint32_t>(abs_diff(a.x, b.x));
  const auto dy = static_cast<std::uint32_t>(abs_diff(a.y, b.y));
  const auto dz = static_cast<std::uint32_t>(abs_diff(a.z, b.z));
  if (!chessboard) return dx + dy + dz;
  const std::uint32_t m = dx > dy ? dx : dy;
  return m > dz ? m : dz;
}

// A box holding every cell c with h(G, c) + h(c, S) <= limit. Per axis the
// sum is at least |c_i - G_i| + |c_i - S_i|, and for city-block the other
// two axes add at least their share of h(G, S); so c_i lies within
// (limit - rest) / 2 of the span [min(G_i, S_i), max(G_i, S_i)].
// The wave bounds whole row words (GuideWave::within_bound): a cell is
// labelled when a cell of its word, up to `word_bits` - 1 away along x,
// meets the bound, so its own h(c, S) may exceed the bound's by as much.
// (`chessboard`: 26 moves; else face moves.)
constexpr CellBox label_box(const WaveBound& b, const Cell& goal, bool chessboard, int word_bits) {
  using guide_bound_detail::abs_diff;
  const std::int64_t limit = static_cast<std::int64_t>(b.limit) + word_bits - 1;
  const std::int64_t h = lower_bound_distance(goal, b.start, chessboard);
  const auto grow = [&](std::int32_t span) {
    const std::int64_t rest = chessboard ? limit - span : limit - h;
    const std::int64_t g = rest < 0 ? 0 : rest / 2;
    return static_cast<std::int32_t>(g > (std::int64_t{1} << 28) ? (std::int64_t{1} << 28) : g);
  };
  return box_around(goal, b.start,
                    Cell{grow(abs_diff(goal.x, b.start.x)), grow(abs_diff(goal.y, b.start.y)),
                         grow(abs_diff(goal.z, b.start.z))});
}

}  // namespace mpso
