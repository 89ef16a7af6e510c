// Bare-metal example firmware, a template for integration: plans the paper's
// environment 2 with the default configuration (the tuned preset with the
// guide scratch lent, as on the host), a bounded slice of work per "tick"
// (as an RTOS task or main loop would), and prints the waypoints over
// semihosting. Links with no C library and no allocator (see CMakeLists.txt):
// everything is static, output goes through the tiny formatter in port/.
#include <cstdint>

#include "mpso/mpso.hpp"
#include "mpso_port/format.h"
#include "mpso_port/platform.h"

namespace {

using Grid = mpso::OccupancyGrid<25, 25, 25>;
using Planner = mpso::Planner<Grid, 10, 8>;

// All planner state is static: sizes are known at link time (see size output).
// The scratch holds the guide's waves; a wave that stops growing proves the
// goal unreachable (kUnreachable), so no separate reachability grid is needed.
Grid g_grid;
Planner g_planner;
Planner::Scratch g_scratch;

constexpr std::uint32_t kSeed = 1U;
constexpr std::uint32_t kEvaluationsPerTick = 25U;  // bounded work per call of step()

void print(const char* s) { platform_write(s); }
void print_u(std::uint64_t v) { print_u64(v); }
void print_f(float v) {
  char buf[MPSO_FMT_BUFFER];
  fmt_lattice_float(buf, v);
  print(buf);
}

int fail(const char* what, mpso::Status s) {
  print("mpso-firmware: ");
  print(what);
  print(": ");
  print(mpso::status_message(s));
  print("\n");
  return 1;
}

}  // namespace

int main() {
  platform_setup();
  const mpso::EnvironmentSpec& env = mpso::kPaperEnv2;
  mpso::Status s = mpso::load_environment(env, g_grid);
  if (s != mpso::Status::kOk) return fail("load", s);
  s = g_planner.start(g_grid, env.start, env.goal, mpso::tuned_preset(), kSeed, &g_scratch);
  if (s != mpso::Status::kOk) return fail("start", s);

  const std::uint64_t t0 = platform_counter();
  std::uint32_t ticks = 0;
  do {
    s = g_planner.step(kEvaluationsPerTick);  // one tick's worth of planning
    ++ticks;
  } while (s == mpso::Status::kRunning);
  const std::uint64_t t1 = platform_counter();
  if (s != mpso::Status::kOk && s != mpso::Status::kNoPathFound) return fail("plan", s);  // e.g. kUnreachable

  const mpso::Progress p = g_planner.progress();
  print("mpso-firmware: ");
  print(env.name);
  print(" preset=tuned scratch=1 scratch_bytes=");
  print_u(sizeof(Planner::Scratch));
  print(" status=");
  print(mpso::status_name(s));
  print(" ticks=");
  print_u(ticks);
  print(" iterations=");
  print_u(p.iteration);
  print(" evaluations=");
  print_u(p.evaluations);
  print(" length=");
  char buf[MPSO_FMT_BUFFER];
  fmt_hex32(buf, fmt_float_bits(p.best.length));
  print(buf);
  print(" counter=");
  print_u(t1 - t0);
  print(" ");
  print(platform_counter_unit());
  print("\n");
  for (int i = 0; i < g_planner.best_point_count(); ++i) {
    const mpso::Vec3 q = g_planner.best_point(i);
    print("waypoint ");
    print_u(static_cast<std::uint64_t>(i));
    print(": ");
    print_f(q.x());
    print(" ");
    print_f(q.y());
    print(" ");
    print_f(q.z());
    print("\n");
  }
  return s == mpso::Status::kOk ? 0 : 1;
}
