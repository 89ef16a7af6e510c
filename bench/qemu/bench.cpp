// Instruction benchmark of the planner under qemu: a full plan of each paper
// environment with the paper preset, the tuned preset alone and the tuned
// preset with the guide scratch lent (the default, on target as on the host),
// several seeds. Under
// `qemu-system-arm -icount shift=0,sleep=off` the Cortex-M counter is retired
// instructions (not cycles on silicon). The stack high-water mark of each
// plan comes from a painted stack. Reachability and grid loading are outside
// the measured region. Argument "quick": seed 1 only (the CTest smoke run).
// One line per plan ("bench env=... preset=... scratch=0|1 seed=... length=..."),
// the length in decimal to 9 significant digits and as its bits. With flight
// limits (preset tuned-limits: 40/30/75, the guide scratch and the
// flight-limit lattice's store lent) on paper-env2 and on a 25^3 world of two
// walls whose windows only a climb in turns between them joins. Then the
// replan rows (replan_rows()).
#include <cstdint>

#include "decimal.h"
#include "mpso/mpso.hpp"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

Grid g_grid;
Planner g_planner;
Planner::Scratch g_scratch;  // the guide's bit planes: static, never on the stack
// The flight-limit lattice: 640 states (22 KB), the grid's cells (27 KB)
// and the 5x5x5 block's moves (4.5 KB): with the planner and its guide
// scratch, within the 64 KiB the issue allows (the determinism probe's store).
using FlyScratch = mpso::FlyableScratch<640, 25 * 25 * 25, 98, 640, mpso::FlyableCosts::kCompact>;
FlyScratch g_fly;

// Two walls whose windows are 16 cells apart in height (the determinism
// probe's climbing-walls world).
void load_climbing_walls(Grid& g) {
  g.reset(25, 25, 25);
  g.fill_box(mpso::CellBox{{8, 0, 0}, {9, 24, 24}});
  g.fill_box(mpso::CellBox{{8, 2, 2}, {9, 4, 4}}, false);
  g.fill_box(mpso::CellBox{{16, 0, 0}, {17, 24, 24}});
  g.fill_box(mpso::CellBox{{16, 20, 18}, {17, 22, 20}}, false);
}

mpso::Params limited() {
  mpso::Params p = mpso::tuned_preset();
  p.max_climb_deg = 40.0F;
  p.max_descent_deg = 30.0F;
  p.max_turn_deg = 75.0F;
  return p;
}

void print(const char* s) { platform_write(s); }
void kv(const char* k, std::uint64_t v);

// One measured plan's line: "bench env=... preset=... scratch=... seed=...".
void report(const char* env, const char* preset, bool scratch, std::uint32_t seed, mpso::Status s,
            std::uint64_t count, std::size_t stack) {
  const mpso::Progress pr = g_planner.progress();
  print("bench env=");
  print(env);
  print(" preset=");
  print(preset);
  kv("scratch", scratch ? 1U : 0U);
  kv("seed", seed);
  print(" status=");
  print(mpso::status_name(s));
  kv("count", count);
  kv("iterations", pr.iteration);
  kv("evaluations", pr.evaluations);
  char buf[mpso_bench::kDecimalBuffer];
  mpso_bench::fmt_float_decimal(buf, g_planner.best_cost().length);
  print(" length=");
  print(buf);
  fmt_hex32(buf, fmt_float_bits(g_planner.best_cost().length));
  print(" length_bits=");
  print(buf);
  kv("stack", stack);
  print("\n");
}

