#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>

#include "mpso/guide_path.hpp"
#include "mpso/guide_seeder.hpp"
#include "mpso/occupancy_grid.hpp"
#include "mpso/xorshift.hpp"
#include "support/path_validator.hpp"

namespace {

// An odd capacity (rows not byte-aligned) with a smaller extent in use, so
// both the bit addressing and the extent edges are exercised.
using Grid = mpso::OccupancyGrid<13, 11, 9>;
constexpr int kEx = 12, kEy = 10, kEz = 9;
// Rows of three words with the extent ending inside the last one: the
// waves' carries between words and the last word's mask.
using WideGrid = mpso::OccupancyGrid<70, 6, 5>;

// Reference BFS over the same moves, written the plain way: distances in an
// array, a queue of cells, the move rule spelled out per neighbour.
template <class G, int kEx, int kEy, int kEz>
struct Reference {
  static constexpr std::size_t kCells = static_cast<std::size_t>(kEx) * kEy * kEz;
  // 16 bits (the worlds have fewer cells than that): the suite also runs on a
  // 128 KB target (stm32f405), whose heap the doctest registry needs.
  static_assert(kCells < 32768U, "cell indices and distances must fit int16");
  std::int16_t dist[kCells];
  std::int16_t queue[kCells];
  static int at(int x, int y, int z) { return (z * kEy + y) * kEx + x; }

  // A move is allowed when every cell of its bounding box is free.
  static bool move_free(const G& g, const mpso::Cell& c, int dx, int dy, int dz) {
    for (int x = 0; x <= (dx != 0 ? 1 : 0); ++x)
      for (int y = 0; y <= (dy != 0 ? 1 : 0); ++y)
        for (int z = 0; z <= (dz != 0 ? 1 : 0); ++z)
          if (g.blocked(c.x + x * dx, c.y + y * dy, c.z + z * dz)) return false;
    return true;
  }

  // With a `region`, only its cells are entered (a move's box may leave it).
  int distance(const G& g, const mpso::Cell& from, const mpso::Cell& to, bool all_moves,
               const mpso::CellBox* region = nullptr) {
    const auto inside = [region](const mpso::Cell& c) {
      return region == nullptr || (c.x >= region->min.x && c.x <= region->max.x && c.y >= region->min.y &&
                                   c.y <= region->max.y && c.z >= region->min.z && c.z <= region->max.z);
    };
    for (std::int16_t& d : dist) d = -1;
    int head = 0, tail = 0;
    dist[at(from.x, from.y, from.z)] = 0;
    queue[tail++] = static_cast<std::int16_t>(at(from.x, from.y, from.z));
    while (head < tail) {
      const int i = queue[head++];
      const mpso::Cell c{i % kEx, (i / kEx) % kEy, i / (kEx * kEy)};
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int axes = (dx != 0 ? 1 : 0) + (dy != 0 ? 1 : 0) + (dz != 0 ? 1 : 0);
            if (axes == 0 || (!all_moves && axes > 1) || !move_free(g, c, dx, dy, dz)) continue;
            if (!inside(mpso::Cell{c.x + dx, c.y + dy, c.z + dz})) continue;
            const int j = at(c.x + dx, c.y + dy, c.z + dz);
            if (dist[j] >= 0) continue;
            dist[j] = static_cast<std::int16_t>(dist[i] + 1);
            queue[tail++] = static_cast<std::int16_t>(j);
          }
    }
    return dist[at(to.x, to.y, to.z)];
  }
};

template <class G>
void random_world(G& g, mpso::Xorshift32& rng, float density, const mpso::Cell& extent) {
  REQUIRE(g.reset(extent.x, extent.y, extent.z) == mpso::Status::kOk);
  for (int z = 0; z < extent.z; ++z)
    for (int y = 0; y < extent.y; ++y)
      for (int x = 0; x < extent.x; ++x)
        if (rng.uniform() < density) g.set(x, y, z);
}

// A free cell of the extent, drawn at random (bounded: the worlds are at most
// 70 % blocked, so 10,000 draws all landing on obstacles means a broken world).
template <class G>
mpso::Cell random_free_cell(const G& g, mpso::Xorshift32& rng) {
  const mpso::Cell e = g.extent();
  for (int tries = 0; tries < 10000; ++tries) {
    const mpso::Cell c{static_cast<int>(rng.next_u32() % static_cast<std::uint32_t>(e.x)),
                       static_cast<int>(rng.next_u32() % static_cast<std::uint32_t>(e.y)),
                       static_cast<int>(rng.next_u32() % static_cast<std::uint32_t>(e.z))};
    if (!g.blocked(c)) return c;
  }
  FAIL("no free cell found in 10,000 draws");
  return mpso::Cell{0, 0, 0};
}

