// Exhaustive reference search for flyable lattice paths, for tests only.
//
// Answers "does a path within the flight limits exist on this lattice, and how
// long is the shortest one?" so the planner's kNotFlyable verdicts and path
// lengths can be judged against ground truth. It shares no code with core/ or
// mpso/ on purpose: a bug there must not be repeated here. Plain C++17 and the
// heap are fine because this only ever runs on the host.
//
// Definitions (they must match the ones used by the tests that call this):
//  - cell (x,y,z) is the closed cube [x-.5,x+.5]x[y-.5,y+.5]x[z-.5,z+.5];
//    path vertices are cell centres;
//  - a segment is blocked iff it touches any occupied closed cube (grazing an
//    edge or corner counts), decided exactly in integers;
//  - a move is a primitive vector d (gcd 1) with max|d_i| <= block_half, so it
//    passes through no other lattice point and every lattice point visited is
//    a path vertex;
//  - state = (cell, heading of the last move or "none"); cost = Euclidean length.
//    (Without a turn limit the heading is dropped: it can no longer matter.)
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <vector>

namespace mpso_ref {

struct RefLimits {
  double max_climb_deg = 0, max_descent_deg = 0, max_turn_deg = 0;  // degrees, 0 = none
};

struct RefResult {
  bool found = false;
  double length = 0;                    // recomputed in double from `cells`
  std::vector<std::array<int, 3>> cells;  // every lattice point visited, start..goal
  std::size_t expanded = 0;             // states expanded (all reachable ones when !found)
};

using Cell = std::array<int, 3>;

namespace detail {

using i64 = std::int64_t;

// n/d with d > 0; compared by cross-multiplication so no rounding can decide a graze.
struct Frac {
  i64 n, d;
};
inline bool frac_less(Frac a, Frac b) { return a.n * b.d < b.n * a.d; }

// Does the closed segment a-b meet the closed cube of cell c? Slab test in
// doubled coordinates, where the cube bounds 2c+-1 are integers.
inline bool segment_meets_cube(const Cell& a, const Cell& b, const Cell& c) {
  Frac lo{0, 1}, hi{1, 1};
  for (int k = 0; k < 3; ++k) {
    const i64 p = 2 * i64{a[k]}, d = 2 * (i64{b[k]} - a[k]);
    const i64 blo = 2 * i64{c[k]} - 1, bhi = 2 * i64{c[k]} + 1;
    if (d == 0) {
      if (p < blo || p > bhi) return false;
      continue;
    }
    // Entry/exit parameters of this slab, denominators made positive.
    const Frac t0 = d > 0 ? Frac{blo - p, d} : Frac{p - bhi, -d};
    const Frac t1 = d > 0 ? Frac{bhi - p, d} : Frac{p - blo, -d};
    if (frac_less(lo, t0)) lo = t0;
    if (frac_less(t1, hi)) hi = t1;
    if (frac_less(hi, lo)) return false;  // equal bounds = a single touching point: still a hit
  }
  return true;
}

inline bool in_grid(const Cell& c, int X, int Y, int Z) {
  return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < X && c[1] < Y && c[2] < Z;
}

inline std::size_t index(const Cell& c, int X, int Y) {
  return static_cast<std::size_t>(c[0]) +
         static_cast<std::size_t>(X) * (static_cast<std::size_t>(c[1]) + static_cast<std::size_t>(Y) * c[2]);
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr double kSlack = 1e-9;  // degrees: lattice angles that equal a limit exactly must pass

// Limits <= 0 mean "none", as in flight_check.hpp; >= 90 (slopes) / >= 180 (turn) cannot bind.
inline bool slope_ok(const Cell& d, const RefLimits& lim) {
  if (d[2] == 0) return true;
  const double limit = d[2] > 0 ? lim.max_climb_deg : lim.max_descent_deg;
  if (limit <= 0 || limit >= 90) return true;
  const double angle = std::atan2(std::abs(double(d[2])), std::hypot(double(d[0]), double(d[1]))) * kDeg;
  return angle <= limit + kSlack;
}

inline bool turn_ok(const Cell& u, const Cell& v, const RefLimits& lim) {
  if (lim.max_turn_deg <= 0 || lim.max_turn_deg >= 180) return true;
  const double dot = double(u[0]) * v[0] + double(u[1]) * v[1] + double(u[2]) * v[2];
  const double nu = std::sqrt(double(u[0]) * u[0] + double(u[1]) * u[1] + double(u[2]) * u[2]);
  const double nv = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  double c = dot / (nu * nv);
  c = c > 1 ? 1 : (c < -1 ? -1 : c);  // rounding can push a straight move just past 1
  return std::acos(c) * kDeg <= lim.max_turn_deg + kSlack;
}

}  // namespace detail

// All primitive vectors with max|d_i| <= block_half (98 for 2, 290 for 3, 578 for 4).
inline std::vector<Cell> ref_primitives(int block_half = 2) {
  std::vector<Cell> out;
  for (int dz = -block_half; dz <= block_half; ++dz)
    for (int dy = -block_half; dy <= block_half; ++dy)
      for (int dx = -block_half; dx <= block_half; ++dx)
        if (std::gcd(std::gcd(std::abs(dx), std::abs(dy)), std::abs(dz)) == 1) out.push_back({dx, dy, dz});
  return out;
}

// Exact segment rule between two cell centres. An endpoint outside the grid
// means part of the segment is outside the volume; with both inside, the
// segment stays inside by convexity and only occupied cubes can block it.
inline bool ref_segment_free(const std::vector<std::uint8_t>& occ, int X, int Y, int Z, Cell a, Cell b) {
  if (!detail::in_grid(a, X, Y, Z) || !detail::in_grid(b, X, Y, Z)) return false;
  Cell lo, hi;
  for (int k = 0; k < 3; ++k) {
    const int ext = k == 0 ? X : (k == 1 ? Y : Z);
    lo[k] = std::max(0, std::min(a[k], b[k]) - 1);  // grown by 1: cheap insurance, the test decides
    hi[k] = std::min(ext - 1, std::max(a[k], b[k]) + 1);
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const Cell c{x, y, z};
        if (occ[detail::index(c, X, Y)] && detail::segment_meets_cube(a, b, c)) return false;
      }
  return true;
}

// Shortest flyable path from start to goal, or proof that none exists (A*
// with the Euclidean heuristic, which is consistent for Euclidean move costs,
// so the first goal pop is optimal and an exhausted queue means unreachable).
inline RefResult flyable_reference(const std::vector<std::uint8_t>& occ, int X, int Y, int Z, Cell start, Cell goal,
                                   RefLimits lim, int block_half = 2) {
  using detail::in_grid;
  RefResult r;
  if (X <= 0 || Y <= 0 || Z <= 0 || block_half < 1) throw std::invalid_argument("flyable_reference: bad extent");
  const std::size_t cells = static_cast<std::size_t>(X) * Y * Z;
  if (occ.size() < cells) throw std::invalid_argument("flyable_reference: occ too small");
  if (!in_grid(start, X, Y, Z) || !in_grid(goal, X, Y, Z)) return r;
  if (occ[detail::index(start, X, Y)] || occ[detail::index(goal, X, Y)]) return r;

  // Moves the slope limits forbid can never be used, so they get no heading:
  // this keeps the state space (cells * H) as small as the limits allow.
  std::vector<Cell> prim;
  for (const Cell& d : ref_primitives(block_half))
    if (detail::slope_ok(d, lim)) prim.push_back(d);
  // Heading only matters through the turn limit; without one, every heading
  // of a cell is interchangeable and the search collapses to one state per cell.
  const bool turn_limited = lim.max_turn_deg > 0 && lim.max_turn_deg < 180;
  const std::size_t P = prim.size(), H = turn_limited ? P + 1 : 1, none = H - 1;
  const std::size_t states = cells * H;
  if (states >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("flyable_reference: too many states");

  std::vector<double> len(P);
  std::vector<std::ptrdiff_t> step(P);  // linear index offset of each move
  for (std::size_t p = 0; p < P; ++p) {
    const Cell& d = prim[p];
    len[p] = std::sqrt(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2]);
    step[p] = d[0] + std::ptrdiff_t{X} * (d[1] + std::ptrdiff_t{Y} * d[2]);
  }
  // Successors allowed after each heading; "none" (the start) may go anywhere.
  std::vector<std::vector<std::uint32_t>> next(H);
  for (std::size_t h = 0; h < H; ++h)
    for (std::size_t p = 0; p < P; ++p)
      if (h == none || detail::turn_ok(prim[h], prim[p], lim)) next[h].push_back(static_cast<std::uint32_t>(p));
  // The cubes a move touches depend only on the move, not on where it starts
  // (translation invariance), so the exact test runs once per primitive.
  std::vector<std::vector<Cell>> touch(P);
  for (std::size_t p = 0; p < P; ++p) {
    const Cell& d = prim[p];
    for (int z = std::min(0, d[2]) - 1; z <= std::max(0, d[2]) + 1; ++z)
      for (int y = std::min(0, d[1]) - 1; y <= std::max(0, d[1]) + 1; ++y)
        for (int x = std::min(0, d[0]) - 1; x <= std::max(0, d[0]) + 1; ++x)
          if (detail::segment_meets_cube({0, 0, 0}, d, {x, y, z})) touch[p].push_back({x, y, z});
  }

  // Which moves are free from a cell does not depend on heading: computed
  // lazily once per cell as a bit mask instead of once per state.
  const std::size_t words = (P + 63) / 64;
  std::vector<std::uint64_t> free_mask(cells * words, 0);
  std::vector<std::uint8_t> mask_done(cells, 0);
  auto cell_of = [&](std::size_t i) {
    return Cell{static_cast<int>(i % X), static_cast<int>((i / X) % Y), static_cast<int>(i / (std::size_t(X) * Y))};
  };
  auto ensure_mask = [&](std::size_t ci) {
    if (mask_done[ci]) return;
    mask_done[ci] = 1;
    const Cell c = cell_of(ci);
    for (std::size_t p = 0; p < P; ++p) {
      bool ok = in_grid({c[0] + prim[p][0], c[1] + prim[p][1], c[2] + prim[p][2]}, X, Y, Z);
      for (std::size_t k = 0; ok && k < touch[p].size(); ++k) {
        const Cell t{c[0] + touch[p][k][0], c[1] + touch[p][k][1], c[2] + touch[p][k][2]};
        // Touched cubes lie within the endpoints' span, so an in-grid target keeps them in grid.
        ok = in_grid(t, X, Y, Z) && !occ[detail::index(t, X, Y)];
      }
      if (ok) free_mask[ci * words + p / 64] |= std::uint64_t{1} << (p % 64);
    }
  };
  auto heuristic = [&](std::size_t ci) {
    const Cell c = cell_of(ci);
    return std::sqrt(double(c[0] - goal[0]) * (c[0] - goal[0]) + double(c[1] - goal[1]) * (c[1] - goal[1]) +
                     double(c[2] - goal[2]) * (c[2] - goal[2]));
  };

  // best_g as float only filters pushes (compact at 64^3); the exact double g
  // travels in the queue entry, so rounding can at worst cost optimality by a
  // float ulp, and `length` is recomputed from the cells anyway.
  constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();
  std::vector<float> best_g(states, std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> parent(states, kNoParent);
  std::vector<std::uint8_t> closed(states, 0);
  struct Entry {
    double f, g;
    std::uint32_t s;
  };
  // Smallest f first; on ties the deeper entry, which reaches the goal sooner.
  auto worse = [](const Entry& a, const Entry& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> open(worse);

  const std::size_t start_i = detail::index(start, X, Y), goal_i = detail::index(goal, X, Y);
  best_g[start_i * H + none] = 0;
  open.push({heuristic(start_i), 0.0, static_cast<std::uint32_t>(start_i * H + none)});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.s]) continue;  // stale duplicate
    closed[e.s] = 1;
    ++r.expanded;
    const std::size_t ci = e.s / H, h = e.s % H;
    if (ci == goal_i) {
      for (std::uint32_t s = e.s; s != kNoParent; s = parent[s]) r.cells.push_back(cell_of(s / H));
      std::reverse(r.cells.begin(), r.cells.end());
      for (std::size_t i = 0; i + 1 < r.cells.size(); ++i) {
        const Cell &a = r.cells[i], &b = r.cells[i + 1];
        r.length += std::sqrt(double(b[0] - a[0]) * (b[0] - a[0]) + double(b[1] - a[1]) * (b[1] - a[1]) +
                              double(b[2] - a[2]) * (b[2] - a[2]));
      }
      r.found = true;
      return r;
    }
    ensure_mask(ci);
    const std::uint64_t* mask = &free_mask[ci * words];
    for (const std::uint32_t p : next[h]) {
      if (!((mask[p / 64] >> (p % 64)) & 1u)) continue;
      const std::size_t ni = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(ci) + step[p]);
      const std::size_t ns = ni * H + (turn_limited ? p : 0);
      if (closed[ns]) continue;
      const double g = e.g + len[p];
      if (static_cast<float>(g) >= best_g[ns]) continue;
      best_g[ns] = static_cast<float>(g);
      parent[ns] = e.s;
      open.push({g + heuristic(ni), g, static_cast<std::uint32_t>(ns)});
    }
  }
  return r;  // queue exhausted: every reachable state expanded, no flyable path
}

}  // namespace mpso_ref
