// Bounded work, refusals and status coverage (issue 5).
//
// The bounds, for a Planner<Grid, MaxParticles, MaxWaypoints> and Params p
// (P = p.particles, W = p.waypoints, I = p.max_iterations, R = p.repair_radius):
//
//   unit of work     = one fitness evaluation: init or move of one particle, or
//                      one refinement trial of one gbest waypoint;
//   step(budget)     <= budget evaluations (step(0) does nothing);
//   plan()           <= P + I * (P + (p.refine_gbest ? W : 0)) evaluations
//                      (P + I * W once a guide route made gbest free and
//                      p.swarm_when_guided is off: no particle moves then),
//                      + 2 when the guide_after fallback traces its two routes
//                      (guide_first routes are evaluated as particles: + 0),
//                      and <= p.max_evaluations when that is not 0;
//   iterations       <= I;
//   one evaluation   = W + 1 segments, each reading at most
//                      8 * (max_segment_events(span) + 1) cells, where
//                      max_segment_events <= (NX + NY + NZ) + 4 for any segment
//                      inside the grid (sum over axes of cells spanned + 1, + 1);
//                      plus, per waypoint that lands in an obstacle, a repair
//                      search of sum_{r=1..R} (2r+1)^3 cells (R <= 16: 166,752);
//   check_reachable  <= 16 E + 1 row-word expansions, E = the extent's row
//                      words (reachability.hpp; counted in test_linear_work.cpp).
//
// Every loop in the core has one of these bounds in sight; the tests below
// measure them (and the fuzzer checks them on arbitrary input).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "mpso/mpso.hpp"
#include "support/counting_grid.hpp"

namespace {

using mpso::Cell;
using mpso::Params;
using mpso::Status;
using Grid = mpso::OccupancyGrid<25, 25, 25>;
using OddGrid = mpso::OccupancyGrid<7, 5, 3>;
using Planner = mpso::Planner<Grid, 10, 8>;
using OddPlanner = mpso::Planner<OddGrid, 4, 3>;

// Static storage: planners and grids are too big for a target's test stack.
Grid g_grid;
mpso::ReachScratch<Grid> g_scratch;
OddGrid g_odd;
Planner g_planner;
Planner::Scratch g_guide;
OddPlanner g_odd_planner;

std::uint64_t plan_evaluation_bound(const Params& p) {
  const std::uint64_t per_iteration = std::uint64_t{p.particles} + (p.refine_gbest ? p.waypoints : 0U);
  return std::uint64_t{p.particles} + std::uint64_t{p.max_iterations} * per_iteration;
}

Params preset(int i) {
  return i == 0 ? mpso::paper_preset() : i == 1 ? mpso::tuned_preset() : mpso::plain_pso_preset();
}

// A wall across x = 3 of the odd grid, with or without a hole.
void odd_wall(bool hole) {
  REQUIRE(g_odd.reset(7, 5, 3) == Status::kOk);
  g_odd.fill_box(mpso::CellBox{{3, 0, 0}, {3, 4, 2}});
  if (hole) g_odd.set(3, 2, 1, false);
}

}  // namespace

TEST_CASE("a plan never does more evaluations or iterations than its documented bound") {
  for (const mpso::EnvironmentSpec* env : {&mpso::kPaperEnv1, &mpso::kPaperEnv2}) {
    REQUIRE(mpso::load_environment(*env, g_grid) == Status::kOk);
    for (int pi = 0; pi < 3; ++pi) {
      for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        Params p = preset(pi);
        p.max_iterations = 60;
        p.stop_on_error_factor = seed % 2U == 0U;  // run to the cap half of the time
        CAPTURE(env->name);
        CAPTURE(pi);
        CAPTURE(seed);
        const Status s = g_planner.plan(g_grid, env->start, env->goal, p, seed);
        CHECK((s == Status::kOk || s == Status::kNoPathFound));
        const mpso::Progress pr = g_planner.progress();
        CHECK(pr.evaluations <= plan_evaluation_bound(p));
        CHECK(pr.iteration <= p.max_iterations);
        if (!p.stop_on_error_factor) {
          // Without the error factor the plan runs to the cap: the bound is reached exactly.
          CHECK(pr.stop_reason == mpso::StopReason::kIterationLimit);
          CHECK(pr.evaluations == plan_evaluation_bound(p));
        }
      }
    }
  }
}

