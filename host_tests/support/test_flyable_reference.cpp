// The reference search judges the planner, so it is checked here against
// code that shares nothing with it: an exact sampling of the segment rule, a
// plain enumeration of primitives, and a Bellman-Ford fixpoint over the same
// states on tiny worlds.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <set>
#include <vector>

#include "flyable_reference.hpp"

namespace {

using mpso_ref::Cell;
using mpso_ref::RefLimits;

constexpr double kDegT = 180.0 / 3.14159265358979323846;

struct World {
  int X, Y, Z;
  std::vector<std::uint8_t> occ;
  World(int x, int y, int z) : X(x), Y(y), Z(z), occ(static_cast<std::size_t>(x) * y * z, 0) {}
  std::uint8_t& at(int x, int y, int z) { return occ[x + X * (y + Y * z)]; }
  bool free_cell(const Cell& c) const {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < X && c[1] < Y && c[2] < Z &&
           !occ[c[0] + X * (c[1] + Y * c[2])];
  }
};

// Brute force by sampling t = i/N. With N = 2*lcm(1..8) every parameter where
// the segment can enter or leave a closed cube, (odd)/(2*d) for |d| <= 8, is a
// sample, so a touch (even a single grazing point) is never missed. Points are
// kept in integer units of 1/N: no rounding anywhere.
bool sampled_segment_free(const World& w, const Cell& a, const Cell& b) {
  constexpr std::int64_t N = 1680;
  for (int k = 0; k < 3; ++k) REQUIRE(std::abs(b[k] - a[k]) <= 8);
  if (!w.free_cell(a) || !w.free_cell(b)) return false;
  for (std::int64_t i = 0; i <= N; ++i) {
    std::int64_t p[3];
    for (int k = 0; k < 3; ++k) p[k] = a[k] * N + (b[k] - a[k]) * i;
    // Cubes containing the point: the nearest cell, plus its neighbour on a face at .5.
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const std::int64_t two = 2 * p[k];  // in units of 1/(2N); faces at (2c+-1)N
      const std::int64_t c = (two + N) / (2 * N) - (two + N < 0 ? 1 : 0);  // floor((2p+N)/2N)
      lo[k] = static_cast<int>(c);
      hi[k] = static_cast<int>(c);
      if ((two + N) % (2 * N) == 0) lo[k] = static_cast<int>(c - 1);  // exactly on a face
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          if (x < 0 || y < 0 || z < 0 || x >= w.X || y >= w.Y || z >= w.Z) continue;
          if (w.occ[x + w.X * (y + w.Y * z)]) return false;
        }
  }
  return true;
}

double norm(const Cell& d) { return std::sqrt(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2]); }
double slope_deg(const Cell& d) { return std::atan2(double(d[2]), std::hypot(double(d[0]), double(d[1]))) * kDegT; }
double turn_deg(const Cell& u, const Cell& v) {
  double c = (double(u[0]) * v[0] + double(u[1]) * v[1] + double(u[2]) * v[2]) / (norm(u) * norm(v));
  c = c > 1 ? 1 : (c < -1 ? -1 : c);
  return std::acos(c) * kDegT;
}
Cell diff(const Cell& a, const Cell& b) { return {b[0] - a[0], b[1] - a[1], b[2] - a[2]}; }

bool move_ok(const Cell& d, const RefLimits& lim) {
  const double s = slope_deg(d);
  if (s > 0 && lim.max_climb_deg > 0 && lim.max_climb_deg < 90 && s > lim.max_climb_deg + 1e-9) return false;
  if (s < 0 && lim.max_descent_deg > 0 && lim.max_descent_deg < 90 && -s > lim.max_descent_deg + 1e-9) return false;
  return true;
}
bool turn_ok(const Cell& u, const Cell& v, const RefLimits& lim) {
  return lim.max_turn_deg <= 0 || lim.max_turn_deg >= 180 || turn_deg(u, v) <= lim.max_turn_deg + 1e-9;
}

// Every property a returned path must have, checked from its cells alone.
void check_path(const World& w, const mpso_ref::RefResult& r, const Cell& s, const Cell& g, const RefLimits& lim,
                int K = 2) {
  REQUIRE(r.found);
  REQUIRE(r.cells.size() >= 1);
  CHECK(r.cells.front() == s);
  CHECK(r.cells.back() == g);
  double length = 0;
  for (std::size_t i = 0; i + 1 < r.cells.size(); ++i) {
    const Cell d = diff(r.cells[i], r.cells[i + 1]);
    CHECK(std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])}) <= K);
    CHECK(std::gcd(std::gcd(std::abs(d[0]), std::abs(d[1])), std::abs(d[2])) == 1);
    CHECK(sampled_segment_free(w, r.cells[i], r.cells[i + 1]));
    CHECK(move_ok(d, lim));
    if (i > 0) CHECK(turn_ok(diff(r.cells[i - 1], r.cells[i]), d, lim));
    length += norm(d);
  }
  CHECK(r.length == doctest::Approx(length).epsilon(1e-12));
}

}  // namespace

