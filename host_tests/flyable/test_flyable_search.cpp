// The limit-aware lattice search (flyable_search.hpp) and the planner's use
// of it, judged by the exhaustive reference of support/flyable_reference.hpp
// (no core code) on small random worlds: the same existence answer on the
// same lattice, routes within the limits by double atan2/acos, kNotFlyable
// only where the reference proves that no path exists, kFlyableUndecided
// where the lattice or the store cannot decide. Host only: the reference
// needs the heap.
#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso/mpso.hpp"
#include "support/flight_check.hpp"
#include "support/flyable_reference.hpp"

namespace {

constexpr int kEdge = 12;
using Grid = mpso::OccupancyGrid<kEdge, kEdge, kEdge>;
using Planner = mpso::Planner<Grid, 10, 64>;
using Scratch = mpso::FlyableScratch<kEdge * kEdge * kEdge * 60, kEdge * kEdge * kEdge>;
using CompactScratch = mpso::FlyableScratch<kEdge * kEdge * kEdge * 60, kEdge * kEdge * kEdge, 578, 4096,
                                            mpso::FlyableCosts::kCompact>;

Grid g_grid;
Planner::Scratch g_guide;
Scratch g_fly;
Planner g_planner;

struct Limits {
  float climb, descent, turn;
};
// 40/30/75 (a multicopter), gentler sets, one below the 5x5x5 block's
// gentlest climb (K = 3) and one with no turn limit. None is an angle that
// lattice moves meet exactly (45 or 60 degrees): the core refuses an angle
// within 2^-16 of its limit (flight_limits.hpp), the reference accepts it.
constexpr Limits kLimitSets[] = {{40, 30, 75}, {30, 30, 58}, {25, 20, 44}, {44, 44, 100}, {15, 15, 75}, {35, 35, 0}};

struct World {
  std::vector<std::uint8_t> occ;
  mpso::Cell start{0, 0, 0}, goal{0, 0, 0};
};

// Random boxes; with `slab`, also a floor of two cells across the grid
// with a few small holes, the start below it and the goal above: through a
// one-cell hole no climb within 40 degrees passes, through a wider one some
// do, so both answers are common.
World random_world(mpso::Xorshift32& rng, int boxes, bool slab = false) {
  World w;
  REQUIRE(g_grid.reset(kEdge, kEdge, kEdge) == mpso::Status::kOk);
  w.occ.assign(kEdge * kEdge * kEdge, 0);
  const auto pick = [&rng](int n) { return static_cast<int>(rng.below(static_cast<std::uint32_t>(n))); };
  const auto mark = [&w](int x, int y, int z, bool on) {
    w.occ[static_cast<std::size_t>(x + kEdge * (y + kEdge * z))] = on ? 1 : 0;
    g_grid.set(x, y, z, on);
  };
  if (slab) {
    for (int z = 5; z <= 6; ++z)
      for (int y = 0; y < kEdge; ++y)
        for (int x = 0; x < kEdge; ++x) mark(x, y, z, true);
    for (int h = 1 + pick(3); h > 0; --h) {
      const int size = 1 + pick(3), hx = pick(kEdge - size), hy = pick(kEdge - size);
      for (int z = 5; z <= 6; ++z)
        for (int y = hy; y < hy + size; ++y)
          for (int x = hx; x < hx + size; ++x) mark(x, y, z, false);
    }
  }
  for (int b = 0; b < boxes; ++b) {
    const int lo_x = pick(kEdge), lo_y = pick(kEdge), lo_z = pick(kEdge);
    const int hi_x = lo_x + pick(5), hi_y = lo_y + pick(5), hi_z = lo_z + pick(8);
    for (int z = lo_z; z <= hi_z && z < kEdge; ++z)
      for (int y = lo_y; y <= hi_y && y < kEdge; ++y)
        for (int x = lo_x; x <= hi_x && x < kEdge; ++x) {
          w.occ[static_cast<std::size_t>(x + kEdge * (y + kEdge * z))] = 1;
          g_grid.set(x, y, z);
        }
  }
  do {
    w.start = mpso::Cell{pick(kEdge), pick(kEdge), slab ? pick(5) : pick(kEdge)};
    w.goal = mpso::Cell{pick(kEdge), pick(kEdge), slab ? 7 + pick(5) : pick(kEdge)};
  } while (g_grid.blocked(w.start) || g_grid.blocked(w.goal) || w.start == w.goal);
  return w;
}

mpso_ref::RefResult reference(const World& w, const Limits& l) {
  return mpso_ref::flyable_reference(w.occ, kEdge, kEdge, kEdge, {w.start.x, w.start.y, w.start.z},
                                     {w.goal.x, w.goal.y, w.goal.z}, {l.climb, l.descent, l.turn}, 2);
}

mpso::Params limited(const Limits& l) {
  mpso::Params p = mpso::tuned_preset();
  p.max_climb_deg = l.climb;
  p.max_descent_deg = l.descent;
  p.max_turn_deg = l.turn;
  return p;
}

// One trial of a loop against the reference: its limits (the first `sets` of
// kLimitSets in turn), its world (every third a slab with two boxes, the
// others `boxes` + trial % `spread` boxes) and the reference's answer.
struct Trial {
  Limits limits;
  World world;
  mpso_ref::RefResult ref;
};

Trial make_trial(mpso::Xorshift32& rng, int trial, int sets, int boxes, int spread) {
  const bool slab = trial % 3 == 2;
  Trial t{kLimitSets[trial % sets], random_world(rng, slab ? 2 : boxes + trial % spread, slab), {}};
  t.ref = reference(t.world, t.limits);
  return t;
}

// The planner's path: every segment free by the reference's exact test, every limit kept (double angles).
std::string planner_path_fault(const World& w, const Limits& l) {
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < g_planner.best_point_count(); ++i) {
    const mpso::Vec3 p = g_planner.best_point(i);
    pts.push_back({p.x(), p.y(), p.z()});
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    // Waypoints are on the 1/256 lattice, not cell centres: check them on the
    // lattice scaled to integers by the reference's own cube test.
    std::array<int, 3> a{}, b{};
    bool centres = true;
    for (int k = 0; k < 3; ++k) {
      a[static_cast<std::size_t>(k)] = static_cast<int>(pts[i][static_cast<std::size_t>(k)]);
      b[static_cast<std::size_t>(k)] = static_cast<int>(pts[i + 1][static_cast<std::size_t>(k)]);
      centres = centres && a[static_cast<std::size_t>(k)] == pts[i][static_cast<std::size_t>(k)] &&
                b[static_cast<std::size_t>(k)] == pts[i + 1][static_cast<std::size_t>(k)];
    }
    if (centres && !mpso_ref::ref_segment_free(w.occ, kEdge, kEdge, kEdge, a, b)) return "segment blocked";
  }
  return mpso_test::check_flight_limits(mpso_test::flight_angles(pts.data(), pts.size()), l.climb, l.descent, l.turn);
}

}  // namespace

