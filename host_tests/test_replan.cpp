// Replanning after the map changed (Planner::replan_start): the path ahead
// kept when the change misses it, a detour when a box cuts it, a full plan
// when a detour cannot do, a proof when the goal is sealed off, the same
// bits stepped and in one call, and every refusal with no path behind.
// Every answer's path is checked independently (planner_path_check.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "mpso/mpso.hpp"
#include "support/planner_path_check.hpp"

namespace {

// Small types: the suite also runs on a 128 KB target.
using Grid = mpso::OccupancyGrid<20, 20, 20>;
using Planner = mpso::Planner<Grid, 10, 12>;

Grid g_grid;
Planner::Scratch g_guide;
Planner g_planner;
Planner g_cold;

const mpso::Cell kStart{1, 1, 1};
const mpso::Cell kGoal{18, 17, 16};

// Two towers between start and goal, so the path bends.
void load_world() {
  REQUIRE(g_grid.reset(20, 20, 20) == mpso::Status::kOk);
  g_grid.fill_box(mpso::CellBox{{6, 3, 0}, {8, 9, 14}});
  g_grid.fill_box(mpso::CellBox{{11, 9, 0}, {13, 16, 12}});
}

// The point at fraction f of the planner's path.
mpso::Vec3 point_at(const Planner& p, float f) {
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  return mpso::point_along(pts, mpso::best_points(p, pts, Planner::kMaxPathPoints), f);
}

mpso::CellBox box_around(const mpso::Cell& c, int r) {
  return mpso::CellBox{{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}};
}

bool same_bits(const Planner& a, const Planner& b) {
  if (a.best_point_count() != b.best_point_count()) return false;
  for (int i = 0; i < a.best_point_count(); ++i) {
    const mpso::Vec3 pa = a.best_point(i), pb = b.best_point(i);
    if (std::memcmp(pa.data(), pb.data(), sizeof(float) * 3U) != 0) return false;
  }
  return true;
}

// Plans start to goal and returns the vehicle's cell at 30 % of the path.
mpso::Cell plan_and_fly(const mpso::Params& params) {
  load_world();
  REQUIRE(g_planner.plan(g_grid, kStart, kGoal, params, 1U, &g_guide) == mpso::Status::kOk);
  const mpso::Cell from = mpso::cell_at(point_at(g_planner, 0.3F));
  REQUIRE_FALSE(g_grid.blocked(from));
  return from;
}

}  // namespace

TEST_CASE("replan: a change away from the path keeps the path ahead, only refined") {
  const mpso::Params params = mpso::tuned_preset();
  const mpso::Cell from = plan_and_fly(params);
  mpso::Vec3 old_path[Planner::kMaxPathPoints];
  const int old_count = mpso::best_points(g_planner, old_path, Planner::kMaxPathPoints);
  g_grid.fill_box(mpso::CellBox{{17, 1, 1}, {18, 2, 2}});  // far from the path
  CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
  CHECK(g_planner.replan_kind() == Planner::Replan::kKept);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kPathStillFree);
  // Refinement trials only: n per iteration, no particle, no wave.
  CHECK(g_planner.progress().evaluations <= 2U + static_cast<std::uint32_t>(g_planner.waypoints()) *
                                                     g_planner.progress().iteration);
  const mpso_test::Checked c = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
  CAPTURE(c.why);
  CHECK(c.valid);
  // Kept: every point of the new path within 2 cells of the old one.
  for (int i = 0; i < g_planner.best_point_count(); ++i) {
    const mpso::Vec3 p = g_planner.best_point(i);
    const int k = mpso::nearest_segment(old_path, old_count, p);
    CHECK((p - mpso::nearest_on_segment(p, old_path[k], old_path[k + 1])).norm() <= 2.0F);
  }
}

TEST_CASE("replan: a box across the path ahead is avoided by a detour, about as short as a cold plan") {
  const mpso::Params params = mpso::tuned_preset();
  const mpso::Cell from = plan_and_fly(params);
  const mpso::CellBox box = box_around(mpso::cell_at(point_at(g_planner, 0.55F)), 2);
  g_grid.fill_box(box);
  REQUIRE_FALSE(g_grid.blocked(from));
  CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
  CHECK(g_planner.replan_kind() == Planner::Replan::kRepaired);
  const mpso_test::Checked c = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
  CAPTURE(c.why);
  CHECK(c.valid);
  REQUIRE(g_cold.plan(g_grid, from, kGoal, params, 2U, &g_guide) == mpso::Status::kOk);
  CHECK(g_planner.best_cost().length <= 1.05F * g_cold.best_cost().length);
}