TEST_CASE("flyable_reference: segment rule, hand cases") {
  World w(4, 4, 4);
  w.at(1, 0, 0) = 1;
  // (0,0,0)-(1,1,0) passes (0.5,0.5,0), on an edge of cube (1,0,0): grazing blocks.
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 0, 0}, {1, 1, 0}));
  CHECK_FALSE(sampled_segment_free(w, {0, 0, 0}, {1, 1, 0}));
  // (0,0,0)-(1,1,1) passes (0.5,0.5,0.5), a corner of cube (1,0,0).
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 0, 0}, {1, 1, 1}));
  CHECK_FALSE(sampled_segment_free(w, {0, 0, 0}, {1, 1, 1}));
  // (0,1,0)-(2,0,0) passes (1,0.5,0), the middle of the cube's top face.
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 1, 0}, {2, 0, 0}));
  CHECK_FALSE(sampled_segment_free(w, {0, 1, 0}, {2, 0, 0}));
  // The neighbouring row of centres runs parallel to that face, 0.5 clear of it.
  CHECK(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 1, 0}, {2, 1, 0}));
  // Away from it entirely.
  CHECK(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 2, 0}, {3, 2, 0}));
  CHECK(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 1, 1}, {2, 1, 1}));

  // (0,0,0)-(2,1,0) clears cubes (0,1,0) and (2,0,0) by 0.25 but crosses (1,0,0) and (1,1,0).
  World c(3, 2, 1);
  c.at(0, 1, 0) = 1;
  c.at(2, 0, 0) = 1;
  CHECK(mpso_ref::ref_segment_free(c.occ, 3, 2, 1, {0, 0, 0}, {2, 1, 0}));
  CHECK(sampled_segment_free(c, {0, 0, 0}, {2, 1, 0}));
  c.at(1, 1, 0) = 1;
  CHECK_FALSE(mpso_ref::ref_segment_free(c.occ, 3, 2, 1, {0, 0, 0}, {2, 1, 0}));

  // Occupied or outside endpoints.
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {1, 0, 0}, {1, 3, 0}));
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 3, 0}, {-1, 3, 0}));
  CHECK_FALSE(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 3, 0}, {0, 4, 0}));
  // Along the grid boundary is inside the closed volume: free.
  CHECK(mpso_ref::ref_segment_free(w.occ, 4, 4, 4, {0, 3, 3}, {3, 3, 3}));
}

TEST_CASE("flyable_reference: segment rule matches exact sampling on random worlds") {
  std::uint32_t seed = 12345u;
  auto rnd = [&seed](std::uint32_t n) {
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed % n;
  };
  int blocked = 0, total = 0;
  for (int world = 0; world < 20; ++world) {
    World w(6, 6, 6);
    for (auto& o : w.occ) o = rnd(100) < 12 ? 1 : 0;
    for (int i = 0; i < 300; ++i) {
      const Cell a{int(rnd(6)), int(rnd(6)), int(rnd(6))}, b{int(rnd(6)), int(rnd(6)), int(rnd(6))};
      const bool ref = mpso_ref::ref_segment_free(w.occ, 6, 6, 6, a, b);
      const bool sam = sampled_segment_free(w, a, b);
      if (ref != sam) FAIL("mismatch at world " << world << " pair " << i);
      blocked += ref ? 0 : 1;
      ++total;
    }
  }
  // Both verdicts must actually be exercised.
  CHECK(blocked > total / 10);
  CHECK(blocked < total * 9 / 10);
}

TEST_CASE("flyable_reference: primitive counts") {
  auto count = [](int K) {  // independent: count vectors with no common divisor d >= 2
    int n = 0;
    for (int x = -K; x <= K; ++x)
      for (int y = -K; y <= K; ++y)
        for (int z = -K; z <= K; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          bool prim = true;
          for (int d = 2; d <= K; ++d)
            if (x % d == 0 && y % d == 0 && z % d == 0) prim = false;
          n += prim ? 1 : 0;
        }
    return n;
  };
  for (int K = 1; K <= 4; ++K) {
    const auto p = mpso_ref::ref_primitives(K);
    CHECK(static_cast<int>(p.size()) == count(K));
    CHECK(std::set<Cell>(p.begin(), p.end()).size() == p.size());
  }
  CHECK(mpso_ref::ref_primitives(1).size() == 26);
  CHECK(mpso_ref::ref_primitives(2).size() == 98);
  CHECK(mpso_ref::ref_primitives(3).size() == 290);
  CHECK(mpso_ref::ref_primitives(4).size() == 578);
}