namespace {
// The direct search (as planned), and the pass at once with wide and with
// compact costs: the same answers.
void check_against_reference(mpso::FlyableStore& store, std::uint32_t direct) {
  mpso::Xorshift32 rng(2026U);
  int found = 0, proven_none = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const auto [l, w, ref] = make_trial(rng, trial, 6, 6, 10);
    CAPTURE(trial);
    mpso::FlyableSearch<Grid> search;
    search.begin(g_grid, w.start, w.goal, mpso::FlightLimits(l.climb, l.descent, l.turn), store, direct);
    std::uint32_t units = 0;
    while (search.step()) REQUIRE(++units < 50U * kEdge * kEdge * kEdge * 60U);
    REQUIRE_FALSE(search.over_capacity());
    if (search.lattice().half() != 2) {
      // A 15-degree limit takes the 7x7x7 block: a finer lattice than the
      // reference's 5x5x5, so a path of the reference's is one of ours.
      if (ref.found) CHECK(search.found());
      continue;
    }
    CHECK(search.found() == ref.found);
    if (!search.found()) {
      CHECK(search.exhausted());
      CHECK(search.decides());
      ++proven_none;
      continue;
    }
    ++found;
    // The route's points, start and goal added, within the limits and free.
    std::vector<std::array<double, 3>> pts{{double(w.start.x), double(w.start.y), double(w.start.z)}};
    std::vector<mpso::Vec3> turns(64);
    const int m = search.route(64, [&turns](int k, const mpso::Vec3& p) { turns[static_cast<std::size_t>(k)] = p; });
    REQUIRE(m <= 64);
    for (int k = 0; k < m; ++k) pts.push_back({turns[k].x(), turns[k].y(), turns[k].z()});
    pts.push_back({double(w.goal.x), double(w.goal.y), double(w.goal.z)});
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      std::array<int, 3> a{}, b{};
      for (std::size_t k = 0; k < 3; ++k) {
        a[k] = static_cast<int>(pts[i][k]);
        b[k] = static_cast<int>(pts[i + 1][k]);
      }
      CHECK(mpso_ref::ref_segment_free(w.occ, kEdge, kEdge, kEdge, a, b));
      length += std::hypot(pts[i + 1][0] - pts[i][0], std::hypot(pts[i + 1][1] - pts[i][1], pts[i + 1][2] - pts[i][2]));
    }
    const std::string why =
        mpso_test::check_flight_limits(mpso_test::flight_angles(pts.data(), pts.size()), l.climb, l.descent, l.turn);
    CAPTURE(why);
    CHECK(why.empty());
    // Weighted A* and then shortened: never past the weight times the optimum.
    CHECK(length <= static_cast<double>(mpso::FlyableSearch<Grid>::kWeight) * ref.length + 1.0);
  }
  // The worlds make both answers common, so neither half of the check is idle.
  CHECK(found >= 30);
  CHECK(proven_none >= 10);
}
}  // namespace

