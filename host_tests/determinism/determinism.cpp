// Determinism probe: plans a fixed set of worlds x presets x seeds and prints,
// per case, the outcome and an FNV-1a 64 digest of the exact bits of every
// waypoint (plus status, iterations, evaluations, cost), then one digest of
// everything. The same source runs on the host and on every target; the tests
// compare its output line by line with the committed golden.txt and, on a
// target, with the host twin's (compare_digests.cmake). A new case changes
// golden.txt (CMakeLists.txt says how to regenerate it). No printf, no heap: it
// links with the firmware's no-allocator platform on bare metal.
// Presets: paper, tuned (the swarm alone), tuned-scratch (tuned with the
// guide scratch lent: the default configuration, guide waves and all) and
// tuned-limits (tuned-scratch with climb, descent and turn limits and the
// flight-limit lattice's store lent: its turn-free pass, A* and route).
#include <cstddef>
#include <cstdint>

#include "mpso/mpso.hpp"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

Grid g_grid;
mpso::ReachScratch<Grid> g_reached;
Planner g_planner;
Planner::Scratch g_scratch;  // lent to the "tuned-scratch" cases; static, never on the stack
// Lent to "tuned-limits": the Cortex-M4F store of bench/qemu/bench.cpp, 640
// states, the grid's cells and the 5x5x5 block's moves (the limits here need
// no finer one): with the planner and its guide scratch within 64 KiB.
mpso::FlyableScratch<640, 25 * 25 * 25, 98, 640, mpso::FlyableCosts::kCompact> g_fly;

struct Fnv {
  std::uint64_t h = 14695981039346656037ULL;
  void byte(std::uint8_t b) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f32(float v) { u32(fmt_float_bits(v)); }
};

void print(const char* s) { platform_write(s); }
void print_kv(const char* key, std::uint64_t v) {
  print(" ");
  print(key);
  print("=");
  print_u64(v);
}
void print_hex32(const char* key, std::uint32_t v) {
  char buf[MPSO_FMT_BUFFER];
  fmt_hex32(buf, v);
  print(" ");
  print(key);
  print("=");
  print(buf);
}

// A world: extent, start, goal and boxes, built into g_grid by `build`.
struct World {
  const char* name;
  mpso::Cell extent;
  mpso::Cell start;
  mpso::Cell goal;
  void (*build)(Grid&);
};

void build_paper1(Grid& g) { mpso::load_environment(mpso::kPaperEnv1, g); }
void build_paper2(Grid& g) { mpso::load_environment(mpso::kPaperEnv2, g); }
void build_paper2_inflated(Grid& g) {
  mpso::load_environment(mpso::kPaperEnv2, g);
  g.inflate(1);
}
void build_empty(Grid& g) { g.reset(25, 25, 25); }
// Random cuboids from a fixed integer generator (identical everywhere).
void build_random_boxes(Grid& g) {
  g.reset(25, 25, 25);
  mpso::Xorshift32 rng(20240613U);
  for (int i = 0; i < 14; ++i) {
    const auto x = static_cast<std::int32_t>(rng.below(22U));
    const auto y = static_cast<std::int32_t>(rng.below(22U));
    const auto z = static_cast<std::int32_t>(rng.below(18U));
    const auto w = static_cast<std::int32_t>(1U + rng.below(5U));
    const auto d = static_cast<std::int32_t>(1U + rng.below(5U));
    const auto h = static_cast<std::int32_t>(2U + rng.below(8U));
    g.fill_box(mpso::CellBox{{x, y, z}, {x + w, y + d, z + h}});
  }
  g.fill_box(mpso::CellBox{{0, 0, 0}, {3, 3, 3}}, false);        // keep start free
  g.fill_box(mpso::CellBox{{21, 21, 21}, {24, 24, 24}}, false);  // and goal
}
// A wall across a non-cubic extent with one window.
void build_wall(Grid& g) {
  g.reset(24, 16, 12);
  g.fill_box(mpso::CellBox{{11, 0, 0}, {12, 15, 11}});
  g.fill_box(mpso::CellBox{{11, 11, 7}, {12, 13, 9}}, false);
}
// The goal sealed in a box: unreachable, the planner must say so the same way everywhere.
void build_sealed(Grid& g) {
  g.reset(25, 25, 25);
  g.fill_box(mpso::CellBox{{18, 18, 18}, {24, 24, 24}});
  g.fill_box(mpso::CellBox{{19, 19, 19}, {23, 23, 23}}, false);
}

// Two walls 7 cells thick, passable over the top: a waypoint on a wall's
// middle plane is 4 cells from free space, so the repair's radius (4 in the
// paper preset) decides whether it gets out.
void build_thick_walls(Grid& g) {
  g.reset(25, 25, 25);
  g.fill_box(mpso::CellBox{{4, 0, 0}, {10, 24, 12}});
  g.fill_box(mpso::CellBox{{14, 0, 0}, {20, 24, 12}});
}

