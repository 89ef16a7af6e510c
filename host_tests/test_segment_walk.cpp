// The lean segment walk (segment_walk.hpp) against the walk it replaced
// (support/reference_segment_walk.hpp): the same count for every input,
// stop_after included, on grids of every row layout and on the longest spans;
// where both ends are inside, also against the exact rational count.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>

#include "mpso/occupancy_grid.hpp"
#include "mpso/segment.hpp"
#include "mpso/xorshift.hpp"
#include "support/counting_grid.hpp"
#include "support/lattice_point_text.hpp"
#include "support/path_validator.hpp"
#include "support/reference_segment_walk.hpp"
#include "support/segment_world.hpp"

namespace {

namespace reference = mpso_test::reference;
using mpso_test::g_segment_world;


using Grid13 = mpso::OccupancyGrid<13, 11, 9>;    // odd capacity, one word per row
using Grid70 = mpso::OccupancyGrid<70, 3, 5>;     // three words per row
using Grid200 = mpso::OccupancyGrid<200, 200, 2>; // two long axes: products of two spans past 2^31
using GridLong = mpso::OccupancyGrid<8192, 2, 2>; // the largest capacity the core accepts on an axis

Grid13 g_grid13;
Grid70 g_grid70;
Grid200 g_grid200;
GridLong g_grid_long;

// The hardening tests' counting wrapper has no plane(): count_blocked_cells()
// reads a grid through it by blocked(), the other path of the walk.
template <class G>
using PlanelessGrid = mpso_test::CountingGrid<G>;

static_assert(mpso::detail::HasPlane<Grid13>::value, "OccupancyGrid is read through its plane");
static_assert(!mpso::detail::HasPlane<PlanelessGrid<Grid13>>::value, "a grid without plane() is read by blocked()");

template <class G>
void random_extent_world(G& g, mpso::Xorshift32& rng) {
  const mpso::Cell cap{G::kCapacityX, G::kCapacityY, G::kCapacityZ};
  const auto pick = [&rng](int c) {
    return c - static_cast<int>(rng.below(static_cast<std::uint32_t>(c < 4 ? c : 4)));
  };
  // Half the worlds use the whole capacity, the others a smaller extent (whose
  // outside cells have clear bits in the plane and must still read as blocked).
  const bool full = rng.below(2U) == 0U;
  const mpso::Cell e{full ? cap.x : pick(cap.x), full ? cap.y : pick(cap.y), full ? cap.z : pick(cap.z)};
  REQUIRE(g.reset(e.x, e.y, e.z) == mpso::Status::kOk);
  const std::uint32_t percent = 3U + rng.below(25U);
  for (int z = 0; z < e.z; ++z)
    for (int y = 0; y < e.y; ++y)
      for (int x = 0; x < e.x; ++x)
        if (rng.below(100U) < percent) g.set(x, y, z);
}

// A lattice coordinate for an axis of extent e: mostly inside, sometimes on or
// beyond the volume's faces, now and then far out (down to INT32_MIN).
std::int32_t walk_coord(mpso::Xorshift32& rng, int e) {
  const auto cells = static_cast<std::uint32_t>(e);
  const std::uint32_t mode = rng.below(32U);
  if (mode < 2U)  // anywhere near the volume, on both sides of its faces
    return static_cast<std::int32_t>(rng.below(256U * cells + 600U)) - 428;
  if (mode < 8U)  // cell centres
    return 256 * static_cast<std::int32_t>(rng.below(cells));
  if (mode < 14U)  // faces, edges, corners (-128 is the volume's own face)
    return 256 * static_cast<std::int32_t>(rng.below(cells + 1U)) - 128;
  if (mode == 14U) {  // far out or extreme
    const std::int32_t far[] = {INT32_MIN, INT32_MIN + 127, INT32_MIN + 128, -1000000, 8192 * 256, INT32_MAX - 127,
                                INT32_MAX - 128, INT32_MAX};
    return far[rng.below(8U)];
  }
  return static_cast<std::int32_t>(rng.below(256U * cells - 1U)) - 127;  // anywhere strictly inside
}

std::uint32_t random_stop_after(mpso::Xorshift32& rng) {
  switch (rng.below(6U)) {
    case 0: return 0U;
    case 1: return 1U;
    case 2: return 2U + rng.below(3U);
    case 3: return 1U + rng.below(40U);
    case 4: return 1024U;  // kMaxBlockedPerSegment, the planner's cap
    default: return UINT32_MAX;
  }
}

// Exact number of blocked cells the closed segment meets (ends strictly inside).
template <class G>
std::uint32_t brute_count(const G& g, const mpso::LatticePoint& a, const mpso::LatticePoint& b) {
  const std::int64_t p0[3] = {std::int64_t{a.x} + 128, std::int64_t{a.y} + 128, std::int64_t{a.z} + 128};
  const std::int64_t p1[3] = {std::int64_t{b.x} + 128, std::int64_t{b.y} + 128, std::int64_t{b.z} + 128};
  std::int64_t lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    lo[i] = (p0[i] < p1[i] ? p0[i] : p1[i]) / 256 - 1;
    hi[i] = (p0[i] < p1[i] ? p1[i] : p0[i]) / 256;
    if (lo[i] < 0) lo[i] = 0;
  }
  std::uint32_t n = 0U;
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
        const std::int64_t c[3] = {x, y, z};
        if (g.blocked(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)) &&
            mpso_test::segment_meets_cell(p0, p1, c))
          ++n;
      }
  return n;
}

