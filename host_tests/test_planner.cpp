// The planner against independent path validation, plus its contract:
// determinism, incremental stepping, bounded steps and every error status.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "mpso/mpso.hpp"
#include "support/planner_path_check.hpp"
#include "support/suite_planner.hpp"
#include "support/path_validator.hpp"

#ifndef MPSO_TEST_SEEDS
#define MPSO_TEST_SEEDS 20
#endif

namespace {

using Grid = mpso_test::SuiteGrid;
using Planner = mpso_test::SuitePlanner;

// Static storage: the planner and grids are too big for a target's test stack.
Grid& g_grid = mpso_test::g_suite_grid;
mpso::ReachScratch<Grid>& g_scratch = mpso_test::g_suite_reach;
// One guide scratch for every test that lends one: the suite also runs on a
// 128 KB target (stm32f405), where a copy per test does not fit.
Planner::Scratch& g_guide_scratch = mpso_test::g_suite_guide;
Planner& g_planner = mpso_test::g_suite_planner;
Planner g_other;

using mpso_test::Checked;

Checked check_path(const Grid& grid, const Planner& p, const mpso::Cell& s, const mpso::Cell& d) {
  return mpso_test::check_planner_path(grid, p, s, d);
}

bool same_bits(const Planner& a, const Planner& b) {
  if (a.best_point_count() != b.best_point_count()) return false;
  for (int i = 0; i < a.best_point_count(); ++i) {
    const mpso::Vec3 pa = a.best_point(i), pb = b.best_point(i);
    if (std::memcmp(pa.data(), pb.data(), sizeof(float) * 3U) != 0) return false;
  }
  const float la = a.best_cost().length, lb = b.best_cost().length;
  return std::memcmp(&la, &lb, sizeof(float)) == 0;
}

double straight_length(const mpso::Cell& s, const mpso::Cell& d) {
  const double dx = d.x - s.x, dy = d.y - s.y, dz = d.z - s.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

TEST_CASE("paper environments: every seed gives a valid path, both presets") {
  const mpso::EnvironmentSpec* envs[] = {&mpso::kPaperEnv1, &mpso::kPaperEnv2};
  const mpso::Params presets[] = {mpso::paper_preset(), mpso::tuned_preset()};
  for (const mpso::EnvironmentSpec* env : envs) {
    REQUIRE(mpso::load_environment(*env, g_grid) == mpso::Status::kOk);
    // The straight line is blocked, so the planner must really plan.
    CHECK_FALSE(mpso::segment_free(g_grid, mpso::cell_centre(env->start), mpso::cell_centre(env->goal)));
    for (const mpso::Params& params : presets) {
      for (std::uint32_t seed = 1; seed <= MPSO_TEST_SEEDS; ++seed) {
        CAPTURE(env->name);
        CAPTURE(seed);
        CAPTURE(params.refine_gbest);
        REQUIRE(g_planner.plan(g_grid, env->start, env->goal, params, seed) == mpso::Status::kOk);
        const Checked c = check_path(g_grid, g_planner, env->start, env->goal);
        CAPTURE(c.why);
        REQUIRE(c.valid);
        CHECK(c.length > straight_length(env->start, env->goal));
        // The paper's printed parameters (w = 0.02) can settle on long detours;
        // the tuned preset must stay close to the straight line.
        CHECK(c.length < (params.refine_gbest ? 1.5 : 3.0) * straight_length(env->start, env->goal));
      }
    }
  }
}

TEST_CASE("the tuned preset beats the paper preset on paper-env2") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == mpso::Status::kOk);
  double paper = 0.0, tuned = 0.0, paper_evals = 0.0, tuned_evals = 0.0;
  for (std::uint32_t seed = 1; seed <= MPSO_TEST_SEEDS; ++seed) {
    REQUIRE(g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::paper_preset(), seed) ==
            mpso::Status::kOk);
    paper += static_cast<double>(g_planner.best_cost().length);
    paper_evals += g_planner.progress().evaluations;
    REQUIRE(g_planner.plan(g_grid, mpso::kPaperEnv2.start, mpso::kPaperEnv2.goal, mpso::tuned_preset(), seed) ==
            mpso::Status::kOk);
    tuned += static_cast<double>(g_planner.best_cost().length);
    tuned_evals += g_planner.progress().evaluations;
  }
  CAPTURE(paper);
  CAPTURE(tuned);
  CAPTURE(paper_evals);
  CAPTURE(tuned_evals);
  CHECK(tuned < paper);
  CHECK(tuned_evals < paper_evals);
}

