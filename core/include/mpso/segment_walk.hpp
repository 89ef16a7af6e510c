// The voxel walk behind count_blocked_cells() (segment.hpp): which cells a
// lattice segment touches, in the order it touches them, and how they are read.
//
// Coordinates are shifted by half a cell (cell i spans [256 i, 256 (i + 1)]),
// and the walk starts once both end points are known to lie strictly inside
// the extent, so p0, p1 are in (0, 2^21) on every axis (capacity <= 8192 cells
// of 256 lattice units) and every cell it reads is inside the extent.
//
// On a moving axis a (span s_a = |p1_a - p0_a| > 0) the k-th cell boundary is
// crossed at t = N_a / s_a, N_a = numer_a + 256 k, numer_a in (0, 256] the
// distance to the first one. Which axis crosses next is decided pairwise,
// t_a < t_b  <=>  D_ab = N_a s_b - N_b s_a < 0 (= 0: together, an edge or a
// corner), with D_ab kept up to date by adding 256 s_b when a crosses and
// subtracting 256 s_a when b does (a 3D Bresenham, the `Clock`). A fixed axis
// has s = 0 and some N in [1, 256]: its D terms never change and say "never
// first". The walk makes exactly as many crossings as lie in t <= 1, counted
// up front, so it needs no end-time test.
//
// Why all of it is exact in int32, for every segment in any grid the core
// accepts: let t be the time of the last event (0 at the start). Every moving
// axis has its next crossing T_a = N_a / s_a in (t, t + 256 / s_a]: true at
// the start (numer_a <= 256); an event at t' = min T moves each crossing axis
// to t' + 256 / s_a and leaves the others in (t', t + 256 / s_a]. So two
// moving axes have |T_a - T_b| < 256 / min(s_a, s_b) and
// |D_ab| = s_a s_b |T_a - T_b| < 256 max(s_a, s_b); with a fixed axis
// |D_ab| = N_b s_a <= 256 s_a. Spans are < 2^21 (capacity <= 8192 cells of 256
// lattice units), so every D, every step 256 s and every start product
// numer s is below 2^29, and each update's result is the next D: no int32
// operation can overflow. (Bounding D by its products instead, (M + 256) M,
// would need int64 beyond 128-cell spans.)
//
// The common case is inline and lean (count_segment_cells): the start point
// inside one cell, two or three axes moving, one bit test per event.
// Everything else (a start on a face, edge or corner, axis-aligned segments
// and points, and the rest of a walk after an edge or corner event) is out of
// line in count_segment_any / walk_any, on the same clock.
//
// The cells are read by a `Cells` policy: PlaneCells keeps one linear bit
// index into the grid's BitPlane and steps it by +-1 (x), +-kRowBits (y),
// +-kPlaneBits (z), and counts boxes (the start point's cells; an
// axis-aligned segment's cells) a row word at a time under a mask; GridCells
// keeps (x, y, z) and calls grid.blocked(), for grids that have no plane()
// (the test wrapper that counts cell reads). Both run the same walk, so the
// cells GridCells reads are the cells PlaneCells tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"

namespace mpso {
namespace detail {

// Grid::plane() exists (OccupancyGrid): the walk reads its bits directly.
template <class...>
struct VoidType {
  using type = void;
};
template <class G, class = void>
struct HasPlane {
  static constexpr bool value = false;
};
template <class G>
struct HasPlane<G, typename VoidType<decltype(&G::plane)>::type> {
  static constexpr bool value = true;
};

// Cells of a BitPlane through one linear bit index.
template <class Plane>
class PlaneCells {
 public:
  using Word = typename Plane::Word;
  using Source = Plane;

  // Starts at `cell`; steps by the sign of d[a] on axis a; `twin` (or -1) is a
  // fixed axis on a cell boundary, where every cell is read with its neighbour at +1.
  PlaneCells(const Plane& plane, const std::int32_t cell[3], const std::int32_t d[3], int twin)
      : plane_(&plane),
        bit_(Plane::bit_index(cell[0], cell[1], cell[2])),
        mx_(move_of(0, d[0])),
        my_(move_of(1, d[1])),
        mz_(move_of(2, d[2])),
        twin_(twin >= 0 ? stride_of(twin) : std::size_t{0}) {}

  void advance(int a) { bit_ += a == 0 ? mx_ : a == 1 ? my_ : mz_; }
  bool here() const { return test(bit_); }