template <class G>
bool inside(const G& g, const mpso::LatticePoint& p) {
  const mpso::Cell e = g.extent();
  const std::int64_t u[3] = {std::int64_t{p.x} + 128, std::int64_t{p.y} + 128, std::int64_t{p.z} + 128};
  const std::int64_t ext[3] = {e.x, e.y, e.z};
  for (int i = 0; i < 3; ++i)
    if (u[i] <= 0 || u[i] >= 256 * ext[i]) return false;
  return true;
}

struct WalkTally {
  int segments = 0;
  int outside = 0;
  int capped = 0;       // the count stopped at stop_after >= 1
  int several = 0;      // two or more blocked cells counted
  int brute_checked = 0;
};

// One segment: the new walk (through the plane and through blocked()) equals
// the reference for `stop_after`; point_free equals the old one; with
// `brute`, the uncapped count equals the exact rational count. False on a
// mismatch (after reporting it), so that a loop can stop at the first.
template <class G>
bool same_as_reference(const G& g, const mpso::LatticePoint& a, const mpso::LatticePoint& b,
                       std::uint32_t stop_after, bool brute, WalkTally& tally) {
  const PlanelessGrid<G> planeless(g);
  const std::uint32_t want = reference::count_blocked_cells(g, a, b, stop_after);
  const std::uint32_t got = mpso::count_blocked_cells(g, a, b, stop_after);
  const std::uint32_t got_planeless = mpso::count_blocked_cells(planeless, a, b, stop_after);
  const bool point_ok = mpso::point_free(g, a) == reference::point_free(g, a);
  std::uint32_t exact = 0U, counted = 0U;
  const bool in = inside(g, a) && inside(g, b);
  if (brute && in) {
    exact = brute_count(g, a, b);
    counted = mpso::count_blocked_cells(g, a, b, UINT32_MAX);
    ++tally.brute_checked;
  }
  ++tally.segments;
  if (!in) ++tally.outside;
  if (in && stop_after >= 1U && want == stop_after && reference::count_blocked_cells(g, a, b, UINT32_MAX) > stop_after)
    ++tally.capped;
  if (in && want >= 2U) ++tally.several;
  if (got == want && got_planeless == want && point_ok && exact == counted) return true;
  CAPTURE(a);
  CAPTURE(b);
  CAPTURE(stop_after);
  CAPTURE(g.extent().x);
  CAPTURE(g.extent().y);
  CAPTURE(g.extent().z);
  CHECK(got == want);
  CHECK(got_planeless == want);
  CHECK(point_ok);
  CHECK(exact == counted);
  return false;
}

void report(const std::string& what, const WalkTally& t) {
  MESSAGE(what << ": " << t.segments << " segments, " << t.outside << " with an end outside, " << t.capped
               << " capped by stop_after, " << t.several << " with 2+ blocked cells, " << t.brute_checked
               << " against the exact count");
}