TEST_CASE("with guide scratch: the guide routes add at most two evaluations") {
  // A wall with one 2x2 window: the swarm alone stays blocked, so the
  // guide_after fallback fires and offers its face-move and 26-move routes.
  REQUIRE(g_grid.reset(25, 25, 25) == Status::kOk);
  g_grid.fill_box(mpso::CellBox{{12, 0, 0}, {12, 24, 24}});
  g_grid.fill_box(mpso::CellBox{{12, 3, 20}, {12, 4, 21}}, false);
  int fallbacks = 0;
  for (int first = 0; first < 2; ++first) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      Params p = mpso::tuned_preset();
      p.guide_first = first == 1;
      p.guide_after = 1;
      p.max_iterations = 40;
      p.stop_on_error_factor = seed % 2U == 0U;
      p.swarm_when_guided = seed <= 2U;  // seed 3: iterations after the guide refine gbest only
      CAPTURE(first);
      CAPTURE(seed);
      const Status s = g_planner.plan(g_grid, {2, 20, 2}, {22, 2, 22}, p, seed, &g_guide);
      CHECK(s == Status::kOk);
      const mpso::Progress pr = g_planner.progress();
      CHECK(pr.evaluations <= plan_evaluation_bound(p) + (p.guide_first ? 0U : 2U));
      if (!p.stop_on_error_factor) {
        const std::uint64_t refine_only = std::uint64_t{p.particles} + std::uint64_t{p.max_iterations} * p.waypoints;
        const std::uint64_t expected = !p.guide_first          ? plan_evaluation_bound(p) + 2U
                                       : p.swarm_when_guided ? plan_evaluation_bound(p)
                                                             : refine_only;
        CHECK(pr.evaluations == expected);
        fallbacks += p.guide_first ? 0 : 1;
      }
    }
  }
  CHECK(fallbacks == 2);
}

TEST_CASE("step(budget) never does more than budget evaluations") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == Status::kOk);
  const std::uint32_t budgets[] = {0U, 1U, 2U, 3U, 7U, 10U, 18U, 19U, 100U};
  for (const std::uint32_t budget : budgets) {
    Params p = mpso::tuned_preset();
    p.max_iterations = 30;
    REQUIRE(g_planner.start(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, p, 7U) == Status::kOk);
    CAPTURE(budget);
    Status s = Status::kRunning;
    for (int call = 0; call < 2000 && s == Status::kRunning; ++call) {
      const std::uint32_t before = g_planner.progress().evaluations;
      s = g_planner.step(budget);
      const std::uint32_t done = g_planner.progress().evaluations - before;
      CHECK(done <= budget);
      if (s == Status::kRunning) CHECK(done == budget);  // a running search uses all of it
      if (budget == 0U) {
        CHECK(done == 0U);
        break;
      }
    }
    CHECK(g_planner.progress().evaluations <= plan_evaluation_bound(p));
  }
}

TEST_CASE("max_evaluations caps a plan exactly") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == Status::kOk);
  for (const std::uint32_t cap : {1U, 9U, 10U, 11U, 57U, 300U}) {
    Params p = mpso::tuned_preset();
    p.max_evaluations = cap;
    p.stop_on_error_factor = false;
    CAPTURE(cap);
    const Status s = g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, p, 3U);
    CHECK((s == Status::kOk || s == Status::kNoPathFound));
    CHECK(g_planner.progress().evaluations == cap);
    CHECK(g_planner.progress().stop_reason == mpso::StopReason::kEvaluationLimit);
  }
}

TEST_CASE("a segment reads at most 8 * (max_segment_events + 1) cells") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == Status::kOk);
  const mpso_test::CountingGrid<Grid> counted(g_grid);
  mpso::Xorshift32 rng(42U);
  std::uint64_t worst = 0U;
  for (int i = 0; i < 20000; ++i) {
    // Points anywhere strictly inside the volume, on cell centres, faces or the lattice.
    const auto coord = [&rng](int mode) {
      const auto cell = static_cast<std::int32_t>(rng.below(25U));
      if (mode == 0) return cell * mpso::kLatticeScale;
      if (mode == 1) return cell * mpso::kLatticeScale + mpso::kLatticeScale / 2 - (cell == 24 ? 256 : 0);
      return static_cast<std::int32_t>(rng.below(25U * 256U - 1U)) - 127;
    };
    const int mode = static_cast<int>(rng.below(3U));
    const mpso::LatticePoint a{coord(mode), coord(mode), coord(mode)};
    const mpso::LatticePoint b{coord(mode), coord(mode), coord(mode)};
    counted.reset_reads();
    const std::uint32_t n = mpso::count_blocked_cells(counted, a, b, UINT32_MAX);
    const std::uint32_t events = mpso::max_segment_events(b.x - a.x, b.y - a.y, b.z - a.z);
    CHECK(events <= 25U * 3U + 4U);
    CHECK(counted.reads() <= 8U * (std::uint64_t{events} + 1U));
    CHECK(n <= counted.reads());
    if (counted.reads() > worst) worst = counted.reads();
  }
  MESSAGE("worst cells read by one segment on 25^3: " << worst << " (bound " << 8U * (25U * 3U + 4U + 1U) << ")");
}