TEST_CASE("flyable search: the same existence answer as the exhaustive reference, routes within the limits") {
  static CompactScratch compact;
  SUBCASE("direct search first") { check_against_reference(*g_fly.get(), mpso::FlyableSearch<Grid>::kDirectExpansions); }
  SUBCASE("the pass at once, wide costs") { check_against_reference(*g_fly.get(), 0U); }
  SUBCASE("the pass at once, compact costs") { check_against_reference(*compact.get(), 0U); }
}

TEST_CASE("flyable search: the planner answers ok exactly where the reference finds a path, not_flyable where none exists") {
  mpso::Xorshift32 rng(77U);
  int ok = 0, not_flyable = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [l, w, ref] = make_trial(rng, trial, 4, 8, 8);
    CAPTURE(trial);
    const mpso::Status st = g_planner.plan(g_grid, w.start, w.goal, limited(l), 1U, &g_guide, g_fly.get());
    if (ref.found) {
      REQUIRE(st == mpso::Status::kOk);
      const std::string why = planner_path_fault(w, l);
      CAPTURE(why);
      CHECK(why.empty());
      CHECK(g_planner.best_cost().length <= ref.length + 1e-3);
      ++ok;
    } else {
      // Unreachable even without limits is proven by the guide wave first.
      CHECK((st == mpso::Status::kNotFlyable || st == mpso::Status::kUnreachable));
      ++not_flyable;
    }
  }
  CHECK(ok >= 20);
  CHECK(not_flyable >= 5);
}

TEST_CASE("flyable search: a goal above a vertical shaft is proven not flyable by the turn-free pass alone") {
  REQUIRE(g_grid.reset(kEdge, kEdge, kEdge) == mpso::Status::kOk);
  g_grid.fill_box(mpso::CellBox{{0, 0, 4}, {kEdge - 1, kEdge - 1, 8}});
  for (int z = 4; z <= 8; ++z) g_grid.set(mpso::Cell{6, 6, z}, false);
  const mpso::Cell s{6, 6, 1}, d{6, 6, 10};
  const Limits l{40, 30, 75};
  const mpso::Status st = g_planner.plan(g_grid, s, d, limited(l), 1U, &g_guide, g_fly.get());
  CHECK(st == mpso::Status::kNotFlyable);
  CHECK(std::string(mpso::status_name(st)) == "not_flyable");
  // The direct search gave up after its budget; then the pass reached only
  // the cells above the slab, and no state was expanded after it.
  CHECK(g_planner.flyable_search().expanded() == mpso::FlyableSearch<Grid>::kDirectExpansions);
  CHECK(g_planner.flyable_search().relaxed() <= static_cast<std::uint32_t>(kEdge * kEdge * 4));
  // Without the store the same search cannot prove it.
  CHECK(g_planner.plan(g_grid, s, d, limited(l), 1U, &g_guide) == mpso::Status::kFlyableUndecided);
}