TEST_CASE("same seed, same waypoints to the bit; other seeds differ") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv2.start, d = mpso::kPaperEnv2.goal;
  int differing = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    REQUIRE(g_planner.plan(g_grid, s, d, mpso::tuned_preset(), seed) == mpso::Status::kOk);
    REQUIRE(g_other.plan(g_grid, s, d, mpso::tuned_preset(), seed) == mpso::Status::kOk);
    CHECK(same_bits(g_planner, g_other));
    REQUIRE(g_other.plan(g_grid, s, d, mpso::tuned_preset(), seed + 100U) == mpso::Status::kOk);
    differing += same_bits(g_planner, g_other) ? 0 : 1;
  }
  CHECK(differing == 5);
}

TEST_CASE("step(budget) reaches the same result as plan(), never exceeding its budget") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv1.start, d = mpso::kPaperEnv1.goal;
  const mpso::Params params = mpso::tuned_preset();
  REQUIRE(g_other.plan(g_grid, s, d, params, 42U) == mpso::Status::kOk);
  for (std::uint32_t budget : {1U, 3U, 7U, 64U}) {
    CAPTURE(budget);
    REQUIRE(g_planner.start(g_grid, s, d, params, 42U) == mpso::Status::kOk);
    CHECK(g_planner.status() == mpso::Status::kRunning);
    mpso::Status st = mpso::Status::kRunning;
    std::uint32_t calls = 0;
    while (st == mpso::Status::kRunning && calls < 100000U) {
      const std::uint32_t before = g_planner.progress().evaluations;
      st = g_planner.step(budget);
      const std::uint32_t after = g_planner.progress().evaluations;
      REQUIRE(after - before <= budget);
      REQUIRE(after > before);  // every call makes progress until the end
      ++calls;
      // The best path so far is always readable and starts and ends right.
      REQUIRE(g_planner.best_point(0) == mpso::cell_centre(s));
      REQUIRE(g_planner.best_point(g_planner.best_point_count() - 1) == mpso::cell_centre(d));
    }
    CHECK(st == mpso::Status::kOk);
    CHECK(same_bits(g_planner, g_other));
    CHECK(g_planner.progress().evaluations == g_other.progress().evaluations);
    CHECK(g_planner.step(budget) == mpso::Status::kOk);  // finished stays finished
  }
}

TEST_CASE("the search stops by the error factor, the iteration cap or the evaluation cap") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv1.start, d = mpso::kPaperEnv1.goal;
  mpso::Params p = mpso::paper_preset();
  REQUIRE(g_planner.plan(g_grid, s, d, p, 5U) == mpso::Status::kOk);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kConverged);
  CHECK(g_planner.progress().iteration < p.max_iterations);

  p.stop_on_error_factor = false;
  p.max_iterations = 30;
  REQUIRE(g_planner.plan(g_grid, s, d, p, 5U) == mpso::Status::kOk);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kIterationLimit);
  CHECK(g_planner.progress().iteration == 30);
  CHECK(g_planner.progress().evaluations == 10U + 30U * 10U);

  p.max_evaluations = 55;
  REQUIRE(g_planner.plan(g_grid, s, d, p, 5U) == mpso::Status::kOk);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kEvaluationLimit);
  CHECK(g_planner.progress().evaluations == 55U);
}

TEST_CASE("every invalid start reports its own status") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == mpso::Status::kOk);
  const mpso::Params p = mpso::tuned_preset();
  const mpso::Cell d = mpso::kPaperEnv2.goal;
  CHECK(g_planner.plan(g_grid, {-1, 2, 2}, d, p, 1U) == mpso::Status::kStartOutsideGrid);
  CHECK(g_planner.plan(g_grid, {2, 2, 25}, d, p, 1U) == mpso::Status::kStartOutsideGrid);
  CHECK(g_planner.plan(g_grid, {2, 2, 2}, {25, 0, 0}, p, 1U) == mpso::Status::kGoalOutsideGrid);
  CHECK(g_planner.plan(g_grid, {12, 12, 5}, d, p, 1U) == mpso::Status::kStartBlocked);
  CHECK(g_planner.plan(g_grid, {2, 2, 2}, {12, 12, 5}, p, 1U) == mpso::Status::kGoalBlocked);
  CHECK(g_planner.plan(g_grid, {2, 2, 2}, {2, 2, 2}, p, 1U) == mpso::Status::kStartEqualsGoal);
  // A refused start leaves the planner not started.
  CHECK(g_planner.status() == mpso::Status::kNotStarted);
  CHECK(g_planner.step(10U) == mpso::Status::kNotStarted);
}

