// Work bounded by the grid (issue 12): the reachability proof, the guide
// waves and the route trace, measured by their own counters (not by time) on
// the worlds that made the old code quadratic.
//
//   check_reachable  <= 16 E + 1 word expansions (E = the extent's row words):
//                       a word's reached cells are whole free runs, at most
//                       16 in 32 cells, and it is expanded once per run gained;
//   one wave layer   <= 15 A mark and row words visited (face moves), 67 A
//                       (26 moves), A = the words the last layer labelled;
//   a whole wave     <= 32 * 15 E (faces), 32 * 67 E (26 moves): a word is
//                       active in at most 32 layers (one per cell);
//   one trace unit   <= 26 + 8 (ex + ey + ez + 5) cells read (one step: the
//                       downhill choice and one line-of-sight check).
//
// The old code swept the whole grid per reachability pass (a serpentine
// needs one sweep pair per corridor), looped over the whole mark-word span
// between a wave's two fronts in every layer, and traced the whole route in
// the unit that ended the wave: each of these tests fails on it.
#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>

#include "mpso/mpso.hpp"

namespace {

using mpso::Cell;
using mpso::Status;

// Serpentine planes z = 0, 2, 4, ...: walls at every odd x with one gap at
// alternating ends of y; the planes between are solid but for one hole at
// the end of the plane below's route, so the one route visits every free
// cell. Its far end is returned. ex must be odd (every wall between two
// free columns).
template <class G>
Cell serpentine(G& g, int ex, int ey, int ez) {
  REQUIRE(ex % 2 == 1);
  REQUIRE(g.reset(ex, ey, ez) == Status::kOk);
  Cell end{0, 0, 0};
  for (int z = 0; z < ez; ++z) {
    if (z % 2 == 1) {
      g.fill_box(mpso::CellBox{{0, 0, z}, {ex - 1, ey - 1, z}});
      g.set(end.x, end.y, z, false);
      continue;
    }
    const bool reverse = (z / 2) % 2 == 1;  // odd serpentine planes run back from the hole
    for (int x = 1; x < ex; x += 2) {
      g.fill_box(mpso::CellBox{{x, 0, z}, {x, ey - 1, z}});
      const int k = reverse ? (ex - 1 - x) / 2 : x / 2;
      g.set(x, k % 2 == 0 ? ey - 1 : 0, z, false);
    }
    // The last free column's far end: where the route leaves the plane.
    const int last_x = reverse ? 0 : ex - 1;
    const int columns = (ex + 1) / 2;
    end = Cell{last_x, columns % 2 == 0 ? 0 : ey - 1, z};
  }
  return end;
}

template <class G>
std::uint64_t extent_words(const G& g) {
  const Cell e = g.extent();
  return static_cast<std::uint64_t>((e.x + 31) / 32) * static_cast<std::uint64_t>(e.y) *
         static_cast<std::uint64_t>(e.z);
}

// Plain 6-connected breadth-first search, the independent answer.
template <class G>
bool flood_reachable(const G& g, const Cell& s, const Cell& d) {
  static Cell queue[G::kCellCount];
  static bool seen[G::kCellCount];
  const Cell e = g.extent();
  for (bool& b : seen) b = false;
  const auto index = [&](const Cell& c) {
    return (static_cast<std::size_t>(c.z) * static_cast<std::size_t>(e.y) + static_cast<std::size_t>(c.y)) *
               static_cast<std::size_t>(e.x) +
           static_cast<std::size_t>(c.x);
  };
  std::size_t head = 0, tail = 0;
  queue[tail++] = s;
  seen[index(s)] = true;
  while (head < tail) {
    const Cell c = queue[head++];
    if (c == d) return true;
    const Cell n[6] = {{c.x - 1, c.y, c.z}, {c.x + 1, c.y, c.z}, {c.x, c.y - 1, c.z},
                       {c.x, c.y + 1, c.z}, {c.x, c.y, c.z - 1}, {c.x, c.y, c.z + 1}};
    for (const Cell& q : n) {
      if (g.blocked(q) || seen[index(q)]) continue;
      seen[index(q)] = true;
      queue[tail++] = q;
    }
  }
  return false;
}

using Big = mpso::OccupancyGrid<64, 64, 16>;
Big g_big;
mpso::ReachScratch<Big> g_reach;
mpso::GuideScratch<Big> g_guide;

std::uint32_t active_words(const mpso::GuideScratch<Big>& s) {
  std::uint32_t n = 0;
  for (std::size_t m = 0; m < mpso::GuideScratch<Big>::kMarkWords; ++m)
    for (std::uint32_t v = s.active[m]; v != 0U; v &= v - 1U) ++n;
  return n;
}

// Runs a wave to its end, checking every layer against 15 A (67 A); returns its work.
std::uint64_t run_wave(const Cell& start, const Cell& goal, mpso::GuideMoves moves) {
  mpso::GuideWave<Big> wave;
  wave.begin(g_big, goal, g_guide, moves);
  const std::uint64_t per_active = moves == mpso::GuideMoves::kFaces ? 15U : 67U;
  std::uint64_t worst_excess = 0U;
  bool more = true;
  // At most one layer per cell: a wave that never ends fails here, not by hanging.
  for (std::size_t layers = 0; more; ++layers) {
    REQUIRE(layers <= Big::kCellCount);
    const std::uint64_t before = wave.work();
    const std::uint64_t a = active_words(g_guide);
    more = wave.grow(start);
    const std::uint64_t layer = wave.work() - before;
    if (layer > per_active * a && layer - per_active * a > worst_excess) worst_excess = layer - per_active * a;
  }
  CHECK(worst_excess == 0U);  // no layer visited more than 15 (67) words per active word
  CHECK(wave.reached_start());
  return wave.work();
}

}  // namespace