TEST_CASE("flyable_reference: empty world diagonal") {
  World w(8, 8, 8);
  const RefLimits none;
  const auto r = mpso_ref::flyable_reference(w.occ, 8, 8, 8, {0, 0, 0}, {7, 7, 7}, none);
  check_path(w, r, {0, 0, 0}, {7, 7, 7}, none);
  CHECK(r.length == doctest::Approx(7 * std::sqrt(3.0)).epsilon(1e-12));
  CHECK(r.cells.size() == 8);
  // K = 3 and 4 find the same straight line.
  for (int K = 3; K <= 4; ++K) {
    const auto rk = mpso_ref::flyable_reference(w.occ, 8, 8, 8, {0, 0, 0}, {7, 7, 7}, none, K);
    check_path(w, rk, {0, 0, 0}, {7, 7, 7}, none, K);
    CHECK(rk.length == doctest::Approx(7 * std::sqrt(3.0)).epsilon(1e-12));
  }
  // start == goal: a path of one point.
  const auto same = mpso_ref::flyable_reference(w.occ, 8, 8, 8, {3, 3, 3}, {3, 3, 3}, none);
  CHECK(same.found);
  CHECK(same.length == 0);
  CHECK(same.cells.size() == 1);
}

TEST_CASE("flyable_reference: occupied or outside endpoints") {
  World w(4, 4, 4);
  w.at(2, 2, 2) = 1;
  CHECK_FALSE(mpso_ref::flyable_reference(w.occ, 4, 4, 4, {0, 0, 0}, {2, 2, 2}, {}).found);
  CHECK_FALSE(mpso_ref::flyable_reference(w.occ, 4, 4, 4, {2, 2, 2}, {0, 0, 0}, {}).found);
  CHECK_FALSE(mpso_ref::flyable_reference(w.occ, 4, 4, 4, {0, 0, 0}, {4, 0, 0}, {}).found);
}

TEST_CASE("flyable_reference: climb limit closes a vertical column") {
  // 3x3x4, only the centre column open: the only moves are vertical (90 degrees).
  World w(3, 3, 4);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) w.at(x, y, z) = (x == 1 && y == 1) ? 0 : 1;
  const auto open = mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 0}, {1, 1, 3}, {});
  check_path(w, open, {1, 1, 0}, {1, 1, 3}, {});
  CHECK(open.length == doctest::Approx(3.0));

  RefLimits climb30;
  climb30.max_climb_deg = 30;
  const auto r = mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 0}, {1, 1, 3}, climb30);
  CHECK_FALSE(r.found);
  CHECK(r.expanded == 1);  // only the start: exhaustive, nothing else reachable
  // The descent limit binds only downwards.
  CHECK(mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 3}, {1, 1, 0}, climb30).found);
  RefLimits descent30;
  descent30.max_descent_deg = 30;
  CHECK_FALSE(mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 3}, {1, 1, 0}, descent30).found);
  // 90 is "no limit"; just under it still forbids a vertical move.
  RefLimits c90, c_almost;
  c90.max_climb_deg = 90;
  c_almost.max_climb_deg = 89.999;
  CHECK(mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 0}, {1, 1, 3}, c90).found);
  CHECK_FALSE(mpso_ref::flyable_reference(w.occ, 3, 3, 4, {1, 1, 0}, {1, 1, 3}, c_almost).found);
}

TEST_CASE("flyable_reference: limits force a detour that respects them") {
  // Goal straight above the start, a pillar beside: the craft must spiral up.
  World w(9, 9, 6);
  for (int z = 0; z < 6; ++z) w.at(5, 4, z) = 1;
  const Cell s{4, 4, 0}, g{4, 4, 5};
  const auto direct = mpso_ref::flyable_reference(w.occ, 9, 9, 6, s, g, {});
  check_path(w, direct, s, g, {});
  CHECK(direct.length == doctest::Approx(5.0));

  RefLimits lim;
  lim.max_climb_deg = 30;
  lim.max_descent_deg = 30;
  lim.max_turn_deg = 60;
  const auto r = mpso_ref::flyable_reference(w.occ, 9, 9, 6, s, g, lim);
  check_path(w, r, s, g, lim);
  CHECK(r.length > 10.0);  // at 30 degrees, 5 up takes at least 10 of path
  for (std::size_t i = 0; i + 1 < r.cells.size(); ++i) {
    const Cell d = diff(r.cells[i], r.cells[i + 1]);
    CHECK(slope_deg(d) <= 30 + 1e-9);
    CHECK(-slope_deg(d) <= 30 + 1e-9);
    if (i > 0) CHECK(turn_deg(diff(r.cells[i - 1], r.cells[i]), d) <= 60 + 1e-9);
  }
}