TEST_CASE("non-finite and out-of-range parameters are refused") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv1.start, d = mpso::kPaperEnv1.goal;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const auto refused = [&](mpso::Params p) {
    return g_planner.start(g_grid, s, d, p, 1U) == mpso::Status::kInvalidParameter;
  };
  mpso::Params p = mpso::tuned_preset();
  CHECK(g_planner.start(g_grid, s, d, p, 1U) == mpso::Status::kOk);
  p = mpso::tuned_preset(); p.inertia = nan; CHECK(refused(p));
  p = mpso::tuned_preset(); p.inertia_improved = inf; CHECK(refused(p));
  p = mpso::tuned_preset(); p.c1 = -1.0F; CHECK(refused(p));
  p = mpso::tuned_preset(); p.c2 = nan; CHECK(refused(p));
  p = mpso::tuned_preset(); p.max_speed = 0.0F; CHECK(refused(p));
  p = mpso::tuned_preset(); p.max_speed = inf; CHECK(refused(p));
  p = mpso::tuned_preset(); p.max_speed = nan; CHECK(refused(p));
  p = mpso::tuned_preset(); p.error_factor = nan; CHECK(refused(p));
  p = mpso::tuned_preset(); p.error_factor = 2.0F; CHECK(refused(p));
  p = mpso::tuned_preset(); p.particles = 0; CHECK(refused(p));
  p = mpso::tuned_preset(); p.particles = 11; CHECK(refused(p));  // over Planner capacity 10
  p = mpso::tuned_preset(); p.waypoints = 0; CHECK(refused(p));
  p = mpso::tuned_preset(); p.waypoints = 9; CHECK(refused(p));  // over capacity 8
  p = mpso::tuned_preset(); p.max_iterations = 0; CHECK(refused(p));
  p = mpso::tuned_preset(); p.stall_iterations = 0; CHECK(refused(p));
  p = mpso::tuned_preset(); p.repair_radius = 200; CHECK(refused(p));
}

TEST_CASE("a sealed goal ends in no path, never in a blocked path reported valid") {
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  g_grid.fill_box({{18, 18, 18}, {24, 24, 24}});
  g_grid.set(21, 21, 21, false);  // the goal, enclosed
  const mpso::Cell s{2, 2, 2}, d{21, 21, 21};
  mpso::Params p = mpso::tuned_preset();
  p.max_iterations = 40;
  CHECK(g_planner.plan(g_grid, s, d, p, 3U) == mpso::Status::kNoPathFound);
  CHECK_FALSE(g_planner.best_cost().feasible());
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kIterationLimit);
  CHECK(mpso::check_reachable(g_grid, s, d, g_scratch) == mpso::Status::kUnreachable);
}

TEST_CASE("with guide scratch: walls with small windows are crossed, a sealed goal is proven unreachable") {
  Planner::Scratch& scratch = g_guide_scratch;
  const mpso::Cell s{2, 2, 2}, d{22, 22, 22};
  const mpso::Params p = mpso::tuned_preset();
  for (std::uint32_t world = 1; world <= 5; ++world) {
    // Three walls across x, each with one 2x2 window at a random place.
    REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
    mpso::Xorshift32 rng(world);
    for (int x : {6, 12, 18}) {
      g_grid.fill_box({{x, 0, 0}, {x, 24, 24}});
      const int wy = 1 + static_cast<int>(rng.below(21U)), wz = 1 + static_cast<int>(rng.below(21U));
      g_grid.fill_box({{x, wy, wz}, {x, wy + 1, wz + 1}}, false);
    }
    CAPTURE(world);
    // The swarm alone seldom finds the windows; with the guide route it must.
    REQUIRE(g_planner.plan(g_grid, s, d, p, 1U, &scratch) == mpso::Status::kOk);
    const Checked c = check_path(g_grid, g_planner, s, d);
    CAPTURE(c.why);
    REQUIRE(c.valid);
  }
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  g_grid.fill_box({{18, 18, 18}, {24, 24, 24}});
  g_grid.set(21, 21, 21, false);
  CHECK(g_planner.plan(g_grid, s, {21, 21, 21}, p, 1U, &scratch) == mpso::Status::kUnreachable);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kProvenUnreachable);
  CHECK_FALSE(g_planner.best_cost().feasible());
}