TEST_CASE("check_reachable: at most 16 E + 1 word expansions on a serpentine, a sealed maze and open space") {
  const Cell far = serpentine(g_big, 63, 64, 15);
  const std::uint64_t e = extent_words(g_big);
  std::uint64_t work = 0U;
  CHECK(mpso::check_reachable(g_big, Cell{0, 0, 0}, far, g_reach, &work) == Status::kOk);
  CHECK(flood_reachable(g_big, Cell{0, 0, 0}, far));
  MESSAGE("serpentine 63x64x15: " << work << " expansions, E = " << e);
  CHECK(work <= 16U * e + 1U);
  CHECK(work >= e / 2U);  // the route visits every free cell: the counter counts
  // Sealed: the last column cut halfway, so the fill covers every other cell before it can say no.
  g_big.set(far.x, 32, far.z, true);
  CHECK_FALSE(flood_reachable(g_big, Cell{0, 0, 0}, far));
  CHECK(mpso::check_reachable(g_big, Cell{0, 0, 0}, far, g_reach, &work) == Status::kUnreachable);
  MESSAGE("sealed serpentine 63x64x15: " << work << " expansions");
  CHECK(work <= 16U * e + 1U);
  // Open space, an extent below the capacity: about one expansion per word.
  REQUIRE(g_big.reset(50, 40, 9) == Status::kOk);
  CHECK(mpso::check_reachable(g_big, Cell{0, 0, 0}, Cell{49, 39, 8}, g_reach, &work) == Status::kOk);
  MESSAGE("open 50x40x9: " << work << " expansions, E = " << extent_words(g_big));
  CHECK(work <= 16U * extent_words(g_big) + 1U);
  // Comb rows (free, blocked, free, ...) along x: 16 runs per word, each gained on its own.
  REQUIRE(g_big.reset(64, 64, 4) == Status::kOk);
  for (int x = 1; x < 64; x += 2) g_big.fill_box(mpso::CellBox{{x, 1, 0}, {x, 63, 3}});
  CHECK(mpso::check_reachable(g_big, Cell{0, 5, 0}, Cell{62, 63, 3}, g_reach, &work) == Status::kOk);
  CHECK(work <= 16U * extent_words(g_big) + 1U);
}