// Two walls whose windows are 16 cells apart in height and far apart
// sideways: within 40/30/75 the path climbs in turns between the walls, a
// route only the flight-limit lattice proposes.
void build_climbing_walls(Grid& g) {
  g.reset(25, 25, 25);
  g.fill_box(mpso::CellBox{{8, 0, 0}, {9, 24, 24}});
  g.fill_box(mpso::CellBox{{8, 2, 2}, {9, 4, 4}}, false);
  g.fill_box(mpso::CellBox{{16, 0, 0}, {17, 24, 24}});
  g.fill_box(mpso::CellBox{{16, 20, 18}, {17, 22, 20}}, false);
}

constexpr World kWorlds[] = {
    {"paper-env1", {25, 25, 25}, {2, 2, 2}, {23, 23, 23}, build_paper1},
    {"paper-env2", {25, 25, 25}, {2, 2, 2}, {23, 23, 23}, build_paper2},
    {"paper-env2-inflated", {25, 25, 25}, {2, 2, 2}, {23, 23, 23}, build_paper2_inflated},
    {"empty", {25, 25, 25}, {1, 1, 1}, {23, 20, 17}, build_empty},
    {"random-boxes", {25, 25, 25}, {1, 1, 1}, {23, 23, 23}, build_random_boxes},
    {"wall-window", {24, 16, 12}, {2, 8, 5}, {21, 3, 6}, build_wall},
    {"sealed-goal", {25, 25, 25}, {2, 2, 2}, {21, 21, 21}, build_sealed},
    {"thick-walls", {25, 25, 25}, {1, 12, 4}, {23, 12, 4}, build_thick_walls},
    {"climbing-walls", {25, 25, 25}, {2, 12, 2}, {22, 12, 22}, build_climbing_walls},
};

struct Preset {
  const char* name;
  mpso::Params params;
  bool scratch;  // lend g_scratch (guide routes, unreachability proof)
  bool fly;      // lend g_fly (the flight-limit lattice)
};
// Tuned with flight limits: the excess sums and angle tests are float too.
constexpr mpso::Params limited_preset() {
  mpso::Params p = mpso::tuned_preset();
  p.max_climb_deg = 40.0F;
  p.max_descent_deg = 30.0F;
  p.max_turn_deg = 75.0F;
  return p;
}
constexpr Preset kPresets[] = {
    {"paper", mpso::paper_preset(), false, false},
    {"tuned", mpso::tuned_preset(), false, false},
    {"tuned-scratch", mpso::tuned_preset(), true, false},
    {"tuned-limits", limited_preset(), true, true},
};
constexpr std::uint32_t kSeeds[] = {1U, 7U, 0xC0FFEEU};

std::uint64_t report(const char* kind, const char* world, const char* preset, std::uint32_t seed,
                     std::uint32_t budget, mpso::Status s);

// After a start (or replan start) that returned `s`: step with `budget` to
// the end. Incremental stepping with a small budget must give what one call
// gives. A search has far fewer units of work than kMaxStepCalls (200
// iterations of 10 particles and 8 refinement trials, plus two waves of at
// most one layer per cell), and a step with a budget does at least one: a
// search still running after that many calls prints status=running and
// fails the comparison instead of hanging the probe.
mpso::Status step_to_end(mpso::Status s, std::uint32_t budget) {
  constexpr std::uint32_t kMaxStepCalls = 100000U;
  if (s != mpso::Status::kOk) return s;
  s = mpso::Status::kRunning;
  for (std::uint32_t calls = 0; s == mpso::Status::kRunning && calls < kMaxStepCalls; ++calls) s = g_planner.step(budget);
  return s;
}

std::uint64_t run_case(const World& w, const Preset& p, std::uint32_t seed, std::uint32_t budget) {
  const mpso::Status s = step_to_end(
      g_planner.start(g_grid, w.start, w.goal, p.params, seed, p.scratch ? &g_scratch : nullptr,
                      p.fly ? g_fly.get() : nullptr),
      budget);
  return report("case", w.name, p.name, seed, budget, s);
}