  // An event crossing the axes in `crossing` (bit a = axis a): the cells
  // reached by crossing a non-empty subset of them are new (those where every
  // crossing axis is still on its old side were met before); on a twin axis
  // both sides. Then moves past the event.
  std::uint32_t count_event(unsigned crossing, std::uint32_t found, std::uint32_t stop_after) {
    found = event_cells(*plane_, bit_, mx_, my_, mz_, twin_, crossing, found, stop_after);
    bit_ += offset(mx_, my_, mz_, crossing);
    return found;
  }

  // Blocked cells in the box lo..hi (inside the extent), a row word at a time.
  std::uint32_t count_box(const std::int32_t lo[3], const std::int32_t hi[3], std::uint32_t found,
                          std::uint32_t stop_after) const {
    return box_cells(*plane_, lo, hi, found, stop_after);
  }

 private:
  static constexpr std::size_t stride_of(int a) {
    return a == 0 ? std::size_t{1} : a == 1 ? Plane::kRowBits : Plane::kPlaneBits;
  }
  // -stride wraps in size_t: adding it steps back.
  static constexpr std::size_t move_of(int a, std::int32_t d) {
    return d > 0 ? stride_of(a) : d < 0 ? std::size_t{0} - stride_of(a) : std::size_t{0};
  }
  static constexpr std::size_t offset(std::size_t mx, std::size_t my, std::size_t mz, unsigned axes) {
    return ((axes & 1U) != 0U ? mx : 0U) + ((axes & 2U) != 0U ? my : 0U) + ((axes & 4U) != 0U ? mz : 0U);
  }
  static bool test(const Plane& plane, std::size_t bit) {
    return ((plane.word(bit / Plane::kWordBits) >> (bit % Plane::kWordBits)) & 1U) != 0U;
  }
  bool test(std::size_t bit) const { return test(*plane_, bit); }

  // The rare paths, out of line so that the walk's own loop keeps its registers.
  [[gnu::noinline]] static std::uint32_t event_cells(const Plane& plane, std::size_t bit, std::size_t mx,
                                                     std::size_t my, std::size_t mz, std::size_t twin,
                                                     unsigned crossing, std::uint32_t found,
                                                     std::uint32_t stop_after) {
    for (unsigned m = crossing; m != 0U; m = (m - 1U) & crossing) {  // the non-empty subsets
      const std::size_t at = bit + offset(mx, my, mz, m);
      if (test(plane, at) && ++found >= stop_after) return found;
      if (twin != 0U && test(plane, at + twin) && ++found >= stop_after) return found;
    }
    return found;
  }

  [[gnu::noinline]] static std::uint32_t box_cells(const Plane& plane, const std::int32_t lo[3],
                                                   const std::int32_t hi[3], std::uint32_t found,
                                                   std::uint32_t stop_after) {
    constexpr int kBits = Plane::kWordBits;
    const int w0 = lo[0] / kBits, w1 = hi[0] / kBits;  // lo >= 0
    const Word first = ~Word{0} << (lo[0] % kBits);
    const Word last = ~Word{0} >> (kBits - 1 - hi[0] % kBits);
    for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
      for (std::int32_t y = lo[1]; y <= hi[1]; ++y) {
        const std::size_t row = Plane::row_word(y, z);
        for (int k = w0; k <= w1; ++k) {
          Word m = plane.word(row + static_cast<std::size_t>(k));
          if (k == w0) m &= first;
          if (k == w1) m &= last;
          for (; m != 0U; m &= m - 1U)
            if (++found >= stop_after) return found;
        }
      }
    }
    return found;
  }

  const Plane* plane_;
  std::size_t bit_;
  std::size_t mx_, my_, mz_;  // moves of the bit index, one cell along each axis
  std::size_t twin_;  // stride of the twin axis, 0 without one
};

// Cells of any grid through grid.blocked(x, y, z): the same walk, cell by cell.
template <class Grid>
class GridCells {
 public:
  using Source = Grid;

  GridCells(const Grid& grid, const std::int32_t cell[3], const std::int32_t d[3], int twin)
      : grid_(&grid), c_{cell[0], cell[1], cell[2]}, step_{sign(d[0]), sign(d[1]), sign(d[2])}, twin_(twin) {}

  void advance(int a) { c_[a] += step_[a]; }
  bool here() const { return grid_->blocked(c_[0], c_[1], c_[2]); }