TEST_CASE("every invalid parameter is refused with kInvalidParameter and nothing starts") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == Status::kOk);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float denorm = std::numeric_limits<float>::denorm_min();
  struct Bad {
    const char* what;
    void (*apply)(Params&, float);
    float value;
  };
  const auto set_inertia = [](Params& p, float v) { p.inertia = v; };
  const auto set_improved = [](Params& p, float v) { p.inertia_improved = v; };
  const auto set_c1 = [](Params& p, float v) { p.c1 = v; };
  const auto set_c2 = [](Params& p, float v) { p.c2 = v; };
  const auto set_speed = [](Params& p, float v) { p.max_speed = v; };
  const auto set_error = [](Params& p, float v) { p.error_factor = v; };
  const Bad floats[] = {
      {"inertia NaN", set_inertia, nan},        {"inertia +inf", set_inertia, inf},
      {"inertia -inf", set_inertia, -inf},      {"inertia negative", set_inertia, -denorm},
      {"inertia over 8", set_inertia, 8.000001F}, {"inertia huge", set_inertia, 3e38F},
      {"inertia_improved NaN", set_improved, nan}, {"inertia_improved -1", set_improved, -1.0F},
      {"c1 NaN", set_c1, nan},                  {"c1 inf", set_c1, inf},
      {"c1 negative", set_c1, -0.5F},           {"c2 NaN", set_c2, -nan},
      {"c2 over 8", set_c2, 9.0F},              {"max_speed NaN", set_speed, nan},
      {"max_speed 0", set_speed, 0.0F},         {"max_speed -0", set_speed, -0.0F},
      {"max_speed negative", set_speed, -4.0F}, {"max_speed inf", set_speed, inf},
      {"max_speed over limit", set_speed, 8192.001F}, {"error_factor NaN", set_error, nan},
      {"error_factor negative", set_error, -denorm}, {"error_factor over 1", set_error, 1.0000001F},
      {"error_factor inf", set_error, inf},
  };
  for (const Bad& bad : floats) {
    Params p = mpso::tuned_preset();
    bad.apply(p, bad.value);
    CAPTURE(bad.what);
    CHECK(g_planner.start(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, p, 1U) == Status::kInvalidParameter);
    CHECK(g_planner.status() == Status::kNotStarted);
    CHECK(g_planner.step(100U) == Status::kNotStarted);
  }
  struct BadSize {
    const char* what;
    void (*apply)(Params&);
  };
  const BadSize sizes[] = {
      {"particles 0", [](Params& p) { p.particles = 0; }},
      {"particles over capacity", [](Params& p) { p.particles = Planner::kMaxParticles + 1; }},
      {"particles 65535", [](Params& p) { p.particles = 65535; }},
      {"waypoints 0", [](Params& p) { p.waypoints = 0; }},
      {"waypoints over capacity", [](Params& p) { p.waypoints = Planner::kMaxWaypoints + 1; }},
      {"max_iterations 0", [](Params& p) { p.max_iterations = 0; }},
      {"repair_radius over 16", [](Params& p) { p.repair_radius = mpso::kMaxRepairRadius + 1; }},
      {"repair_radius 255", [](Params& p) { p.repair_radius = 255; }},
      {"error-factor stop with no window", [](Params& p) {
         p.stop_on_error_factor = true;
         p.stall_iterations = 0;
       }},
  };
  for (const BadSize& bad : sizes) {
    Params p = mpso::tuned_preset();
    bad.apply(p);
    CAPTURE(bad.what);
    CHECK(g_planner.start(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, p, 1U) == Status::kInvalidParameter);
    CHECK(g_planner.status() == Status::kNotStarted);
  }
  // The limits themselves are accepted.
  Params edge = mpso::paper_preset();
  edge.inertia = 0.0F;
  edge.inertia_improved = mpso::kMaxCoefficient;
  edge.c1 = mpso::kMaxCoefficient;
  edge.c2 = 0.0F;
  edge.max_speed = mpso::kMaxSpeedLimit;
  edge.error_factor = 1.0F;
  edge.repair_radius = mpso::kMaxRepairRadius;
  edge.particles = Planner::kMaxParticles;
  edge.waypoints = Planner::kMaxWaypoints;
  edge.max_iterations = 2;
  CHECK(g_planner.start(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, edge, 1U) == Status::kOk);
  edge.max_speed = denorm;  // tiny but positive
  CHECK(g_planner.start(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, edge, 1U) == Status::kOk);
  // Grid-side refusals.
  CHECK(g_grid.inflate(-1) == Status::kInvalidParameter);
  CHECK(g_grid.inflate(26) == Status::kInvalidParameter);
  CHECK(g_grid.inflate(std::numeric_limits<int>::min()) == Status::kInvalidParameter);
  CHECK(g_grid.reset(0, 25, 25) == Status::kInvalidExtent);
  CHECK(g_grid.reset(25, 26, 25) == Status::kInvalidExtent);
  CHECK(g_grid.reset(25, 25, -1) == Status::kInvalidExtent);
  CHECK(g_grid.extent() == Cell{25, 25, 25});  // a refused reset changes nothing
}