TEST_CASE("with guide scratch: paper environments give valid, shorter paths for every seed") {
  Planner::Scratch& scratch = g_guide_scratch;
  const mpso::EnvironmentSpec* envs[] = {&mpso::kPaperEnv1, &mpso::kPaperEnv2};
  for (const mpso::EnvironmentSpec* env : envs) {
    REQUIRE(mpso::load_environment(*env, g_grid) == mpso::Status::kOk);
    double alone = 0.0, guided = 0.0;
    for (std::uint32_t seed = 1; seed <= MPSO_TEST_SEEDS; ++seed) {
      CAPTURE(env->name);
      CAPTURE(seed);
      REQUIRE(g_planner.plan(g_grid, env->start, env->goal, mpso::tuned_preset(), seed) == mpso::Status::kOk);
      alone += static_cast<double>(g_planner.best_cost().length);
      REQUIRE(g_planner.plan(g_grid, env->start, env->goal, mpso::tuned_preset(), seed, &scratch) == mpso::Status::kOk);
      const Checked c = check_path(g_grid, g_planner, env->start, env->goal);
      CAPTURE(c.why);
      REQUIRE(c.valid);
      guided += c.length;
    }
    CHECK(guided <= alone);
  }
}

namespace {

// A free cell that the best path's segment i crosses (its midpoint's cell),
// other than the start and the goal; false when there is none.
bool cell_on_best_path(const Grid& grid, const Planner& p, const mpso::Cell& s, const mpso::Cell& d, mpso::Cell& out) {
  for (int i = 0; i + 1 < p.best_point_count(); ++i) {
    const mpso::Vec3 a = p.best_point(i), b = p.best_point(i + 1);
    // Lattice coordinates: their half sums are exact in float.
    const mpso::Cell c{static_cast<int>(std::lround(0.5F * (a.x() + b.x()))),
                       static_cast<int>(std::lround(0.5F * (a.y() + b.y()))),
                       static_cast<int>(std::lround(0.5F * (a.z() + b.z())))};
    if (c == s || c == d || grid.blocked(c)) continue;
    out = c;
    return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a grid written during the search ends it with kGridChanged, never kOk through the new obstacle") {
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv2.start, d = mpso::kPaperEnv2.goal;
  const mpso::Params p = mpso::tuned_preset();
  REQUIRE(g_planner.start(g_grid, s, d, p, 42U) == mpso::Status::kOk);
  // Step until the best path is collision-free, with the search still going.
  mpso::Status st = mpso::Status::kRunning;
  for (int i = 0; i < 100000 && st == mpso::Status::kRunning && !g_planner.best_cost().collision_free(); ++i) {
    st = g_planner.step(1U);
  }
  REQUIRE(st == mpso::Status::kRunning);
  REQUIRE(check_path(g_grid, g_planner, s, d).valid);
  mpso::Cell c{};
  REQUIRE(cell_on_best_path(g_grid, g_planner, s, d, c));
  g_grid.set(c);
  REQUIRE_FALSE(check_path(g_grid, g_planner, s, d).valid);  // the best path now crosses the obstacle
  const std::uint32_t done = g_planner.progress().evaluations;
  CHECK(g_planner.status() == mpso::Status::kGridChanged);
  CHECK(g_planner.progress().status == mpso::Status::kGridChanged);
  CHECK(g_planner.step(100U) == mpso::Status::kGridChanged);
  CHECK(g_planner.step(UINT32_MAX) == mpso::Status::kGridChanged);
  CHECK(g_planner.progress().evaluations == done);  // no more work
  // The void path is not handed out: the readers say "no path", as before any evaluation.
  CHECK_FALSE(g_planner.best_cost().collision_free());
  CHECK(g_planner.best_cost().blocked_cells == UINT32_MAX);
  CHECK(g_planner.best_point_count() == 2);
  // A new start on the edited grid plans around the obstacle.
  REQUIRE(g_planner.plan(g_grid, s, d, p, 42U) == mpso::Status::kOk);
  CHECK(check_path(g_grid, g_planner, s, d).valid);
  // A finished search is voided too, by any write (here: a free cell written free).
  g_grid.set(c, false);
  CHECK(g_planner.status() == mpso::Status::kGridChanged);
  CHECK(g_planner.step(1U) == mpso::Status::kGridChanged);
  CHECK_FALSE(g_planner.best_cost().feasible());
  // So is a search whose grid was assigned other contents.
  static Grid other;
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, other) == mpso::Status::kOk);
  REQUIRE(g_planner.plan(g_grid, s, d, p, 42U) == mpso::Status::kOk);
  g_grid = other;
  CHECK(g_planner.status() == mpso::Status::kGridChanged);
}

