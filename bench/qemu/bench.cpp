// Instruction benchmark of the planner under qemu: a full plan of each paper
// environment with the paper preset, the tuned preset alone and the tuned
// preset with the guide scratch lent (the default, on target as on the host),
// several seeds. Under
// `qemu-system-arm -icount shift=0,sleep=off` the Cortex-M counter is retired
// instructions (not cycles on silicon). The stack high-water mark of each
// plan comes from a painted stack. Reachability and grid loading are outside
// the measured region. Argument "quick": seed 1 only (the CTest smoke run).
// One line per plan ("bench env=... preset=... scratch=0|1 seed=... length=..."),
// the length in decimal to 9 significant digits and as its bits.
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

void print(const char* s) { platform_write(s); }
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
  const mpso::EnvironmentSpec* envs[] = {&mpso::kPaperEnv1, &mpso::kPaperEnv2};
  struct Preset {
    const char* name;
    mpso::Params params;
    bool scratch;
  };
  const Preset presets[] = {
      {"paper", mpso::paper_preset(), false},
      {"tuned", mpso::tuned_preset(), false},
      {"tuned", mpso::tuned_preset(), true},
  };
  print("bench-unit ");
  print(platform_counter_unit());
  print("\n");
  print("bench-sizes");
  kv("planner_bytes", sizeof(Planner));
  kv("scratch_bytes", sizeof(Planner::Scratch));
  kv("grid_bytes", sizeof(Grid));
  kv("grid_bits_bytes", Grid::kByteCount);
  print("\n");
  int failures = 0;
  int plans = 0;
  for (const mpso::EnvironmentSpec* env : envs) {
    if (mpso::load_environment(*env, g_grid) != mpso::Status::kOk) return 1;
    for (const Preset& p : presets) {
      for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
        platform_stack_paint();
        const std::uint64_t t0 = platform_counter();
        const mpso::Status s =
            g_planner.plan(g_grid, env->start, env->goal, p.params, seed, p.scratch ? &g_scratch : nullptr);
        const std::uint64_t t1 = platform_counter();
        const std::size_t stack = platform_stack_used();
        const mpso::Progress pr = g_planner.progress();
        print("bench env=");
        print(env->name);
        print(" preset=");
        print(p.name);
        kv("scratch", p.scratch ? 1U : 0U);
        kv("seed", seed);
        print(" status=");
        print(mpso::status_name(s));
        kv("count", t1 - t0);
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
        ++plans;
        if (s != mpso::Status::kOk) ++failures;
      }
    }
  }
  print("bench-done");
  kv("plans", static_cast<std::uint64_t>(plans));
  kv("failures", static_cast<std::uint64_t>(failures));
  print("\n");
  return failures == 0 ? 0 : 1;
}
