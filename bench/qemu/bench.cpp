// Instruction benchmark of the planner under qemu: a full plan of each paper
// environment with the paper and tuned presets, several seeds. Under
// `qemu-system-arm -icount shift=0,sleep=off` the Cortex-M counter is retired
// instructions (not cycles on silicon). The stack high-water mark of each
// plan comes from a painted stack. Reachability and grid loading are outside
// the measured region. Argument "quick": seed 1 only (the CTest smoke run).
#include <cstdint>

#include "mpso/mpso.hpp"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

Grid g_grid;
Planner g_planner;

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
  };
  const Preset presets[] = {{"paper", mpso::paper_preset()}, {"tuned", mpso::tuned_preset()}};
  print("bench-unit ");
  print(platform_counter_unit());
  print("\n");
  print("bench-sizes");
  kv("planner_bytes", sizeof(Planner));
  kv("grid_bytes", sizeof(Grid));
  kv("grid_bits_bytes", Grid::kByteCount);
  print("\n");
  int failures = 0;
  for (const mpso::EnvironmentSpec* env : envs) {
    if (mpso::load_environment(*env, g_grid) != mpso::Status::kOk) return 1;
    for (const Preset& p : presets) {
      for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
        platform_stack_paint();
        const std::uint64_t t0 = platform_counter();
        const mpso::Status s = g_planner.plan(g_grid, env->start, env->goal, p.params, seed);
        const std::uint64_t t1 = platform_counter();
        const std::size_t stack = platform_stack_used();
        const mpso::Progress pr = g_planner.progress();
        print("bench env=");
        print(env->name);
        print(" preset=");
        print(p.name);
        kv("seed", seed);
        print(" status=");
        print(mpso::status_name(s));
        kv("count", t1 - t0);
        kv("iterations", pr.iteration);
        kv("evaluations", pr.evaluations);
        kv("stack", stack);
        print("\n");
        if (s != mpso::Status::kOk) ++failures;
      }
    }
  }
  return failures == 0 ? 0 : 1;
}