  std::uint32_t count_event(unsigned crossing, std::uint32_t found, std::uint32_t stop_after) {
    for (unsigned m = crossing; m != 0U; m = (m - 1U) & crossing) {  // the non-empty subsets
      std::int32_t at[3] = {c_[0], c_[1], c_[2]};
      for (int a = 0; a < 3; ++a)
        if (((m >> a) & 1U) != 0U) at[a] += step_[a];
      if (grid_->blocked(at[0], at[1], at[2]) && ++found >= stop_after) return found;
      if (twin_ >= 0) {
        ++at[twin_];
        if (grid_->blocked(at[0], at[1], at[2]) && ++found >= stop_after) return found;
      }
    }
    for (int a = 0; a < 3; ++a)
      if (((crossing >> a) & 1U) != 0U) c_[a] += step_[a];
    return found;
  }

  std::uint32_t count_box(const std::int32_t lo[3], const std::int32_t hi[3], std::uint32_t found,
                          std::uint32_t stop_after) const {
    for (std::int32_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int32_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int32_t x = lo[0]; x <= hi[0]; ++x)
          if (grid_->blocked(x, y, z) && ++found >= stop_after) return found;
    return found;
  }

 private:
  static constexpr std::int32_t sign(std::int32_t d) { return d > 0 ? 1 : d < 0 ? -1 : 0; }

  const Grid* grid_;
  std::int32_t c_[3];
  std::int32_t step_[3];
  int twin_;
};

// The axes whose next crossing comes first: one bit (1 x, 2 y, 4 z) when one
// axis is first alone (two sign tests), else the two or three that tie.
template <class T>
constexpr unsigned next_crossing(T dxy, T dxz, T dyz) {
  if (dxy < 0) {
    if (dxz < 0) return 1U;
    if (dxz > 0) return 4U;  // z < x < y
  } else if (dxy > 0) {
    if (dyz < 0) return 2U;
    if (dyz > 0) return 4U;  // z < y < x
  } else if (dxz > 0) {
    return 4U;  // z < x = y
  }
  return (dxy <= 0 && dxz <= 0 ? 1U : 0U) | (dxy >= 0 && dyz <= 0 ? 2U : 0U) | (dxz >= 0 && dyz >= 0 ? 4U : 0U);
}

// The pairwise crossing-time differences of a walk, D_ab = N_a s_b - N_b s_a
// (< 0: a crosses before b), and their steps 256 s_a; all below 2^29 in
// magnitude (see the bound above).
struct Clock {
  std::int32_t dxy, dxz, dyz;
  std::int32_t ax, ay, az;

  Clock(const std::int32_t span[3], const std::int32_t numer[3])
      : dxy(numer[0] * span[1] - numer[1] * span[0]),
        dxz(numer[0] * span[2] - numer[2] * span[0]),
        dyz(numer[1] * span[2] - numer[2] * span[1]),
        ax(span[0] * kLatticeScale),
        ay(span[1] * kLatticeScale),
        az(span[2] * kLatticeScale) {}