// A trial's world and ends: random_world() of `density`, then a free start
// and a free goal drawn in it (in that order).
struct Ends {
  mpso::Cell start;
  mpso::Cell goal;
};
template <class G>
Ends random_trial(G& g, mpso::Xorshift32& rng, float density, const mpso::Cell& extent) {
  random_world(g, rng, density, extent);
  const mpso::Cell start = random_free_cell(g, rng);
  return Ends{start, random_free_cell(g, rng)};
}
Ends random_trial(Grid& g, mpso::Xorshift32& rng, float density) { return random_trial(g, rng, density, {kEx, kEy, kEz}); }

// Grows a begun wave to its end. Every layer but the last labels at least
// one new cell, so a wave that is still growing after one call per cell of
// the extent never ends: fail the case instead of hanging the suite.
template <class Wave, class G>
void grow_to_end(Wave& wave, const G& g, const mpso::Cell& start) {
  const mpso::Cell e = g.extent();
  const long cells = static_cast<long>(e.x) * e.y * e.z;
  for (long calls = 0; calls <= cells; ++calls)
    if (!wave.grow(start)) return;
  FAIL("the guide wave was still growing after one layer per cell of the extent");
}

bool free_for_validator(const Grid& g, const mpso::Vec3& a, const mpso::Vec3& b) {
  const int extent[3] = {kEx, kEy, kEz};
  const double pa[3] = {a.x(), a.y(), a.z()}, pb[3] = {b.x(), b.y(), b.z()};
  return mpso_test::brute_force_segment_free([&](int x, int y, int z) { return g.blocked(x, y, z); }, extent, pa, pb);
}

Grid g_grid;
mpso::GuideScratch<Grid> g_scratch;
Reference<Grid, kEx, kEy, kEz> g_reference;
constexpr int kWideEx = 67, kWideEy = 6, kWideEz = 5;
WideGrid g_wide;
mpso::GuideScratch<WideGrid> g_wide_scratch;
Reference<WideGrid, kWideEx, kWideEy, kWideEz> g_wide_reference;

// Cells of the grid's extent labelled in `scratch` outside `box`.
template <class G>
int labels_outside(const G& grid, const mpso::GuideScratch<G>& scratch, const mpso::CellBox& box) {
  const mpso::Cell e = grid.extent();
  int n = 0;
  for (int z = 0; z < e.z; ++z)
    for (int y = 0; y < e.y; ++y)
      for (int x = 0; x < e.x; ++x) {
        const std::size_t i = G::Plane::bit_index(x, y, z);
        const bool in = x >= box.min.x && x <= box.max.x && y >= box.min.y && y <= box.max.y && z >= box.min.z &&
                        z <= box.max.z;
        n += !in && (scratch.low.get(i) || scratch.high.get(i)) ? 1 : 0;
      }
  return n;
}

// A wave of `kind` (0: face moves, 1: all 26) from `goal` grown to `start`,
// against the reference BFS: the start reached exactly when the reference
// reaches it, in as many layers as its distance. The reference's distance,
// -1 when it does not reach the start.
// With a `region` (holding the goal), the same bounded to it: no cell
// outside it labelled, the distances of a BFS kept in it.
template <class G, class Ref>
int wave_against_reference(mpso::GuideWave<G>& wave, const G& grid, mpso::GuideScratch<G>& scratch, Ref& ref,
                           const mpso::Cell& start, const mpso::Cell& goal, int kind,
                           const mpso::CellBox* region = nullptr) {
  const bool all = kind == 1;
  const int expected = ref.distance(grid, goal, start, all, region);
  wave.begin(grid, goal, scratch, all ? mpso::GuideMoves::kAll : mpso::GuideMoves::kFaces, region);
  grow_to_end(wave, grid, start);
  REQUIRE(wave.reached_start() == (expected >= 0));
  if (expected >= 0) CHECK(wave.layers() == static_cast<std::uint32_t>(expected));
  if (region != nullptr) CHECK(labels_outside(grid, scratch, *region) == 0);
  return expected;
}