TEST_CASE("every status value has a message, a name, and a call that produces it") {
  bool produced[mpso::kStatusCount] = {};
  const auto saw = [&produced](Status s) {
    REQUIRE(static_cast<unsigned>(s) < mpso::kStatusCount);
    produced[static_cast<unsigned>(s)] = true;
  };
  // Messages and names: present, distinct, not the fallback.
  for (unsigned i = 0; i < mpso::kStatusCount; ++i) {
    const auto s = static_cast<Status>(i);
    CAPTURE(i);
    CHECK(std::string(mpso::status_message(s)) != "unknown status");
    CHECK(std::string(mpso::status_name(s)) != "unknown");
    for (unsigned j = 0; j < i; ++j) {
      CHECK(std::string(mpso::status_message(s)) != mpso::status_message(static_cast<Status>(j)));
      CHECK(std::string(mpso::status_name(s)) != mpso::status_name(static_cast<Status>(j)));
    }
  }
  CHECK(std::string(mpso::status_message(static_cast<Status>(mpso::kStatusCount))) == "unknown status");

  const Params tuned = mpso::tuned_preset();
  OddPlanner& pl = g_odd_planner;
  pl = OddPlanner{};
  saw(pl.step(1U));  // kNotStarted
  CHECK(pl.status() == Status::kNotStarted);
  saw(g_odd.reset(0, 1, 1));  // kInvalidExtent
  odd_wall(true);
  Params small = tuned;
  small.particles = 4;
  small.waypoints = 3;
  saw(pl.start(g_odd, {-1, 0, 0}, {6, 4, 2}, small, 1U));  // kStartOutsideGrid
  saw(pl.start(g_odd, {0, 0, 0}, {7, 4, 2}, small, 1U));   // kGoalOutsideGrid
  saw(pl.start(g_odd, {3, 0, 0}, {6, 4, 2}, small, 1U));   // kStartBlocked
  saw(pl.start(g_odd, {0, 0, 0}, {3, 4, 2}, small, 1U));   // kGoalBlocked
  saw(pl.start(g_odd, {1, 1, 1}, {1, 1, 1}, small, 1U));   // kStartEqualsGoal
  Params nan_params = small;
  nan_params.c1 = std::numeric_limits<float>::quiet_NaN();
  saw(pl.start(g_odd, {0, 0, 0}, {6, 4, 2}, nan_params, 1U));  // kInvalidParameter
  REQUIRE(pl.start(g_odd, {0, 0, 0}, {6, 4, 2}, small, 1U) == Status::kOk);
  saw(pl.step(1U));  // kRunning
  Status s = Status::kRunning;
  for (int i = 0; i < 10000 && s == Status::kRunning; ++i) s = pl.step(1000U);  // bounded: a hang fails
  saw(s);  // kOk through the hole
  CHECK(s == Status::kOk);
  odd_wall(false);
  static mpso::ReachScratch<OddGrid> scratch;
  saw(mpso::check_reachable(g_odd, {0, 0, 0}, {6, 4, 2}, scratch));  // kUnreachable
  Params few = small;
  few.max_iterations = 5;
  saw(pl.plan(g_odd, {0, 0, 0}, {6, 4, 2}, few, 1U));  // kNoPathFound (or kUnreachable, proven)
  // A serpentine whose guide route turns more often than the 3 waypoints allow.
  REQUIRE(g_odd.reset(7, 5, 1) == Status::kOk);
  g_odd.fill_box(mpso::CellBox{{1, 0, 0}, {1, 3, 0}});
  g_odd.fill_box(mpso::CellBox{{3, 1, 0}, {3, 4, 0}});
  g_odd.fill_box(mpso::CellBox{{5, 0, 0}, {5, 3, 0}});
  static OddPlanner::Scratch guide;
  s = pl.plan(g_odd, {0, 0, 0}, {6, 0, 0}, few, 1U, &guide);
  saw(s);
  CHECK(s == Status::kRouteOverCapacity);
  CHECK(pl.guide_turns() > OddPlanner::kMaxWaypoints);
  CHECK(pl.waypoints() == OddPlanner::kMaxWaypoints);
  // Two cells straight up in an empty grid with a 1 degree climb limit: four
  // segments of at most 8.7 cells each cannot gain 2 cells (that takes 115).
  REQUIRE(g_odd.reset(7, 5, 3) == Status::kOk);
  Params steep = small;
  steep.max_climb_deg = 1.0F;
  s = pl.plan(g_odd, {0, 0, 0}, {0, 0, 2}, steep, 1U, &guide);
  saw(s);
  CHECK(s == Status::kFlyableUndecided);  // no lattice store lent: no proof either way
  // A floor with a one-cell hole between start and goal: no climb within 40
  // degrees fits through, and the lattice's turn-free pass proves it.
  g_odd.fill_box(mpso::CellBox{{0, 0, 1}, {6, 4, 1}});
  g_odd.set(3, 2, 1, false);
  steep.max_climb_deg = 40.0F;
  static mpso::FlyableScratch<64, 7 * 5 * 3> fly;
  s = pl.plan(g_odd, {0, 0, 0}, {0, 0, 2}, steep, 1U, &guide, fly.get());
  saw(s);
  CHECK(s == Status::kNotFlyable);
  // The grid written under a running search.
  REQUIRE(pl.start(g_odd, {0, 0, 0}, {6, 4, 2}, small, 1U) == Status::kOk);
  REQUIRE(pl.step(1U) == Status::kRunning);
  g_odd.set(3, 2, 1);
  s = pl.step(1U);
  saw(s);
  CHECK(s == Status::kGridChanged);
  // A replan on a planner that never planned.
  static OddPlanner fresh;
  saw(fresh.replan_start(g_odd, {0, 0, 0}, 1U));
  CHECK(fresh.status() == Status::kNotStarted);
  for (unsigned i = 0; i < mpso::kStatusCount; ++i) {
    CAPTURE(mpso::status_name(static_cast<Status>(i)));
    CHECK(produced[i]);
  }
}