TEST_CASE("flyable search: limits gentler than the lattice can climb, and a store too small, decide nothing") {
  REQUIRE(g_grid.reset(kEdge, kEdge, kEdge) == mpso::Status::kOk);
  const mpso::Cell s{0, 0, 0}, d{0, 0, 11};
  // 5 degrees: no move of the 9x9x9 block climbs that gently (10.02 is the
  // gentlest): the lattice exhausts, and that proves nothing.
  mpso::FlyableSearch<Grid> search;
  search.begin(g_grid, s, d, mpso::FlightLimits(5.0F, 5.0F, 0.0F), *g_fly.get());
  while (search.step()) {
  }
  CHECK(search.lattice().half() == 4);
  CHECK(search.exhausted());
  CHECK_FALSE(search.decides());
  // The planner then never claims kNotFlyable.
  const mpso::Status gentle = g_planner.plan(g_grid, s, d, limited({5, 5, 0}), 1U, &g_guide, g_fly.get());
  CHECK((gentle == mpso::Status::kOk || gentle == mpso::Status::kFlyableUndecided));
  // 12 degrees takes the 9x9x9 block too (10.02 climbs within it); 15 the 7x7x7 (13.26).
  search.begin(g_grid, s, d, mpso::FlightLimits(12.0F, 12.0F, 0.0F), *g_fly.get());
  CHECK(search.lattice().half() == 4);
  CHECK(search.decides());
  search.begin(g_grid, s, d, mpso::FlightLimits(15.0F, 40.0F, 0.0F), *g_fly.get());
  CHECK(search.lattice().half() == 3);
  search.begin(g_grid, s, d, mpso::FlightLimits(40.0F, 30.0F, 10.0F), *g_fly.get());
  CHECK(search.lattice().half() == 3);  // a 10-degree turn limit: the 5x5x5 block turns by 15.79 at the finest
  CHECK(search.decides());
  search.begin(g_grid, s, d, mpso::FlightLimits(40.0F, 30.0F, 2.0F), *g_fly.get());
  CHECK(search.lattice().half() == 4);
  CHECK_FALSE(search.decides());  // 2 degrees: no block turns that finely
  search.begin(g_grid, s, d, mpso::FlightLimits(40.0F, 30.0F, 75.0F), *g_fly.get());
  CHECK(search.lattice().half() == 2);
  CHECK(search.lattice().size() == 52);  // of the 98: 16 level, 20 climbing within 40, 16 descending within 30
  // A store of 4 states runs out at the first expansion: over capacity, no answer.
  static mpso::FlyableScratch<4, kEdge * kEdge * kEdge> tiny;
  search.begin(g_grid, mpso::Cell{0, 0, 2}, mpso::Cell{11, 11, 9}, mpso::FlightLimits(40.0F, 30.0F, 75.0F),
               *tiny.get());
  while (search.step()) {
  }
  CHECK(search.over_capacity());
  CHECK_FALSE(search.found());
  CHECK_FALSE(search.exhausted());
  // A store for the 5x5x5 block's 98 moves (small targets) refuses a lattice
  // that needs the 7x7x7 block (a 15-degree climb; steep descents: over 98 moves): over capacity.
  static mpso::FlyableScratch<4096, kEdge * kEdge * kEdge, 98, 1024> small;
  search.begin(g_grid, mpso::Cell{0, 0, 2}, mpso::Cell{11, 11, 9}, mpso::FlightLimits(15.0F, 80.0F, 0.0F), *small.get());
  CHECK(search.over_capacity());
  search.begin(g_grid, mpso::Cell{0, 0, 2}, mpso::Cell{11, 11, 9}, mpso::FlightLimits(40.0F, 30.0F, 75.0F), *small.get());
  while (search.step()) {
  }
  CHECK(search.found());
}

namespace {
// The same world seen through blocked() alone: the search then walks every
// move (segment.hpp) instead of reading its precomputed swept cells.
struct CellsOnly {
  const Grid* grid;
  mpso::Cell extent() const { return grid->extent(); }
  bool blocked(int x, int y, int z) const { return grid->blocked(x, y, z); }
};
}  // namespace

TEST_CASE("flyable search: the swept cells of every move give the exact segment rule's answers") {
  mpso::Xorshift32 rng(4242U);
  static Scratch other;
  for (int trial = 0; trial < 40; ++trial) {
    CAPTURE(trial);
    const Limits l = kLimitSets[trial % 6];
    const World w = random_world(rng, 10 + trial % 10, trial % 3 == 2);
    const mpso::FlightLimits limits(l.climb, l.descent, l.turn);
    mpso::FlyableSearch<Grid> swept;
    swept.begin(g_grid, w.start, w.goal, limits, *g_fly.get());
    while (swept.step()) {
    }
    const CellsOnly view{&g_grid};
    mpso::FlyableSearch<CellsOnly> walked;
    walked.begin(view, w.start, w.goal, limits, *other.get());
    while (walked.step()) {
    }
    // Same moves allowed everywhere: the same pass, the same expansions, the same answer.
    CHECK(swept.relaxed() == walked.relaxed());
    CHECK(swept.expanded() == walked.expanded());
    CHECK(swept.found() == walked.found());
    CHECK(swept.nodes_used() == walked.nodes_used());
  }
}