template <class G>
WalkTally differential(G& g, std::uint32_t seed, int count, int brute_every) {
  mpso::Xorshift32 rng(seed);
  WalkTally tally;
  for (int i = 0; i < count; ++i) {
    if (i % 100 == 0) random_extent_world(g, rng);
    const mpso::Cell e = g.extent();
    const int ext[3] = {e.x, e.y, e.z};
    std::int32_t pa[3], pb[3];
    for (int k = 0; k < 3; ++k) {
      pa[k] = walk_coord(rng, ext[k]);
      pb[k] = walk_coord(rng, ext[k]);
    }
    const std::uint32_t share = rng.below(4U);  // axis-aligned and planar segments, and points
    if (share >= 2U) {
      const std::uint32_t k = rng.below(3U);
      pb[k] = pa[k];
      if (share == 3U) pb[(k + 1U) % 3U] = pa[(k + 1U) % 3U];
      if (share == 3U && rng.below(8U) == 0U) pb[(k + 2U) % 3U] = pa[(k + 2U) % 3U];
    }
    const mpso::LatticePoint a{pa[0], pa[1], pa[2]}, b{pb[0], pb[1], pb[2]};
    if (!same_as_reference(g, a, b, random_stop_after(rng), brute_every > 0 && i % brute_every == 0, tally)) break;
  }
  return tally;
}

}  // namespace

TEST_CASE("the lean walk equals the reference walk on random segments, stop_after included") {
  const WalkTally t13 = differential(g_grid13, 11U, 12000, 3);
  const WalkTally t70 = differential(g_grid70, 12U, 12000, 3);
  const WalkTally t12 = differential(g_segment_world, 13U, 6000, 3);
  report("13x11x9", t13);
  report("70x3x5", t70);
  report("12x10x8", t12);
  for (const WalkTally& t : {t13, t70, t12}) {
    CHECK(t.segments > 0);
    // Every branch is exercised: outside ends, capped counts, several cells, brute force.
    CHECK(t.outside > t.segments / 20);
    CHECK(t.capped > t.segments / 50);
    CHECK(t.several > t.segments / 20);
    CHECK(t.brute_checked > t.segments / 10);
  }
}

TEST_CASE("the lean walk equals the reference on long segments and on the largest capacity of an axis") {
  const WalkTally t200 = differential(g_grid200, 21U, 1500, 25);
  const WalkTally tlong = differential(g_grid_long, 22U, 3000, 10);
  report("200x200x2", t200);
  report("8192x2x2", tlong);
  CHECK(t200.several > t200.segments / 20);
  CHECK(tlong.several > tlong.segments / 20);
  CHECK(t200.brute_checked > 20);
  CHECK(tlong.brute_checked > 50);
}

TEST_CASE("the int32 clock is exact where products of two spans pass 2^31") {
  // Two long spans and a short third. The clock's differences stay below
  // 256 max(span) (segment_walk.hpp), although the products of two spans, the
  // naive bound, pass 2^31 from spans of 46341 on: spans around 2^15 and
  // 46341 and up to the 51,000 this grid allows, start points anywhere
  // inside (a quarter on a cell boundary), directions of every sign.
  mpso::Xorshift32 rng(31U);
  REQUIRE(g_grid200.reset(200, 200, 2) == mpso::Status::kOk);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x)
        if (rng.below(100U) < 6U) g_grid200.set(x, y, z);
  const std::int32_t kLimit = 200 * 256 - 128;  // coordinates are in (-128, kLimit)
  WalkTally tally;
  int past_products = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto long_span = [&rng]() {
      const std::int32_t around[] = {32767, 32768, 46340, 46341, 46342, 50000, 51000};
      const std::uint32_t k = rng.below(8U);
      if (k == 7U) return static_cast<std::int32_t>(rng.below(51000U));
      return around[k] + static_cast<std::int32_t>(rng.below(5U)) - 2;
    };
    std::int32_t span[3] = {long_span(), long_span(), static_cast<std::int32_t>(rng.below(511U))};
    const std::int32_t lim[3] = {kLimit, kLimit, 2 * 256 - 128};
    std::int32_t pa[3], pb[3];
    for (int k = 0; k < 3; ++k) {
      if (span[k] > lim[k] + 126) span[k] = lim[k] + 126;
      const auto room = static_cast<std::uint32_t>(lim[k] + 127 - span[k]);  // start in [-127, lim - span)
      pa[k] = static_cast<std::int32_t>(rng.below(room)) - 127;
      pb[k] = pa[k] + span[k];
      if (rng.below(2U) == 0U) {
        const std::int32_t t = pa[k];
        pa[k] = pb[k];
        pb[k] = t;
      }
      if (rng.below(12U) == 0U) {  // start on a cell boundary where the span allows it
        const std::int32_t shift = 128 - ((pa[k] % 256) + 256) % 256;
        const std::int32_t lo = pa[k] < pb[k] ? pa[k] : pb[k];
        const std::int32_t hi = pa[k] < pb[k] ? pb[k] : pa[k];
        if (lo + shift > -128 && hi + shift < lim[k]) {
          pa[k] += shift;
          pb[k] += shift;
        }
      }
    }
    const mpso::LatticePoint a{pa[0], pa[1], pa[2]}, b{pb[0], pb[1], pb[2]};
    REQUIRE(inside(g_grid200, a));
    REQUIRE(inside(g_grid200, b));
    if (std::int64_t{span[0]} * span[1] >= (std::int64_t{1} << 31)) ++past_products;
    if (!same_as_reference(g_grid200, a, b, random_stop_after(rng), i % 40 == 0, tally)) break;
  }
  MESSAGE(past_products << " of " << tally.segments << " segments with span products past 2^31");
  CHECK(past_products > 500);
  CHECK(tally.several > tally.segments / 10);
}