// A box around `c` reaching 1 to 4 cells out on each side (clipped by the wave).
mpso::CellBox random_region(mpso::Xorshift32& rng, const mpso::Cell& c) {
  const auto reach = [&rng]() { return 1 + static_cast<int>(rng.below(4U)); };
  const int x0 = c.x - reach(), y0 = c.y - reach(), z0 = c.z - reach();
  const int x1 = c.x + reach(), y1 = c.y + reach(), z1 = c.z + reach();
  return mpso::CellBox{{x0, y0, z0}, {x1, y1, z1}};
}

}  // namespace

TEST_CASE("guide wave: distances and reachability match a plain BFS, both kinds of move, in a region or not") {
  mpso::Xorshift32 rng(2026U);
  mpso::Xorshift32 region_rng(7U);
  mpso::GuideWave<Grid> wave;
  int reached = 0, unreached = 0, differ = 0, bounded_short = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [start, goal] = random_trial(g_grid, rng, trial % 3 == 0 ? 0.68F : 0.25F);
    int by_kind[2] = {0, 0};
    for (int kind = 0; kind < 2; ++kind) {
      CAPTURE(trial);
      CAPTURE(kind);
      by_kind[kind] = wave_against_reference(wave, g_grid, g_scratch, g_reference, start, goal, kind);
      // Bounded to a box around the goal (its own generator: the worlds stay as they were).
      const mpso::CellBox region = random_region(region_rng, goal);
      const int bounded = wave_against_reference(wave, g_grid, g_scratch, g_reference, start, goal, kind, &region);
      bounded_short += bounded >= 0 && by_kind[kind] >= 0 && bounded == by_kind[kind] ? 0 : 1;
    }
    // A box-free diagonal move has a face route through its box: same cells reachable.
    CHECK((by_kind[0] >= 0) == (by_kind[1] >= 0));
    if (by_kind[0] >= 0) {
      ++reached;
      CHECK(by_kind[1] <= by_kind[0]);
      differ += by_kind[1] < by_kind[0] ? 1 : 0;
    } else {
      ++unreached;
    }
  }
  // The worlds must cover both outcomes, and diagonal moves must matter, and
  // a region must matter (no route in it, or a longer one) on some trials.
  CHECK(reached > 10);
  CHECK(unreached > 3);
  CHECK(differ > 10);
  CHECK(bounded_short > 10);
}

TEST_CASE("guide wave on rows of three words: distances match a plain BFS, both kinds of move") {
  mpso::Xorshift32 rng(4242U);
  mpso::GuideWave<WideGrid> wave;
  int reached = 0, across_words = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [start, goal] = random_trial(g_wide, rng, trial % 4 == 0 ? 0.55F : 0.2F, {kWideEx, kWideEy, kWideEz});
    across_words += start.x / 32 != goal.x / 32 ? 1 : 0;
    for (int kind = 0; kind < 2; ++kind) {
      CAPTURE(trial);
      CAPTURE(kind);
      if (wave_against_reference(wave, g_wide, g_wide_scratch, g_wide_reference, start, goal, kind) >= 0) ++reached;
      // No label outside the extent: the cells x >= 67 of a row's last word read as free bits.
      std::uint32_t outside = 0U;
      for (int z = 0; z < kWideEz; ++z)
        for (int y = 0; y < kWideEy; ++y) {
          const std::size_t last = WideGrid::Plane::row_word(y, z) + 2U;
          outside |= (g_wide_scratch.low.word(last) | g_wide_scratch.high.word(last)) & ~((1U << (kWideEx - 64)) - 1U);
        }
      CHECK(outside == 0U);
    }
  }
  CHECK(reached > 40);
  CHECK(across_words > 15);
}

TEST_CASE("guide route: turning points give a free path when they fit, and stay inside the capacity") {
  mpso::Xorshift32 rng(77U);
  mpso::GuideWave<Grid> wave;
  int checked = 0, trimmed = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [start, goal] = random_trial(g_grid, rng, 0.3F);
    for (int kind = 0; kind < 2; ++kind) {
      wave.begin(g_grid, goal, g_scratch, kind == 1 ? mpso::GuideMoves::kAll : mpso::GuideMoves::kFaces);
      grow_to_end(wave, g_grid, start);
      mpso::Vec3 turns[32];
      const int m = wave.turning_points(start, goal, turns, 32);
      if (!wave.reached_start()) {
        CHECK(m == -1);
        continue;
      }
      REQUIRE(m >= 0);
      REQUIRE(m < 32);
      // Every leg of start, turns..., goal is free under the independent check.
      mpso::Vec3 prev = mpso::cell_centre(start);
      for (int i = 0; i <= m; ++i) {
        const mpso::Vec3 next = i < m ? turns[i] : mpso::cell_centre(goal);
        CAPTURE(trial);
        CAPTURE(i);
        CHECK(free_for_validator(g_grid, prev, next));
        prev = next;
      }
      ++checked;
      // With less room, exactly `capacity` of the same turns come back, in order.
      if (m >= 3) {
        mpso::Vec3 fewer[2];
        REQUIRE(wave.turning_points(start, goal, fewer, 2) == 2);
        int k = 0;
        for (int i = 0; i < m && k < 2; ++i)
          if (turns[i] == fewer[k]) ++k;
        CHECK(k == 2);
        ++trimmed;
      }
    }
  }
  CHECK(checked > 40);
  CHECK(trimmed > 5);
}