namespace {
// A wide flat map and its stores (wide and compact costs) for the cases below.
using Wide = mpso::OccupancyGrid<64, 64, 4>;
Wide g_wide;
mpso::FlyableScratch<1000000, 64 * 64 * 4> wide_store;
mpso::FlyableScratch<1000000, 64 * 64 * 4, 98, 4096, mpso::FlyableCosts::kCompact> compact_store;
}  // namespace

TEST_CASE("flyable search: a pass stopped early on a wide map still gives the reference's answers") {
  // 64 x 64 x 4 cells: an open field and a solid block with a one-cell
  // corridor that turns by 90 degrees. A goal near the start is found after
  // a pass that stops early (compact costs: at twice the start's cost plus
  // 8 cells; wide: 2 cells past the start's bucket), long before
  // the field's far corners; the goal at the corridor's end is reachable
  // without the turn limit but not within 75 degrees, and the search (no
  // cell pruned after an early stop) exhausts every state: a proof still.
  Wide& grid = g_wide;
  REQUIRE(grid.reset(64, 64, 4) == mpso::Status::kOk);
  std::vector<std::uint8_t> occ(64 * 64 * 4, 0);
  const auto put = [&](int x, int y, int z, bool on) {
    grid.set(x, y, z, on);
    occ[static_cast<std::size_t>(x + 64 * (y + 64 * z))] = on ? 1 : 0;
  };
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 44; x < 64; ++x) put(x, y, z, true);
  for (int x = 44; x <= 54; ++x) put(x, 5, 1, false);
  for (int y = 5; y <= 15; ++y) put(54, y, 1, false);
  const mpso::FlightLimits limits(40.0F, 30.0F, 75.0F);
  const mpso_ref::RefLimits ref_limits{40, 30, 75};
  struct Case {
    mpso::Cell start, goal;
    bool stops_early;
  };
  for (mpso::FlyableStore* store : {wide_store.get(), compact_store.get()})
  for (const Case& c : {Case{{30, 30, 1}, {38, 34, 2}, true}, Case{{34, 5, 1}, {54, 15, 1}, false}}) {
    mpso::FlyableSearch<Wide> search;
    search.begin(grid, c.start, c.goal, limits, *store, 0U);  // the pass at once: it is what this checks
    while (search.step()) {
    }
    const mpso_ref::RefResult ref = mpso_ref::flyable_reference(occ, 64, 64, 4, {c.start.x, c.start.y, c.start.z},
                                                                {c.goal.x, c.goal.y, c.goal.z}, ref_limits, 2);
    CHECK(search.found() == ref.found);
    CHECK(search.exhausted() == !ref.found);
    CHECK(search.decides());
    if (c.stops_early) CHECK(search.relaxed() < 44U * 64U * 4U * 3U / 4U);  // 5,684 of the field's 11,264
  }
}

TEST_CASE("flyable search: with wide costs the pass settles the way from the start, not the ball around the goal") {
  // 64 x 64 x 4, open but for a wall with a gap: start and goal 50 cells
  // apart. The undirected pass (compact costs) settles every cell nearer
  // the goal than the start and on to twice that; the directed one (wide
  // costs: a bound from the start in the bucket) about the cells of an
  // ellipse around the way through the gap. Both find a route.
  Wide& grid = g_wide;
  REQUIRE(grid.reset(64, 64, 4) == mpso::Status::kOk);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 64; ++y)
      if (y < 28 || y > 31) grid.set(32, y, z, true);
  const mpso::FlightLimits limits(40.0F, 30.0F, 75.0F);
  std::uint32_t relaxed[2] = {0, 0};
  int k = 0;
  for (mpso::FlyableStore* store : {wide_store.get(), compact_store.get()}) {
    mpso::FlyableSearch<Wide> search;
    search.begin(grid, mpso::Cell{7, 20, 1}, mpso::Cell{57, 40, 2}, limits, *store, 0U);
    while (search.step()) {
    }
    CHECK(search.found());
    relaxed[k++] = search.relaxed();
  }
  MESSAGE("cells relaxed: directed " << relaxed[0] << ", undirected " << relaxed[1]);
  CHECK(relaxed[0] * 3U < relaxed[1]);
}