// F2 (found by fuzzing, fixed): a refused start() used to leave the previous
// plan readable as a feasible path, possibly from another grid.
TEST_CASE("F2: a refused start() must not leave a feasible old path behind") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == Status::kOk);
  REQUIRE(g_planner.plan(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, mpso::tuned_preset(), 1U) ==
          Status::kOk);
  Params bad = mpso::tuned_preset();
  bad.max_speed = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(g_planner.start(g_grid, mpso::kPaperEnv1.start, mpso::kPaperEnv1.goal, bad, 1U) ==
          Status::kInvalidParameter);
  CHECK(g_planner.status() == Status::kNotStarted);
  CHECK_FALSE(g_planner.best_cost().feasible());
  CHECK(g_planner.best_point_count() == 2);
}

TEST_CASE("check_reachable ends on a serpentine (its worst shape) and on a sealed goal") {
  // Walls at every odd x, each with one gap at alternating ends: the route
  // zig-zags through every column, so the fill needs many sweep pairs; the
  // bound is the cell count, and it must end with the right answer.
  REQUIRE(g_grid.reset(25, 25, 1) == Status::kOk);
  for (int x = 1; x < 25; x += 2) {
    g_grid.fill_box(mpso::CellBox{{x, 0, 0}, {x, 24, 0}});
    g_grid.set(x, (x / 2) % 2 == 0 ? 24 : 0, 0, false);
  }
  CHECK(mpso::check_reachable(g_grid, Cell{0, 0, 0}, Cell{24, 0, 0}, g_scratch) == Status::kOk);
  g_grid.set(23, (23 / 2) % 2 == 0 ? 24 : 0, 0, true);  // close the last gap
  CHECK(mpso::check_reachable(g_grid, Cell{0, 0, 0}, Cell{24, 0, 0}, g_scratch) == Status::kUnreachable);
}