TEST_CASE("replan: stepped or in one call, the same bits") {
  const mpso::Params params = mpso::tuned_preset();
  const mpso::Cell from = plan_and_fly(params);
  const mpso::CellBox box = box_around(mpso::cell_at(point_at(g_planner, 0.55F)), 2);
  g_grid.fill_box(box);
  // g_cold plans the same first path, then replans in steps of one unit.
  load_world();
  REQUIRE(g_cold.plan(g_grid, kStart, kGoal, params, 1U, &g_guide) == mpso::Status::kOk);
  g_grid.fill_box(box);
  REQUIRE(g_planner.replan(g_grid, from, 3U) == mpso::Status::kOk);
  REQUIRE(g_cold.replan_start(g_grid, from, 3U) == mpso::Status::kOk);
  mpso::Status s = mpso::Status::kRunning;
  for (int i = 0; i < 1000000 && s == mpso::Status::kRunning; ++i) s = g_cold.step(1U);
  CHECK(s == mpso::Status::kOk);
  CHECK(same_bits(g_planner, g_cold));
}

TEST_CASE("replan: without a guide scratch the replan widens to a full plan") {
  const mpso::Params params = mpso::tuned_preset();
  load_world();
  REQUIRE(g_planner.plan(g_grid, kStart, kGoal, params, 1U) == mpso::Status::kOk);
  const mpso::Cell from = mpso::cell_at(point_at(g_planner, 0.3F));
  const mpso::CellBox box = box_around(mpso::cell_at(point_at(g_planner, 0.55F)), 2);
  g_grid.fill_box(box);
  REQUIRE_FALSE(g_grid.blocked(from));
  const mpso::Status s = g_planner.replan(g_grid, from, 2U);
  CHECK(g_planner.replan_kind() == Planner::Replan::kWidened);
  if (s == mpso::Status::kOk) {
    const mpso_test::Checked c = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
    CAPTURE(c.why);
    CHECK(c.valid);
  } else {
    CHECK(s == mpso::Status::kNoPathFound);  // the swarm alone, as a cold plan without scratch would
  }
}

TEST_CASE("replan: a goal walled in after the plan is proven unreachable") {
  const mpso::Params params = mpso::tuned_preset();
  const mpso::Cell from = plan_and_fly(params);
  // A shell around the goal, the goal's cell left free.
  g_grid.fill_box(mpso::CellBox{{kGoal.x - 2, kGoal.y - 2, kGoal.z - 2}, {kGoal.x + 1, kGoal.y + 2, kGoal.z + 2}});
  g_grid.fill_box(mpso::CellBox{{kGoal.x - 1, kGoal.y - 1, kGoal.z - 1}, {kGoal.x, kGoal.y + 1, kGoal.z + 1}}, false);
  REQUIRE_FALSE(g_grid.blocked(kGoal));
  CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kUnreachable);
  CHECK(g_planner.progress().stop_reason == mpso::StopReason::kProvenUnreachable);
  static mpso::ReachScratch<Grid> reach;
  CHECK(mpso::check_reachable(g_grid, from, kGoal, reach) == mpso::Status::kUnreachable);
}

TEST_CASE("replan: refusals have their own status and leave no path") {
  static Planner fresh;
  load_world();
  CHECK(fresh.replan_start(g_grid, kStart, 1U) == mpso::Status::kNoEarlierSearch);
  CHECK(fresh.best_point_count() == 2);
  const mpso::Params params = mpso::tuned_preset();
  const mpso::Cell from = plan_and_fly(params);
  CHECK(g_planner.replan_start(g_grid, mpso::Cell{20, 0, 0}, 1U) == mpso::Status::kStartOutsideGrid);
  CHECK(g_planner.status() == mpso::Status::kNotStarted);
  CHECK(g_planner.best_point_count() == 2);
  // Refused once: nothing left to replan from.
  CHECK(g_planner.replan_start(g_grid, from, 1U) == mpso::Status::kNoEarlierSearch);
  plan_and_fly(params);
  g_grid.set(from);
  CHECK(g_planner.replan_start(g_grid, from, 1U) == mpso::Status::kStartBlocked);
  g_grid.set(from, false);
  plan_and_fly(params);
  g_grid.set(kGoal);
  CHECK(g_planner.replan_start(g_grid, from, 1U) == mpso::Status::kGoalBlocked);
  CHECK(g_planner.best_point_count() == 2);
  g_grid.set(kGoal, false);
  plan_and_fly(params);
  CHECK(g_planner.replan_start(g_grid, kGoal, 1U) == mpso::Status::kStartEqualsGoal);
}