  unsigned next() const { return next_crossing(dxy, dxz, dyz); }
  // The axes in `crossing` cross: N_a += 256 for each.
  void cross(unsigned crossing) {
    if ((crossing & 1U) != 0U) {
      dxy += ay;
      dxz += az;
    }
    if ((crossing & 2U) != 0U) {
      dxy -= ax;
      dyz += az;
    }
    if ((crossing & 4U) != 0U) {
      dxz -= ax;
      dyz -= ay;
    }
  }
};

// The events after the start point, in time order, any kind: `left` is the
// number of crossings with t <= 1 still to come on all axes together (each
// event takes those of its axes). Out of line: walks with a twin axis or an
// unusual start, and the rest of a plain walk after its first edge or corner.
template <class Cells>
[[gnu::noinline]] std::uint32_t walk_any(Cells& cells, Clock& clock, std::uint32_t left, std::uint32_t found,
                                         std::uint32_t stop_after) {
  while (left != 0U) {
    const unsigned crossing = clock.next();
    clock.cross(crossing);
    left -= (crossing & 1U) + ((crossing >> 1) & 1U) + (crossing >> 2);
    found = cells.count_event(crossing, found, stop_after);
    if (found >= stop_after) return found;
  }
  return found;
}

// The same for a walk without a twin axis, where an event of one axis enters
// exactly one new cell: the planner's common case, inline. The first tie (an
// edge or a corner) hands the rest to walk_any, so that this loop calls
// nothing and keeps its state in registers.
template <class Cells>
[[gnu::always_inline]] inline std::uint32_t walk_plain(Cells& cells, Clock clock, std::uint32_t left,
                                                       std::uint32_t found, std::uint32_t stop_after) {
  std::uint32_t budget = stop_after - found;  // blocked cells still to find before stopping, > 0
  while (left != 0U) {
    const unsigned crossing = clock.next();
    if (crossing == 1U) {
      clock.cross(1U);
      cells.advance(0);
    } else if (crossing == 2U) {
      clock.cross(2U);
      cells.advance(1);
    } else if (crossing == 4U) {
      clock.cross(4U);
      cells.advance(2);
    } else {
      Cells rest = cells;  // copies: the walk's own state never leaves registers
      Clock rest_clock = clock;
      return walk_any(rest, rest_clock, left, stop_after - budget, stop_after);
    }
    --left;
    if (cells.here() && --budget == 0U) return stop_after;
  }
  return stop_after - budget;
}

// The count for any segment whose end points a, b lie strictly inside the
// volume (the caller checked): the start point's cells, then a box when at
// most one axis moves (the cells entered on it, times both sides of a fixed
// axis on a boundary), else the walk. Takes a and b rather than the shifted
// points: the inline caller then keeps those in registers.
template <class Cells>
[[gnu::noinline]] std::uint32_t count_segment_any(const typename Cells::Source& source, const LatticePoint& a,
                                                  const LatticePoint& b, std::uint32_t stop_after) {
  constexpr std::uint32_t S = kLatticeScale;
  constexpr auto kHalf = static_cast<std::uint32_t>(kLatticeScale / 2);
  const std::uint32_t p0[3] = {static_cast<std::uint32_t>(a.x) + kHalf, static_cast<std::uint32_t>(a.y) + kHalf,
                               static_cast<std::uint32_t>(a.z) + kHalf};
  const std::uint32_t p1[3] = {static_cast<std::uint32_t>(b.x) + kHalf, static_cast<std::uint32_t>(b.y) + kHalf,
                               static_cast<std::uint32_t>(b.z) + kHalf};
  std::int32_t lo[3], hi[3];  // cells the start point touches (lo = hi - 1 on a boundary)
  std::int32_t cell[3];       // the cell just after the start (fixed axes: lo)
  std::int32_t d[3], span[3], numer[3];
  std::uint32_t crossings = 0U;  // boundary crossings with t <= 1, all axes
  int moving = 0;
  int twin = -1;
  for (int i = 0; i < 3; ++i) {
    hi[i] = static_cast<std::int32_t>(p0[i] / S);  // p0 > 0: floor
    lo[i] = static_cast<std::int32_t>((p0[i] - 1U) / S);
    d[i] = static_cast<std::int32_t>(p1[i]) - static_cast<std::int32_t>(p0[i]);
    // On a falling axis, mirrored (m = -p mod 2^32) so that both directions
    // count upwards: the first boundary lies 256 - m0 % 256 ahead, and
    // m1 / 256 - m0 / 256 boundaries are crossed in t <= 1 (0 on a fixed axis,
    // whose numer in [1, 256] only has to be positive).
    const bool down = d[i] < 0;
    const std::uint32_t m0 = down ? 0U - p0[i] : p0[i];
    const std::uint32_t m1 = down ? 0U - p1[i] : p1[i];
    numer[i] = static_cast<std::int32_t>(S - m0 % S);
    crossings += m1 / S - m0 / S;
    span[i] = down ? -d[i] : d[i];
    cell[i] = d[i] > 0 ? hi[i] : lo[i];
    if (d[i] != 0) ++moving;
    if (d[i] == 0 && lo[i] != hi[i]) twin = i;
  }
  Cells cells(source, cell, d, twin);
  std::uint32_t found = cells.count_box(lo, hi, 0U, stop_after);
  if (found >= stop_after || crossings == 0U) return found;
  if (moving == 1) {
    const auto n = static_cast<std::int32_t>(crossings);
    for (int i = 0; i < 3; ++i) {
      if (d[i] > 0) {
        lo[i] = cell[i] + 1;
        hi[i] = cell[i] + n;
      } else if (d[i] < 0) {
        lo[i] = cell[i] - n;
        hi[i] = cell[i] - 1;
      }
    }
    return cells.count_box(lo, hi, found, stop_after);
  }
  Clock clock(span, numer);
  return walk_any(cells, clock, crossings, found, stop_after);
}

// The count for a segment whose shifted end points p0, p1 lie in (0, 256 e)
// on every axis. Inline, the common case of the planner: the start point
// inside one cell (on no boundary), two or three axes moving; everything else
// goes to count_segment_any.
template <class Cells>
[[gnu::always_inline]] inline std::uint32_t count_segment_cells(const typename Cells::Source& source,
                                                                const LatticePoint& a, const LatticePoint& b,
                                                                const std::uint32_t p0[3], const std::uint32_t p1[3],
                                                                std::uint32_t stop_after) {
  constexpr std::uint32_t S = kLatticeScale;
  const bool on_boundary = p0[0] % S == 0U || p0[1] % S == 0U || p0[2] % S == 0U;
  const int fixed = (p0[0] == p1[0] ? 1 : 0) + (p0[1] == p1[1] ? 1 : 0) + (p0[2] == p1[2] ? 1 : 0);
  if (on_boundary || fixed >= 2) return count_segment_any<Cells>(source, a, b, stop_after);
  std::int32_t cell[3], d[3], span[3], numer[3];
  std::uint32_t crossings = 0U;  // boundary crossings with t <= 1, all axes
  for (int i = 0; i < 3; ++i) {
    cell[i] = static_cast<std::int32_t>(p0[i] / S);  // the start's only cell
    d[i] = static_cast<std::int32_t>(p1[i]) - static_cast<std::int32_t>(p0[i]);
    const bool down = d[i] < 0;  // mirrored, as in count_segment_any
    const std::uint32_t m0 = down ? 0U - p0[i] : p0[i];
    const std::uint32_t m1 = down ? 0U - p1[i] : p1[i];
    numer[i] = static_cast<std::int32_t>(S - m0 % S);
    crossings += m1 / S - m0 / S;
    span[i] = down ? -d[i] : d[i];
  }
  Cells cells(source, cell, d, -1);
  const std::uint32_t found = cells.here() ? 1U : 0U;
  if (found >= stop_after) return found;
  return walk_plain(cells, Clock(span, numer), crossings, found, stop_after);
}

// The cells a point (shifted, in (0, 256 e) on every axis) touches: 1, 2, 4 or 8.
template <class Cells>
std::uint32_t count_point_cells(const typename Cells::Source& source, const std::uint32_t p[3],
                                std::uint32_t stop_after) {
  constexpr std::uint32_t S = kLatticeScale;
  std::int32_t lo[3], hi[3];
  const std::int32_t still[3] = {0, 0, 0};
  bool one_cell = true;
  for (int i = 0; i < 3; ++i) {
    hi[i] = static_cast<std::int32_t>(p[i] / S);
    lo[i] = static_cast<std::int32_t>((p[i] - 1U) / S);
    if (lo[i] != hi[i]) one_cell = false;
  }
  const Cells cells(source, lo, still, -1);
  return one_cell ? (cells.here() ? 1U : 0U) : cells.count_box(lo, hi, 0U, stop_after);
}

template <class Plane>
[[gnu::always_inline]] inline std::uint32_t count_on_plane(const Plane& plane, const LatticePoint& a,
                                                           const LatticePoint& b, const std::uint32_t p0[3],
                                                           const std::uint32_t p1[3], std::uint32_t stop_after) {
  return count_segment_cells<PlaneCells<Plane>>(plane, a, b, p0, p1, stop_after);
}

template <class Plane>
std::uint32_t count_point_on_plane(const Plane& plane, const std::uint32_t p[3], std::uint32_t stop_after) {
  return count_point_cells<PlaneCells<Plane>>(plane, p, stop_after);
}

// Shifts a lattice point by half a cell; false unless it lies strictly
// inside the volume, 0 < c + 128 < 256 e on every axis, i.e. c + 127 in
// [0, 256 e - 1). In uint32, c + 127 is exact whenever it is >= 0, and a
// negative one wraps to >= 2^31 + 127 > 256 e - 1 (e <= 8192): one unsigned
// compare per axis decides every int32 coordinate.
inline bool shift_inside(const Cell& extent, const LatticePoint& c, std::uint32_t q[3]) {
  const std::int32_t e[3] = {extent.x, extent.y, extent.z};
  const std::int32_t v[3] = {c.x, c.y, c.z};
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t limit = static_cast<std::uint32_t>(e[i]) * static_cast<std::uint32_t>(kLatticeScale) - 1U;
    const std::uint32_t u = static_cast<std::uint32_t>(v[i]) + static_cast<std::uint32_t>(kLatticeScale / 2 - 1);
    inside = inside && u < limit;
    q[i] = u + 1U;
  }
  return inside;
}

}  // namespace detail
}  // namespace mpso