TEST_CASE("guide waves: a layer costs its active words, a wave a fixed multiple of the grid's words") {
  // One serpentine route through every plane, the goal at its middle: the
  // wave's two fronts run to the two ends of the grid, far apart in memory.
  const Cell far = serpentine(g_big, 63, 64, 15);
  const std::uint64_t e = extent_words(g_big);
  REQUIRE(flood_reachable(g_big, Cell{0, 0, 0}, far));
  const Cell middle{0, 0, 8};  // plane 8 starts where plane 7's hole is
  REQUIRE_FALSE(g_big.blocked(middle));
  for (const mpso::GuideMoves moves : {mpso::GuideMoves::kFaces, mpso::GuideMoves::kAll}) {
    CAPTURE(static_cast<int>(moves));
    const std::uint64_t work = run_wave(Cell{0, 0, 0}, middle, moves);
    const std::uint64_t per_word = moves == mpso::GuideMoves::kFaces ? 32U * 15U : 32U * 67U;
    MESSAGE("two-front serpentine 63x64x15: wave work " << work << ", E = " << e << " (" << work / e << " E)");
    CHECK(work <= per_word * e);
  }
  // Open space: the front is a growing diamond (cube), each word computed a few times.
  REQUIRE(g_big.reset(64, 64, 16) == Status::kOk);
  for (const mpso::GuideMoves moves : {mpso::GuideMoves::kFaces, mpso::GuideMoves::kAll}) {
    const std::uint64_t work = run_wave(Cell{0, 0, 0}, Cell{63, 63, 15}, moves);
    MESSAGE("open 64x64x16: wave work " << work << ", E = " << extent_words(g_big));
    CHECK(work <= (moves == mpso::GuideMoves::kFaces ? 32U * 15U : 32U * 67U) * extent_words(g_big));
  }
}

namespace {

// A grid that counts the cells the core reads one at a time (blocked()). It
// has plane(), so the waves and the segment walks read the occupancy words
// through it, uncounted (their bounds: GuideWave::work() above, and the
// segment test of test_bounded_work.cpp); what blocked() counts is the
// downhill choice of the route trace, 26 reads a step.
template <class G>
class CountingPlaneGrid {
 public:
  using Plane = typename G::Plane;
  static constexpr int kCapacityX = G::kCapacityX;
  static constexpr int kCapacityY = G::kCapacityY;
  static constexpr int kCapacityZ = G::kCapacityZ;
  static constexpr std::size_t kCellCount = G::kCellCount;
  CountingPlaneGrid() = default;
  explicit CountingPlaneGrid(const G& g) : g_(&g) {}
  Cell extent() const { return g_->extent(); }
  bool contains(int x, int y, int z) const { return g_->contains(x, y, z); }
  bool contains(const Cell& c) const { return g_->contains(c); }
  bool blocked(int x, int y, int z) const {
    ++reads_;
    return g_->blocked(x, y, z);
  }
  bool blocked(const Cell& c) const { return blocked(c.x, c.y, c.z); }
  const Plane& plane() const { return g_->plane(); }
  auto changes() const { return g_->changes(); }  // the grid's change counter, when it has one
  std::uint64_t reads() const { return reads_; }

 private:
  const G* g_ = nullptr;
  mutable std::uint64_t reads_ = 0U;
};

using Counted = CountingPlaneGrid<Big>;
mpso::Planner<Counted, 6, 64> g_planner;
mpso::GuideScratch<Counted> g_counted_guide;

}  // namespace

TEST_CASE("route trace: one step(1) of the guide phase takes at most one trace step") {
  const Cell far = serpentine(g_big, 63, 64, 3);
  const Counted counted(g_big);
  const Cell e = g_big.extent();
  // One trace step: one downhill choice (26 blocked() reads) and one
  // line-of-sight check (at most 8 (ex + ey + ez + 5) cells, walked on the plane).
  const std::uint64_t bound = 26U;
  const std::uint64_t cells = 26U + 8U * static_cast<std::uint64_t>(e.x + e.y + e.z + 5);
  mpso::Params p = mpso::tuned_preset();
  p.particles = 6;
  p.guide_first = true;
  p.max_iterations = 3;
  REQUIRE(g_planner.start(counted, Cell{0, 0, 0}, far, p, 1U, &g_counted_guide) == Status::kOk);
  std::uint64_t worst = 0U, guide_units = 0U, total_reads = 0U;
  Status s = Status::kRunning;
  for (int call = 0; call < 10000000 && s == Status::kRunning; ++call) {
    const std::uint32_t evaluations = g_planner.progress().evaluations;
    const std::uint64_t reads = counted.reads();
    s = g_planner.step(1U);
    if (g_planner.progress().evaluations != evaluations) continue;  // an evaluation: its own bound
    const std::uint64_t r = counted.reads() - reads;
    ++guide_units;
    total_reads += r;
    if (r > worst) worst = r;
  }
  MESSAGE("guide units " << guide_units << ", worst blocked() reads by one " << worst << " (one step: " << bound
                         << ", so at most " << cells << " cells), all of them " << total_reads);
  CHECK(s != Status::kRunning);
  CHECK(g_planner.guide_turns() > 0);
  CHECK(total_reads > 2U * bound);  // the trace did read cells: the bound is not vacuous
  CHECK(worst <= bound);
}