// The cost bound (guide_bound.hpp): from a limit of the start's distance on,
// the same route to the bit as the unbounded wave; below it the start is not
// reached and the wave says it withheld cells; every label lies in
// label_box(); and only a wave that withheld nothing decides reachability.
// The waves share one scratch, some left half grown, so a label the clearing
// forgot would lengthen or cut a later wave against the reference.
TEST_CASE("guide wave with a cost bound: the unbounded route from the distance on, the start unreached below it") {
  mpso::Xorshift32 rng(31U);
  mpso::GuideWave<Grid> wave;
  int same_route = 0, below = 0, decided = 0, tubes_pruned = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [start, goal] = random_trial(g_grid, rng, trial % 3 == 0 ? 0.6F : 0.3F);
    for (int kind = 0; kind < 2; ++kind) {
      CAPTURE(trial);
      CAPTURE(kind);
      const mpso::GuideMoves moves = kind == 1 ? mpso::GuideMoves::kAll : mpso::GuideMoves::kFaces;
      const int d = wave_against_reference(wave, g_grid, g_scratch, g_reference, start, goal, kind);
      mpso::Vec3 free_route[32];
      const int free_m = d >= 0 ? wave.turning_points(start, goal, free_route, 32) : -1;
      const auto h = static_cast<int>(mpso::lower_bound_distance(goal, start, kind == 1));
      for (int limit = h; limit <= (d >= 0 ? d + 3 : h + 40); limit += d >= 0 ? 1 : 8) {
        CAPTURE(limit);
        const mpso::WaveBound bound{start, static_cast<std::uint32_t>(limit)};
        wave.begin(g_grid, goal, g_scratch, moves, nullptr, &bound);
        if (rng.below(4U) == 0U) {  // left half grown: the next wave clears all the scratch
          wave.grow(start);
          wave.begin(g_grid, goal, g_scratch, moves, nullptr, &bound);
        }
        grow_to_end(wave, g_grid, start);
        const mpso::CellBox box = mpso::label_box(bound, goal, kind == 1, Grid::Plane::kWordBits);
        int stray = 0;
        for (int z = 0; z < kEz; ++z)
          for (int y = 0; y < kEy; ++y)
            for (int x = 0; x < kEx; ++x) {
              const std::size_t i = Grid::Plane::bit_index(x, y, z);
              if (!g_scratch.low.get(i) && !g_scratch.high.get(i)) continue;
              const mpso::Cell c{x, y, z};
              const bool in_box = x >= box.min.x && x <= box.max.x && y >= box.min.y && y <= box.max.y &&
                                  z >= box.min.z && z <= box.max.z;
              // The bound is kept by whole row words: some cell of c's word meets it.
              std::uint32_t sum = ~0U;
              for (int wx = x - x % 32; wx < x - x % 32 + 32 && wx < kEx; ++wx) {
                const std::uint32_t via = mpso::lower_bound_distance(goal, c, kind == 1) +
                                          mpso::lower_bound_distance(mpso::Cell{wx, y, z}, start, kind == 1);
                sum = via < sum ? via : sum;
              }
              stray += in_box && sum <= static_cast<std::uint32_t>(limit) ? 0 : 1;
            }
        CHECK(stray == 0);
        CHECK(labels_outside(g_grid, g_scratch, g_scratch.dirty) == 0);
        // The same limit in a tube around the segment: no label outside the
        // box the next wave clears, no route shorter than the distance.
        const mpso::WaveBound tube{start, static_cast<std::uint32_t>(limit), 1 + static_cast<int>(rng.below(3U))};
        wave.begin(g_grid, goal, g_scratch, moves, nullptr, &tube);
        grow_to_end(wave, g_grid, start);
        CHECK(labels_outside(g_grid, g_scratch, g_scratch.dirty) == 0);
        if (wave.reached_start()) CHECK(wave.layers() >= static_cast<std::uint32_t>(d));
        tubes_pruned += wave.pruned() ? 1 : 0;
        wave.begin(g_grid, goal, g_scratch, moves, nullptr, &bound);
        grow_to_end(wave, g_grid, start);
        if (d >= 0 && limit >= d) {
          REQUIRE(wave.reached_start());
          CHECK(wave.layers() == static_cast<std::uint32_t>(d));
          mpso::Vec3 route[32];
          REQUIRE(wave.turning_points(start, goal, route, 32) == free_m);
          bool same = true;
          for (int i = 0; i < free_m; ++i) same = same && route[i] == free_route[i];
          CHECK(same);
          ++same_route;
        } else {
          CHECK_FALSE(wave.reached_start());
          // Unreached by a wave that withheld nothing: the reference finds no route either.
          if (!wave.pruned()) CHECK(d < 0);
          below += d >= 0 ? 1 : 0;
          decided += d < 0 && !wave.pruned() ? 1 : 0;
        }
      }
    }
  }
  CHECK(same_route > 100);
  CHECK(below > 30);
  CHECK(decided > 5);
  CHECK(tubes_pruned > 30);
}