// Prints one case's line and returns its fingerprint: the status, the
// progress and every point of the best path, bit for bit.
std::uint64_t report(const char* kind, const char* world, const char* preset, std::uint32_t seed,
                     std::uint32_t budget, mpso::Status s) {
  const mpso::Progress pr = g_planner.progress();
  Fnv f;
  f.u32(static_cast<std::uint32_t>(s));
  f.u32(pr.iteration);
  f.u32(pr.evaluations);
  f.u32(static_cast<std::uint32_t>(pr.stop_reason));
  f.u32(pr.best.blocked_cells);
  f.f32(pr.best.excess);
  f.f32(pr.best.length);
  const int n = g_planner.best_point_count();
  f.u32(static_cast<std::uint32_t>(n));
  for (int i = 0; i < n; ++i) {
    const mpso::Vec3 q = g_planner.best_point(i);
    f.f32(q.x());
    f.f32(q.y());
    f.f32(q.z());
  }
  print(kind);
  print(" ");
  print(world);
  print(" ");
  print(preset);
  print_kv("seed", seed);
  print_kv("budget", budget);
  print(" status=");
  print(mpso::status_name(s));
  print_kv("iterations", pr.iteration);
  print_kv("evaluations", pr.evaluations);
  print_kv("blocked", pr.best.blocked_cells);
  print_hex32("excess", fmt_float_bits(pr.best.excess));
  print_hex32("length", fmt_float_bits(pr.best.length));
  print_kv("points", static_cast<std::uint64_t>(n));
  print(" fnv=");
  print_hex64(f.h);
  print("\n");
  return f.h;
}

// After a plan of the world (the guide scratch lent), the vehicle at 30 %
// of the path: a 7x7x7 box centred on the path at 55 % ("cut": a detour)
// or a 3x3x3 box in the grid's far corner from the path's middle ("far":
// the path ahead kept), then the replan, stepped with the budget.
std::uint64_t run_replan(const World& w, bool cut, std::uint32_t seed, std::uint32_t budget) {
  w.build(g_grid);
  const mpso::Params params = mpso::tuned_preset();
  mpso::Status s = g_planner.plan(g_grid, w.start, w.goal, params, 1U, &g_scratch);
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  const int n = mpso::best_points(g_planner, pts, Planner::kMaxPathPoints);
  const mpso::Cell from = mpso::cell_at(mpso::point_along(pts, n, 0.3F));
  const mpso::Cell c = mpso::cell_at(mpso::point_along(pts, n, cut ? 0.55F : 0.5F));
  const mpso::Cell e = g_grid.extent();
  const mpso::Cell far{c.x < e.x / 2 ? e.x - 3 : 0, c.y < e.y / 2 ? e.y - 3 : 0, c.z < e.z / 2 ? e.z - 3 : 0};
  if (cut) {
    g_grid.fill_box(mpso::CellBox{{c.x - 3, c.y - 3, c.z - 3}, {c.x + 3, c.y + 3, c.z + 3}});
  } else {
    g_grid.fill_box(mpso::CellBox{far, {far.x + 2, far.y + 2, far.z + 2}});
  }
  if (s == mpso::Status::kOk) s = step_to_end(g_planner.replan_start(g_grid, from, seed), budget);
  return report("replan", w.name, cut ? "cut" : "far", seed, budget, s);
}

}  // namespace

int main(int argc, char** argv) {
  platform_setup();
  // "perturb": change the first seed, so the comparison's own test sees a difference.
  const bool perturb = argc > 1 && argv[1][0] == 'p';
  Fnv all;
  unsigned cases = 0;
  for (const World& w : kWorlds) {
    w.build(g_grid);
    const mpso::Status reach = mpso::check_reachable(g_grid, w.start, w.goal, g_reached);
    print("world ");
    print(w.name);
    print_kv("occupied", g_grid.occupied_count());
    print(" reachable=");
    print(mpso::status_name(reach));
    print("\n");
    all.u32(static_cast<std::uint32_t>(reach));
    for (const Preset& p : kPresets) {
      for (std::uint32_t seed : kSeeds) {
        const std::uint32_t budget = (seed & 1U) != 0U ? UINT32_MAX : 13U;
        const bool first = &w == &kWorlds[0] && &p == &kPresets[0] && seed == kSeeds[0];
        const std::uint64_t h = run_case(w, p, perturb && first ? seed + 1U : seed, budget);
        all.u32(static_cast<std::uint32_t>(h));
        all.u32(static_cast<std::uint32_t>(h >> 32U));
        ++cases;
      }
    }
  }
  // Replanning: paper-env2 and the random boxes, a cut and a far change.
  for (const World& w : {kWorlds[1], kWorlds[4]}) {
    for (bool cut : {true, false}) {
      for (std::uint32_t seed : kSeeds) {
        const std::uint32_t budget = (seed & 1U) != 0U ? UINT32_MAX : 13U;
        const std::uint64_t h = run_replan(w, cut, seed, budget);
        all.u32(static_cast<std::uint32_t>(h));
        all.u32(static_cast<std::uint32_t>(h >> 32U));
        ++cases;
      }
    }
  }
  print("digest");
  print_kv("cases", cases);
  print(" fnv=");
  print_hex64(all.h);
  print("\n");
  return 0;
}