TEST_CASE("an obstacle on the best path at any moment of any search never ends in kOk") {
  Planner::Scratch& scratch = g_guide_scratch;
  const mpso::Cell s = mpso::kPaperEnv1.start, d = mpso::kPaperEnv1.goal;
  const mpso::Params presets[] = {mpso::paper_preset(), mpso::tuned_preset()};
  int edited = 0;
  for (const mpso::Params& p : presets) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      for (std::uint32_t before_edit : {1U, 10U, 60U, 200U}) {
        REQUIRE(mpso::load_environment(mpso::kPaperEnv1, g_grid) == mpso::Status::kOk);
        REQUIRE(g_planner.start(g_grid, s, d, p, seed, seed % 2U == 0U ? &scratch : nullptr) == mpso::Status::kOk);
        mpso::Status st = g_planner.step(before_edit);
        mpso::Cell c{};
        if (st != mpso::Status::kRunning || !cell_on_best_path(g_grid, g_planner, s, d, c)) continue;
        g_grid.set(c);
        ++edited;
        for (int calls = 0; calls < 100000 && st == mpso::Status::kRunning; ++calls) st = g_planner.step(7U);
        CAPTURE(seed);
        CAPTURE(before_edit);
        CHECK(st == mpso::Status::kGridChanged);
      }
    }
  }
  CHECK(edited >= 24);
}

TEST_CASE("a refused start() clears the last search's progress") {
  Planner::Scratch& scratch = g_guide_scratch;
  REQUIRE(mpso::load_environment(mpso::kPaperEnv2, g_grid) == mpso::Status::kOk);
  const mpso::Cell s = mpso::kPaperEnv2.start, d = mpso::kPaperEnv2.goal;
  mpso::Params p = mpso::tuned_preset();
  REQUIRE(g_planner.plan(g_grid, s, d, p, 3U, &scratch) == mpso::Status::kOk);
  const mpso::Progress last = g_planner.progress();
  REQUIRE(last.iteration > 0U);
  REQUIRE(last.evaluations > 0U);
  REQUIRE(last.stop_reason != mpso::StopReason::kNone);
  REQUIRE(g_planner.waypoints() > 0);
  REQUIRE(g_planner.guide_turns() > 0);
  p.max_speed = std::numeric_limits<float>::quiet_NaN();
  const mpso::Params refused[] = {p, mpso::tuned_preset()};
  const mpso::Cell goals[] = {d, s};  // bad parameters; start equals goal
  for (int i = 0; i < 2; ++i) {
    CAPTURE(i);
    REQUIRE(g_planner.plan(g_grid, s, d, mpso::tuned_preset(), 3U, &scratch) == mpso::Status::kOk);
    REQUIRE(g_planner.start(g_grid, s, goals[i], refused[i], 3U, &scratch) != mpso::Status::kOk);
    const mpso::Progress now = g_planner.progress();
    CHECK(now.status == mpso::Status::kNotStarted);
    CHECK(now.iteration == 0U);
    CHECK(now.evaluations == 0U);
    CHECK(now.stop_reason == mpso::StopReason::kNone);
    CHECK(now.best.blocked_cells == UINT32_MAX);
    CHECK(now.best.length == 0.0F);
    CHECK(g_planner.waypoints() == 0);
    CHECK(g_planner.guide_turns() == 0);
    CHECK(g_planner.best_point_count() == 2);
  }
}