// The seeder's tries (guide_seeder.hpp): bounded waves in a tube, begun
// again with more slack and a wider tube until one reaches the start or
// withheld nothing. Every route is free, nearly all are the unbounded
// wave's, and a goal is given up only when the reference BFS cannot reach it.
TEST_CASE("guide seeder: bounded tries give free routes, mostly the unbounded wave's, no_path only when true") {
  mpso::Xorshift32 rng(5U);
  mpso::GuideWave<Grid> wave;
  mpso::GuideSeeder<Grid, 32> seeder;
  seeder.reset(&g_scratch);
  seeder.bound_small_worlds(true);  // the world is small: bound it all the same
  int routes = 0, same = 0, unreachable = 0, retried = 0;
  for (int trial = 0; trial < 120; ++trial) {
    // Ends at most 2 cells apart on each axis: a tube and a bound that cut
    // the world, so that some first tries fall short.
    random_world(g_grid, rng, trial % 4 == 0 ? 0.62F : 0.35F, {kEx, kEy, kEz});
    const mpso::Cell start = random_free_cell(g_grid, rng);
    mpso::Cell goal = start;
    for (int draw = 0; draw < 100 && goal == start; ++draw) {
      const mpso::Cell c{start.x - 2 + static_cast<int>(rng.below(5U)), start.y - 2 + static_cast<int>(rng.below(5U)),
                         start.z - 2 + static_cast<int>(rng.below(5U))};
      if (c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < kEx && c.y < kEy && c.z < kEz && !g_grid.blocked(c)) goal = c;
    }
    if (goal == start) continue;
    for (int pass = 0; pass < 2; ++pass) {
      CAPTURE(trial);
      CAPTURE(pass);
      const int d = wave_against_reference(wave, g_grid, g_scratch, g_reference, start, goal, pass);
      mpso::Vec3 free_route[32];
      const int free_m = d >= 0 ? wave.turning_points(start, goal, free_route, 32) : -1;
      seeder.begin(g_grid, goal, start, pass);
      mpso::Vec3 route[32];
      const int m = seeder.take_route(start, goal, route);
      CHECK(seeder.proven_unreachable() == (d < 0));
      retried += seeder.tries() > 1 ? 1 : 0;
      if (d < 0) {
        CHECK(m == -1);
        ++unreachable;
        continue;
      }
      REQUIRE(m >= 0);
      mpso::Vec3 prev = mpso::cell_centre(start);
      for (int i = 0; i <= m; ++i) {
        const mpso::Vec3 next = i < m ? route[i] : mpso::cell_centre(goal);
        CHECK(free_for_validator(g_grid, prev, next));
        prev = next;
      }
      bool equal = m == free_m;
      for (int i = 0; equal && i < m; ++i) equal = route[i] == free_route[i];
      ++routes;
      same += equal ? 1 : 0;
    }
    seeder.reset(&g_scratch);  // forgets the proof for the next trial
  }
  // The tube may keep a route from the unbounded wave's; on these worlds it
  // seldom does (the traced route keeps near the segment).
  CHECK(routes > 80);
  CHECK(same * 10 >= routes * 9);
  CHECK(unreachable > 10);
  CHECK(retried > 10);
}