#if UINTPTR_MAX > 0xFFFFFFFFU
// 8192 x 8192 cells (8 MB of bits: 64-bit hosts only): spans up to 2^21 - 2 on
// two axes, where the clock's differences come closest to their 2^29 bound.
mpso::OccupancyGrid<8192, 8192, 1> g_grid_max;

TEST_CASE("the lean walk equals the reference on the largest spans (8192 x 8192)") {
  mpso::Xorshift32 rng(51U);
  REQUIRE(g_grid_max.reset(8192, 8192, 1) == mpso::Status::kOk);
  for (int k = 0; k < 200000; ++k)
    g_grid_max.set(static_cast<int>(rng.below(8192U)), static_cast<int>(rng.below(8192U)), 0);
  for (int k = 0; k < 200; ++k) {  // some walls, so that long segments meet several cells
    const int x = static_cast<int>(rng.below(8192U)), y = static_cast<int>(rng.below(8192U));
    const int w = 1 + static_cast<int>(rng.below(64U)), h = 1 + static_cast<int>(rng.below(64U));
    g_grid_max.fill_box({{x, y, 0}, {x + w, y + h, 0}});
  }
  const std::int32_t kMax = 8192 * 256 - 129;  // the last lattice point inside
  WalkTally tally;
  for (int i = 0; i < 300; ++i) {
    const auto end = [&rng, kMax](bool high) {  // near a corner of the volume
      const auto r = static_cast<std::int32_t>(rng.below(3000U));
      return high ? kMax - r : -127 + r;
    };
    const bool fx = rng.below(2U) == 0U, fy = rng.below(2U) == 0U;
    mpso::LatticePoint a{end(fx), end(fy), static_cast<std::int32_t>(rng.below(255U)) - 127};
    mpso::LatticePoint b{end(!fx), end(!fy), static_cast<std::int32_t>(rng.below(255U)) - 127};
    if (i % 10 == 0) {  // equal or nearly equal spans on x and y: edge events all the way
      const std::int32_t sx = b.x > a.x ? b.x - a.x : a.x - b.x;
      const std::int32_t sy = (fy ? -1 : 1) * (sx + static_cast<std::int32_t>(rng.below(3U)) - 1);
      if (a.y + sy >= -127 && a.y + sy <= kMax) b.y = a.y + sy;
    }
    if (!same_as_reference(g_grid_max, a, b, random_stop_after(rng), false, tally)) break;
  }
  report("8192x8192x1", tally);
  CHECK(tally.segments == 300);
  CHECK(tally.several > 100);
}
#endif

TEST_CASE("runs along x read multi-word rows exactly (axis-aligned segments, faces and edges)") {
  mpso::Xorshift32 rng(41U);
  WalkTally tally;
  for (int i = 0; i < 4000; ++i) {
    if (i % 200 == 0) random_extent_world(g_grid70, rng);
    const mpso::Cell e = g_grid70.extent();
    // y and z on a centre, a face or anywhere; x from anywhere to anywhere.
    const std::int32_t y = walk_coord(rng, e.y), z = walk_coord(rng, e.z);
    const mpso::LatticePoint a{walk_coord(rng, e.x), y, z}, b{walk_coord(rng, e.x), y, z};
    if (!same_as_reference(g_grid70, a, b, random_stop_after(rng), i % 4 == 0, tally)) break;
  }
  CHECK(tally.several > tally.segments / 10);
}
