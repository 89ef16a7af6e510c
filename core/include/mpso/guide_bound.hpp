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
  // than its longest (BoundTest::in_tube). A route that leaves it is not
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
// The wave bounds whole row words (BoundTest::admits): a cell is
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

// The bound as a wave tests it (GuideWave::grow): a row word at a time, the
// word's cells x0..x1 of row (y, z).
class BoundTest {
 public:
  void begin(const WaveBound& b, const Cell& goal, bool chessboard) {
    b_ = b;
    goal_ = goal;
    chessboard_ = chessboard;
    if (b.tube > 0) begin_tube();
  }

  // The room of layer `layer`: its cells c need h(c, start) <= reach
  // (negative: none).
  std::int32_t reach(std::uint32_t layer) const {
    const std::int64_t r = static_cast<std::int64_t>(b_.limit) - static_cast<std::int64_t>(layer);
    constexpr std::int64_t kFar = std::int64_t{1} << 28;  // beyond any grid's distances
    if (r < 0) return -1;
    return static_cast<std::int32_t>(r > kFar ? kFar : r);
  }

  // The word holds a cell within `reach` of the start (city-block: the
  // row's y and z offsets use up part of the reach; chessboard: they must
  // fit it), and one in the tube. Whole words: a superset of the bound's
  // cells keeps every cell of a shortest route too, at a compare a word.
  // Not inlined: a wave without a bound need not carry it in its loop.
  [[gnu::noinline]] bool admits(std::int32_t x0, std::int32_t x1, std::int32_t y, std::int32_t z,
                                std::int32_t reach) const {
    using guide_bound_detail::abs_diff;
    const Cell& s = b_.start;
    const std::int32_t dx = s.x < x0 ? x0 - s.x : s.x > x1 ? s.x - x1 : 0;
    const std::int32_t dy = abs_diff(y, s.y);
    const std::int32_t dz = abs_diff(z, s.z);
    const bool near = chessboard_ ? dx <= reach && dy <= reach && dz <= reach : dx + dy + dz <= reach;
    return near && (b_.tube <= 0 || in_tube(x0, x1, y, z));
  }

  // The box every labelled cell lies in (label_box() below, and the tube's
  // box: whole words pass, so a labelled cell may lie up to a word's width
  // past the tube along x).
  CellBox label_box(int word_bits) const;

 private:
  // The tube: with a = the longest axis of d = start - goal, a cell c is in
  // it when c_a lies within `tube` of the segment's span along a and, for
  // the two other axes b, |(c_b - g_b) d_a - (c'_a - g_a) d_b| <= tube |d_a|,
  // c'_a = c_a clamped to the span (c_b within `tube` of the segment's point
  // at c_a, or of its end past it). Linear in x, so a word holds such a cell
  // along each b when the values at its two ends straddle the band (a
  // superset: the two b need not meet at one x).
  void begin_tube() {
    const std::int32_t s[3] = {b_.start.x, b_.start.y, b_.start.z};
    const std::int32_t g[3] = {goal_.x, goal_.y, goal_.z};
    for (int k = 0; k < 3; ++k) d_[k] = s[k] - g[k];
    const auto mag = [](std::int64_t v) { return v < 0 ? -v : v; };
    axis_ = mag(d_[0]) >= mag(d_[1]) && mag(d_[0]) >= mag(d_[2]) ? 0 : mag(d_[1]) >= mag(d_[2]) ? 1 : 2;
    band_ = static_cast<std::int64_t>(b_.tube) * mag(d_[axis_]);
    seg_lo_ = s[axis_] < g[axis_] ? s[axis_] : g[axis_];
    seg_hi_ = s[axis_] < g[axis_] ? g[axis_] : s[axis_];
  }

  bool in_tube(std::int32_t x0, std::int32_t x1, std::int32_t y, std::int32_t z) const {
    const std::int32_t lo = seg_lo_ - b_.tube;
    const std::int32_t hi = seg_hi_ + b_.tube;
    if (axis_ == 0) {
      x0 = x0 > lo ? x0 : lo;
      x1 = x1 < hi ? x1 : hi;
      if (x0 > x1) return false;
    } else {
      const std::int32_t ca = axis_ == 1 ? y : z;
      if (ca < lo || ca > hi) return false;
    }
    const std::int32_t g[3] = {goal_.x, goal_.y, goal_.z};
    for (int b = 0; b < 3; ++b) {
      if (b == axis_) continue;
      std::int64_t f[2];  // f(c) at the word's two ends
      for (int e = 0; e < 2; ++e) {
        std::int32_t c[3] = {e == 0 ? x0 : x1, y, z};
        c[axis_] = c[axis_] < seg_lo_ ? seg_lo_ : c[axis_] > seg_hi_ ? seg_hi_ : c[axis_];
        const std::int64_t along = c[axis_] - g[axis_];
        f[e] = static_cast<std::int64_t>(c[b] - g[b]) * d_[axis_] - along * d_[b];
      }
      const std::int64_t f_lo = f[0] < f[1] ? f[0] : f[1];
      const std::int64_t f_hi = f[0] < f[1] ? f[1] : f[0];
      if (f_hi < -band_ || f_lo > band_) return false;
    }
    return true;
  }

  WaveBound b_{};
  Cell goal_{0, 0, 0};
  bool chessboard_ = false;
  int axis_ = 0;  // the tube (begin_tube): its longest axis, its span along it, its band
  std::int32_t seg_lo_ = 0;
  std::int32_t seg_hi_ = 0;
  std::int64_t band_ = 0;
  std::int32_t d_[3] = {0, 0, 0};  // start - goal
};

inline CellBox BoundTest::label_box(int word_bits) const {
  CellBox box = mpso::label_box(b_, goal_, chessboard_, word_bits);
  if (b_.tube > 0) {
    const std::int32_t t = b_.tube;
    box = box_intersection(box, box_around(goal_, b_.start, Cell{t + word_bits - 1, t, t}));
  }
  return box;
}

}  // namespace mpso