// Replanning (issue 18): paper-env2 planned (tuned + guide), the vehicle at
// 30 % of the path, a 7x7x7 box centred on the path at 55 %; the replan from
// the vehicle's cell ("tuned-replan"), then a cold plan from that cell on the
// same grid ("tuned-cold"). Both measured; the box and the cell outside.
int replan_rows(std::uint32_t seed) {
  mpso::load_environment(mpso::kPaperEnv2, g_grid);
  const mpso::Params params = mpso::tuned_preset();
  if (g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, params, seed, &g_scratch) !=
      mpso::Status::kOk)
    return 1;
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  const int n = mpso::best_points(g_planner, pts, Planner::kMaxPathPoints);
  const mpso::Cell from = mpso::cell_at(mpso::point_along(pts, n, 0.3F));
  const mpso::Cell c = mpso::cell_at(mpso::point_along(pts, n, 0.55F));
  g_grid.fill_box(mpso::CellBox{{c.x - 3, c.y - 3, c.z - 3}, {c.x + 3, c.y + 3, c.z + 3}});
  platform_stack_paint();
  std::uint64_t t0 = platform_counter();
  mpso::Status s = g_planner.replan(g_grid, from, seed);
  std::uint64_t t1 = platform_counter();
  report("paper-env2", "tuned-replan", true, seed, s, t1 - t0, platform_stack_used());
  int failures = s == mpso::Status::kOk ? 0 : 1;
  platform_stack_paint();
  t0 = platform_counter();
  s = g_planner.plan(g_grid, from, mpso::kPaperEnv2.goal, params, seed, &g_scratch);
  t1 = platform_counter();
  report("paper-env2", "tuned-cold", true, seed, s, t1 - t0, platform_stack_used());
  return failures + (s == mpso::Status::kOk ? 0 : 1);
}
void kv(const char* k, std::uint64_t v) {
  print(" ");
  print(k);
  print("=");
  print_u64(v);
}

}  // namespace

int main(int argc, char** argv) {
  platform_setup();
  const bool quick = argc > 1 && argv[1][0] == 'q';
  const std::uint32_t seeds = quick ? 1U : 5U;
  struct Env {
    const char* name;
    const mpso::EnvironmentSpec* spec;  // null: the climbing walls
    bool limits_only;
  };
  const Env envs[] = {{"paper-env1", &mpso::kPaperEnv1, false},
                      {"paper-env2", &mpso::kPaperEnv2, false},
                      {"climbing-walls", nullptr, true}};
  struct Preset {
    const char* name;
    mpso::Params params;
    bool scratch;
    bool fly;
  };
  const Preset presets[] = {
      {"paper", mpso::paper_preset(), false, false},
      {"tuned", mpso::tuned_preset(), false, false},
      {"tuned", mpso::tuned_preset(), true, false},
      {"tuned-limits", limited(), true, true},
  };
  print("bench-unit ");
  print(platform_counter_unit());
  print("\n");
  print("bench-sizes");
  kv("planner_bytes", sizeof(Planner));
  kv("scratch_bytes", sizeof(Planner::Scratch));
  kv("grid_bytes", sizeof(Grid));
  kv("grid_bits_bytes", Grid::kByteCount);
  kv("fly_bytes", sizeof(FlyScratch));
  print("\n");
  int failures = 0;
  int plans = 0;
  for (const Env& env : envs) {
    if (env.spec != nullptr) {
      if (mpso::load_environment(*env.spec, g_grid) != mpso::Status::kOk) return 1;
    } else {
      load_climbing_walls(g_grid);
    }
    const mpso::Cell start = env.spec != nullptr ? env.spec->start : mpso::Cell{2, 12, 2};
    const mpso::Cell goal = env.spec != nullptr ? env.spec->goal : mpso::Cell{22, 12, 22};
    for (const Preset& p : presets) {
      if (env.limits_only && !p.fly) continue;
      if (p.fly && env.spec == &mpso::kPaperEnv1) continue;  // paper-env2 and the walls are the rows asked for
      for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
        platform_stack_paint();
        const std::uint64_t t0 = platform_counter();
        const mpso::Status s = g_planner.plan(g_grid, start, goal, p.params, seed, p.scratch ? &g_scratch : nullptr,
                                              p.fly ? g_fly.get() : nullptr);
        const std::uint64_t t1 = platform_counter();
        report(env.name, p.name, p.scratch, seed, s, t1 - t0, platform_stack_used());
        ++plans;
        if (s != mpso::Status::kOk) ++failures;
      }
    }
  }
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    failures += replan_rows(seed);
    plans += 2;
  }
  print("bench-done");
  kv("plans", static_cast<std::uint64_t>(plans));
  kv("failures", static_cast<std::uint64_t>(failures));
  print("\n");
  return failures == 0 ? 0 : 1;
}
