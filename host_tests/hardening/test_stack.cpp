// Worst stack depth of a full plan on the host, by painting (issue 5).
//
// The work runs on a thread whose stack is a static buffer painted with 0xA5;
// afterwards the deepest byte no longer holding the paint is the high-water
// mark. An empty job on the same kind of thread is measured first and
// subtracted (glibc keeps the thread's TCB and static TLS at the top of a
// caller-supplied stack). "Full plan" = load a paper world, inflate it,
// prove reachability, and plan with each preset and several seeds, with the
// guide route's scratch given (guide_after = 1).
//
// The documented bounds (README, hardening report) hold for optimised builds
// without sanitizers (the host preset: gcc -O3, x86-64); other builds only
// report the number: ASan's redzones and -O0 frames are much larger.
#include <doctest/doctest.h>

#include <pthread.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "mpso/mpso.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define MPSO_STACK_INSTRUMENTED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MPSO_STACK_INSTRUMENTED 1
#endif
#endif
#if !defined(MPSO_STACK_INSTRUMENTED) && !defined(__OPTIMIZE__)
#define MPSO_STACK_INSTRUMENTED 1  // -O0: frames are not what a target build has
#endif
#ifndef MPSO_STACK_INSTRUMENTED
#define MPSO_STACK_INSTRUMENTED 0
#endif

namespace {

// Documented bounds, bytes of stack below the thread's entry (host, x86-64, gcc -O3).
constexpr std::size_t kPaperPlanStackBound = 2048;  // Planner<25^3 grid, 10 particles, 8 waypoints>
constexpr std::size_t kLargePlanStackBound = 4096;  // Planner<64^3 grid, 32 particles, 64 waypoints>

constexpr std::size_t kStackBytes = 512U * 1024U;
constexpr unsigned char kPaint = 0xA5U;
alignas(64) unsigned char g_stack[kStackBytes];

using PaperGrid = mpso::OccupancyGrid<25, 25, 25>;
using PaperPlanner = mpso::Planner<PaperGrid, 10, 8>;
using LargeGrid = mpso::OccupancyGrid<64, 64, 64>;
using LargePlanner = mpso::Planner<LargeGrid, 32, 64>;

PaperGrid g_paper_grid;
mpso::ReachScratch<PaperGrid> g_paper_scratch;
PaperPlanner g_paper_planner;
PaperPlanner::Scratch g_paper_guide;
LargeGrid g_large_grid;
mpso::ReachScratch<LargeGrid> g_large_scratch;
LargePlanner g_large_planner;
LargePlanner::Scratch g_large_guide;
mpso::FlyableScratch<4096, 25 * 25 * 25> g_paper_fly;  // the flight-limit lattice, for plans with limits
int g_sink = 0;  // results, so nothing is optimised away

struct Job {
  void (*run)();
};

void* run_job(void* job) {
  static_cast<Job*>(job)->run();
  return nullptr;
}

// Stack bytes used by `job` on a painted thread stack, or 0 if the thread could not run.
std::size_t painted_depth(void (*job)()) {
  std::memset(g_stack, kPaint, sizeof g_stack);
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return 0;
  std::size_t used = 0;
  pthread_t thread;
  Job j{job};
  if (pthread_attr_setstack(&attr, g_stack, sizeof g_stack) == 0 &&
      pthread_create(&thread, &attr, run_job, &j) == 0 &&
      pthread_join(thread, nullptr) == 0) {
    std::size_t untouched = 0;
    while (untouched < sizeof g_stack && g_stack[untouched] == kPaint) ++untouched;
    used = sizeof g_stack - untouched;
  }
  pthread_attr_destroy(&attr);
  return used;
}

void empty_job() { g_sink = g_sink + 1; }

template <class Grid, class Planner>
void full_plans(Grid& grid, mpso::ReachScratch<Grid>& scratch, Planner& planner, typename Planner::Scratch& guide, std::uint32_t seeds,
                std::uint16_t iterations, mpso::FlyableStore* fly) {
  for (const mpso::EnvironmentSpec* env : {&mpso::kPaperEnv1, &mpso::kPaperEnv2}) {
    for (int pi = 0; pi < 3; ++pi) {
      for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
        if (mpso::load_environment(*env, grid) != mpso::Status::kOk) return;
        if (grid.inflate(static_cast<int>(seed) - 1) != mpso::Status::kOk) return;
        g_sink += static_cast<int>(mpso::check_reachable(grid, env->start, env->goal, scratch));
        mpso::Params p = pi == 0 ? mpso::paper_preset() : pi == 1 ? mpso::tuned_preset() : mpso::plain_pso_preset();
        p.particles = static_cast<std::uint16_t>(Planner::kMaxParticles);
        p.waypoints = static_cast<std::uint16_t>(Planner::kMaxWaypoints);
        p.max_iterations = iterations;
        p.guide_after = 1;  // with the guide route's scratch: its wave and tracing are on the stack too
        g_sink += static_cast<int>(planner.plan(grid, env->start, env->goal, p, seed, &guide));
        g_sink += static_cast<int>(planner.best_point(1).x());
        if (fly == nullptr) continue;
        // With flight limits and the lattice: its pass, its A* and its route on the stack too.
        p.max_climb_deg = 40.0F;
        p.max_descent_deg = 30.0F;
        p.max_turn_deg = 75.0F;
        g_sink += static_cast<int>(planner.plan(grid, env->start, env->goal, p, seed, &guide, fly));
        g_sink += static_cast<int>(planner.best_point(1).x());
      }
    }
  }
}

void paper_job() { full_plans(g_paper_grid, g_paper_scratch, g_paper_planner, g_paper_guide, 3U, 40U, g_paper_fly.get()); }
void large_job() { full_plans(g_large_grid, g_large_scratch, g_large_planner, g_large_guide, 1U, 10U, nullptr); }

void check_depth(const char* what, void (*job)(), std::size_t bound) {
  const std::size_t base = painted_depth(empty_job);
  const std::size_t depth = painted_depth(job);
  REQUIRE(base > 0U);
  REQUIRE(depth >= base);
  const std::size_t used = depth - base;
  MESSAGE(std::string(what) << ": worst stack of a full plan " << used << " bytes (bound " << bound << ", thread overhead "
               << base << ", instrumented build: " << MPSO_STACK_INSTRUMENTED << ")");
  CHECK(depth < kStackBytes);  // the paint was never exhausted: the number is real
#if !MPSO_STACK_INSTRUMENTED
  CHECK(used <= bound);
#endif
}

}  // namespace

TEST_CASE("stack: a full plan of the paper configuration stays under its documented bound") {
  check_depth("Planner<25^3, 10, 8>", paper_job, kPaperPlanStackBound);
}

TEST_CASE("stack: a full plan of a large configuration stays under its documented bound") {
  check_depth("Planner<64^3, 32, 64>", large_job, kLargePlanStackBound);
}