namespace {

// Fixpoint over (cell, heading) with plain double costs and the segment rule
// called per move: no heuristic, no queue, and headings always kept (the
// reference drops them without a turn limit; this checks that it may).
double bellman_ford(const World& w, const Cell& s, const Cell& g, const RefLimits& lim) {
  const auto prim = mpso_ref::ref_primitives(2);
  const std::size_t P = prim.size(), H = P + 1, cells = w.occ.size();
  auto idx = [&](const Cell& c) { return static_cast<std::size_t>(c[0] + w.X * (c[1] + w.Y * c[2])); };
  auto cell = [&](std::size_t ci) { return Cell{int(ci % w.X), int((ci / w.X) % w.Y), int(ci / (w.X * w.Y))}; };
  std::vector<std::uint8_t> move_free(cells * P);  // once per (cell, move): keeps the passes cheap
  for (std::size_t ci = 0; ci < cells; ++ci)
    for (std::size_t p = 0; p < P; ++p) {
      const Cell c = cell(ci), n{c[0] + prim[p][0], c[1] + prim[p][1], c[2] + prim[p][2]};
      move_free[ci * P + p] = w.free_cell(n) && mpso_ref::ref_segment_free(w.occ, w.X, w.Y, w.Z, c, n) &&
                              move_ok(prim[p], lim);
    }
  std::vector<double> dist(cells * H, std::numeric_limits<double>::infinity());
  dist[idx(s) * H + P] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t ci = 0; ci < cells; ++ci)
      for (std::size_t h = 0; h < H; ++h) {
        const double d0 = dist[ci * H + h];
        if (!std::isfinite(d0)) continue;
        const Cell c = cell(ci);
        for (std::size_t p = 0; p < P; ++p) {
          if (!move_free[ci * P + p] || (h < P && !turn_ok(prim[h], prim[p], lim))) continue;
          double& dn = dist[idx({c[0] + prim[p][0], c[1] + prim[p][1], c[2] + prim[p][2]}) * H + p];
          if (d0 + norm(prim[p]) < dn - 1e-12) {
            dn = d0 + norm(prim[p]);
            changed = true;
          }
        }
      }
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t h = 0; h < H; ++h) best = std::min(best, dist[idx(g) * H + h]);
  return best;
}

void compare_with_bellman_ford(int X, int Y, int Z, int density, double max_turn, int worlds, std::uint32_t seed) {
  auto rnd = [&seed](std::uint32_t n) {
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed % n;
  };
  RefLimits lim;
  lim.max_climb_deg = 40;
  lim.max_descent_deg = 30;
  lim.max_turn_deg = max_turn;
  int found = 0, unfound = 0;
  for (int world = 0; world < worlds; ++world) {
    World w(X, Y, Z);
    for (auto& o : w.occ) o = rnd(100) < std::uint32_t(density) ? 1 : 0;
    const Cell s{0, int(rnd(std::uint32_t(Y))), 0}, g{X - 1, int(rnd(std::uint32_t(Y))), int(rnd(std::uint32_t(Z)))};
    w.at(s[0], s[1], s[2]) = 0;
    w.at(g[0], g[1], g[2]) = 0;
    const double best = bellman_ford(w, s, g, lim);
    const auto r = mpso_ref::flyable_reference(w.occ, w.X, w.Y, w.Z, s, g, lim);
    CHECK(r.found == std::isfinite(best));
    if (r.found && std::isfinite(best)) {
      check_path(w, r, s, g, lim);
      CHECK(r.length == doctest::Approx(best).epsilon(1e-6));
    }
    (r.found ? found : unfound) += 1;
  }
  CHECK(found > 0);
  CHECK(unfound > 0);
}

}  // namespace

TEST_CASE("flyable_reference: shortest and exhaustive against Bellman-Ford, turn limit") {
  compare_with_bellman_ford(5, 4, 3, 25, 75, 12, 987654321u);
}

TEST_CASE("flyable_reference: shortest and exhaustive against Bellman-Ford, no turn limit") {
  compare_with_bellman_ford(8, 8, 4, 30, 0, 12, 24681357u);
}
