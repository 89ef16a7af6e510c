// Replanning after the map changed (Planner::replan_start): the path ahead
// kept when the change misses it, a detour when a box cuts it, the route
// the last wave gives from the vehicle when it is shorter, a full plan
// when neither can do, a proof when the goal is sealed off, the same
// bits stepped and in one call, and every refusal with no path behind.
// Every answer's path is checked independently (planner_path_check.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "mpso/mpso.hpp"
#include "support/planner_path_check.hpp"
#include "support/suite_planner.hpp"

namespace {

// The suite's one planner (suite_planner.hpp), on a 16^3 extent.
using Grid = mpso_test::SuiteGrid;
using Planner = mpso_test::SuitePlanner;

Grid& g_grid = mpso_test::g_suite_grid;
Planner::Scratch& g_guide = mpso_test::g_suite_guide;
Planner& g_planner = mpso_test::g_suite_planner;

const mpso::Cell kStart{1, 1, 1};
const mpso::Cell kGoal{14, 13, 12};

// Two towers between start and goal, so the path bends.
void load_world() {
  REQUIRE(g_grid.reset(16, 16, 16) == mpso::Status::kOk);
  g_grid.fill_box(mpso::CellBox{{4, 2, 0}, {6, 7, 11}});
  g_grid.fill_box(mpso::CellBox{{9, 7, 0}, {10, 12, 9}});
}

struct Saved {
  int count = 0;
  mpso::Vec3 points[Planner::kMaxPathPoints];
  float length = 0.0F;
};
Saved save(const Planner& p) {
  Saved s;
  s.count = mpso::best_points(p, s.points, Planner::kMaxPathPoints);
  s.length = p.best_cost().length;
  return s;
}

// The point at fraction f of the planner's path.
mpso::Vec3 point_at(const Planner& p, float f) {
  mpso::Vec3 pts[Planner::kMaxPathPoints];
  return mpso::point_along(pts, mpso::best_points(p, pts, Planner::kMaxPathPoints), f);
}

mpso::CellBox box_around(const mpso::Cell& c, int r) {
  return mpso::CellBox{{c.x - r, c.y - r, c.z - r}, {c.x + r, c.y + r, c.z + r}};
}

bool same_bits(const Saved& a, const Planner& b) {
  if (a.count != b.best_point_count()) return false;
  for (int i = 0; i < a.count; ++i) {
    const mpso::Vec3 pb = b.best_point(i);
    if (std::memcmp(a.points[i].data(), pb.data(), sizeof(float) * 3U) != 0) return false;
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

// The replanned path checked independently; then a cold plan from `from`
// on the same grid: the replanned length at most `ratio` times its length.
void check_valid_near_cold(const mpso::Cell& from, const mpso::Params& params, float ratio) {
  const mpso_test::Checked c = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
  CAPTURE(c.why);
  CHECK(c.valid);
  const float replanned = g_planner.best_cost().length;
  REQUIRE(g_planner.plan(g_grid, from, kGoal, params, 2U, &g_guide) == mpso::Status::kOk);
  CHECK(replanned <= ratio * g_planner.best_cost().length);
}

// A wave to another goal in the suite's scratch: the planner's last wave is
// gone, so a replan cannot retrace it.
void overwrite_wave() {
  const mpso::Cell elsewhere{1, 14, 14};
  mpso::GuideSeeder<Grid, Planner::kMaxWaypoints> other;
  other.reset(&g_guide);
  other.begin(g_grid, elsewhere, kStart, 0);
  mpso::Vec3 route[Planner::kMaxWaypoints];
  REQUIRE(other.take_route(kStart, elsewhere, route) >= 0);
}

}  // namespace

// One test case: doctest registers each case on the heap at start-up, and
// the STM32F405 image has little heap left beside the suite's statics.
TEST_CASE("replan after the map changed") {
  SUBCASE("a change away from the path keeps the path ahead, only refined") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);
    overwrite_wave();  // (with the wave held, the route it gives from `from` competes: below)
    mpso::Vec3 old_path[Planner::kMaxPathPoints];
    const int old_count = mpso::best_points(g_planner, old_path, Planner::kMaxPathPoints);
    g_grid.fill_box(mpso::CellBox{{13, 1, 1}, {14, 2, 2}});  // far from the path
    CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
    CHECK(g_planner.replan_kind() == Planner::Replan::kKept);
    CHECK(g_planner.progress().stop_reason == mpso::StopReason::kPathStillFree);
    // Refinement trials only, on the waypoints next to the vehicle: no
    // particle, no wave.
    CHECK(g_planner.progress().evaluations <=
          2U + static_cast<std::uint32_t>(Planner::kKeptRefined) * g_planner.progress().iteration);
    const mpso_test::Checked c = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
    CAPTURE(c.why);
    CHECK(c.valid);
    // Kept: every point of the new path within 2 cells of the old one, and
    // past the refined waypoints on it (the old points and midpoints of its
    // segments).
    for (int i = 0; i < g_planner.best_point_count(); ++i) {
      const mpso::Vec3 p = g_planner.best_point(i);
      const int k = mpso::nearest_segment(old_path, old_count, p);
      const float off = (p - mpso::nearest_on_segment(p, old_path[k], old_path[k + 1])).norm();
      CHECK(off <= 2.0F);
      if (i > Planner::kKeptRefined) CHECK(off <= 1e-4F);
    }
  }

  SUBCASE("beside a kept path, a retraced route in the same corridor is not refined") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);  // the wave held: the route it gives from `from` is traced
    g_grid.fill_box(mpso::CellBox{{13, 1, 1}, {14, 2, 2}});
    CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
    CHECK(g_planner.replan_kind() == Planner::Replan::kKept);
    // The path ahead and the retraced route's evaluations, then trials on
    // the kept path's first waypoints only.
    CHECK(g_planner.progress().evaluations <=
          2U + 1U + static_cast<std::uint32_t>(Planner::kKeptRefined) * g_planner.progress().iteration);
    check_valid_near_cold(from, params, 1.01F);
  }

  // How far one route strays from another: the vertices' distances to the
  // other polyline, against dense samples of it.
  SUBCASE("corridor_gap2 against sampled distances") {
    mpso::Xorshift32 rng(7U);
    for (int trial = 0; trial < 200; ++trial) {
      mpso::Vec3 a[6], b[5];
      for (mpso::Vec3& p : a) p = mpso::Vec3(rng.uniform(0.0F, 20.0F), rng.uniform(0.0F, 20.0F), rng.uniform(0.0F, 20.0F));
      for (mpso::Vec3& p : b) p = mpso::Vec3(rng.uniform(0.0F, 20.0F), rng.uniform(0.0F, 20.0F), rng.uniform(0.0F, 20.0F));
      const auto sampled = [](const mpso::Vec3* p, int np, const mpso::Vec3* q, int nq) {
        float worst = 0.0F;
        for (int i = 0; i < np; ++i) {
          float best = 1e30F;
          for (int k = 0; k + 1 < nq; ++k)
            for (int s = 0; s <= 400; ++s) {
              const mpso::Vec3 on = q[k] + (static_cast<float>(s) / 400.0F) * (q[k + 1] - q[k]);
              best = std::fmin(best, (p[i] - on).norm());
            }
          worst = std::fmax(worst, best);
        }
        return worst;
      };
      const float brute = std::fmax(sampled(a, 6, b, 5), sampled(b, 5, a, 6));
      const auto pa = [&a](int i) { return a[i]; };
      const auto pb = [&b](int i) { return b[i]; };
      const float gap = std::sqrt(mpso::corridor_gap2(pa, 6, pb, 5));
      CHECK(gap <= brute + 1e-3F);
      CHECK(gap >= brute - 0.1F);  // samples at most 35 / 400 cells apart: 0.05 off at most
      CHECK(mpso::corridor_gap2(pa, 6, pb, 5) == mpso::corridor_gap2(pb, 5, pa, 6));
    }
  }

  SUBCASE("a box across the path ahead is avoided by a detour, about as short as a cold plan") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);
    const mpso::CellBox box = box_around(mpso::cell_at(point_at(g_planner, 0.55F)), 2);
    g_grid.fill_box(box);
    REQUIRE_FALSE(g_grid.blocked(from));
    CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
    CHECK(g_planner.replan_kind() == Planner::Replan::kRepaired);
    // Within 10 % on this small world (the bar, 5 % on 64^3 cities, is bench/replan/run.py's).
    check_valid_near_cold(from, params, 1.10F);
  }

  // A wall across the path with a gap far from the cut: the detour's wave
  // finds no route near the cut's ends, then finds the gap over the grid.
  SUBCASE("a wall, a far gap") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);
    const mpso::Cell c = mpso::cell_at(point_at(g_planner, 0.55F));
    REQUIRE(c.x > from.x + 1);
    g_grid.fill_box(mpso::CellBox{{c.x, 0, 0}, {c.x, 15, 15}});
    g_grid.fill_box(mpso::CellBox{{c.x, 0, 14}, {c.x, 1, 15}}, false);  // the gap, a corner of the wall
    overwrite_wave();  // no retraced route: the detour alone
    REQUIRE(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
    CHECK(g_planner.replan_kind() == Planner::Replan::kRepaired);
    const mpso_test::Checked v = mpso_test::check_planner_path(g_grid, g_planner, from, kGoal);
    CAPTURE(v.why);
    CHECK(v.valid);
  }

  SUBCASE("stepped or in one call, the same bits") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);
    const mpso::CellBox box = box_around(mpso::cell_at(point_at(g_planner, 0.55F)), 2);
    g_grid.fill_box(box);
    REQUIRE(g_planner.replan(g_grid, from, 3U) == mpso::Status::kOk);
    const Saved one_call = save(g_planner);
    // The same first plan again, then the replan in steps of one unit.
    load_world();
    REQUIRE(g_planner.plan(g_grid, kStart, kGoal, params, 1U, &g_guide) == mpso::Status::kOk);
    g_grid.fill_box(box);
    REQUIRE(g_planner.replan_start(g_grid, from, 3U) == mpso::Status::kOk);
    mpso::Status s = mpso::Status::kRunning;
    for (int i = 0; i < 1000000 && s == mpso::Status::kRunning; ++i) s = g_planner.step(1U);
    CHECK(s == mpso::Status::kOk);
    CHECK(same_bits(one_call, g_planner));
  }

  SUBCASE("without a guide scratch the replan widens to a full plan") {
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

  SUBCASE("a goal walled in after the plan is proven unreachable") {
    const mpso::Params params = mpso::tuned_preset();
    const mpso::Cell from = plan_and_fly(params);
    // A shell around the goal, the goal's cell left free.
    g_grid.fill_box(mpso::CellBox{{kGoal.x - 2, kGoal.y - 2, kGoal.z - 2}, {kGoal.x + 1, kGoal.y + 2, kGoal.z + 2}});
    g_grid.fill_box(mpso::CellBox{{kGoal.x - 1, kGoal.y - 1, kGoal.z - 1}, {kGoal.x, kGoal.y + 1, kGoal.z + 1}}, false);
    REQUIRE_FALSE(g_grid.blocked(kGoal));
    CHECK(g_planner.replan(g_grid, from, 2U) == mpso::Status::kUnreachable);
    CHECK(g_planner.progress().stop_reason == mpso::StopReason::kProvenUnreachable);
    CHECK(mpso::check_reachable(g_grid, from, kGoal, mpso_test::g_suite_reach) == mpso::Status::kUnreachable);
  }

  // A held wave traced from another cell gives the route a new wave gives
  // there; on a changed map, a free route or none.
  SUBCASE("a held wave, retraced") {
    using Seeder = mpso::GuideSeeder<Grid, Planner::kMaxWaypoints>;
    load_world();
    const mpso::Cell c{8, 8, 12};  // nearer the goal than the start: the wave to the start labelled it
    REQUIRE_FALSE(g_grid.blocked(c));
    mpso::Vec3 fresh[Planner::kMaxWaypoints];
    Seeder seeder;
    seeder.reset(&g_guide);
    seeder.begin(g_grid, kGoal, c, 1);
    const int fresh_n = seeder.take_route(c, kGoal, fresh);
    REQUIRE(fresh_n >= 0);
    seeder.begin(g_grid, kGoal, kStart, 1);
    mpso::Vec3 route[Planner::kMaxWaypoints];
    REQUIRE(seeder.take_route(kStart, kGoal, route) >= 0);
    CHECK(seeder.holds_wave_to(g_grid, kGoal));
    CHECK_FALSE(seeder.holds_wave_to(g_grid, mpso::Cell{14, 13, 11}));
    seeder.begin_retrace(g_grid, c);
    mpso::Vec3 traced[Planner::kMaxWaypoints];
    REQUIRE(seeder.take_retrace(c, traced) == fresh_n);
    for (int k = 0; k < fresh_n; ++k) CHECK(traced[k] == fresh[k]);
    // A box across that route: traced on the edited grid, the labels give a
    // collision-free route or none, never one through the box.
    const mpso::Vec3 mid = fresh_n > 0 ? fresh[fresh_n / 2] : mpso::Vec3(0.5F * (mpso::cell_centre(c) + mpso::cell_centre(kGoal)));
    g_grid.fill_box(box_around(mpso::cell_at(mid), 1));
    REQUIRE_FALSE(g_grid.blocked(c));
    CHECK(seeder.holds_wave_to(g_grid, kGoal));
    seeder.begin_retrace(g_grid, c);
    const int m = seeder.take_retrace(c, traced);
    CHECK(m <= Planner::kMaxWaypoints);
    mpso::Vec3 last = mpso::cell_centre(c);
    for (int k = 0; k < m; ++k) {
      CHECK(mpso::segment_free(g_grid, last, traced[k]));
      last = traced[k];
    }
    if (m >= 0) CHECK(mpso::segment_free(g_grid, last, mpso::cell_centre(kGoal)));
  }

  // The held wave's route from the vehicle competes with the way back onto
  // the path, and is flown where it is shorter.
  SUBCASE("a vehicle blown off its path") {
    const mpso::Params params = mpso::tuned_preset();
    int rerouted = 0;
    for (int f = 0; f < 8; ++f) {  // 3 cells off, towards each corner
      const mpso::Cell on = plan_and_fly(params);
      const mpso::Cell from{on.x + (f & 1 ? 3 : -3), on.y + (f & 2 ? 3 : -3), on.z + (f & 4 ? 3 : -3)};
      if (!g_grid.contains(from) || g_grid.blocked(from)) continue;
      CAPTURE(f);
      REQUIRE(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
      const bool was_rerouted = g_planner.replan_kind() == Planner::Replan::kRerouted;
      rerouted += was_rerouted ? 1 : 0;
      CHECK(g_planner.replan_kind() != Planner::Replan::kWidened);
      check_valid_near_cold(from, params, 1.05F);
      if (!was_rerouted) continue;
      // The same replan once another wave has used the scratch: nothing to retrace.
      plan_and_fly(params);
      overwrite_wave();
      REQUIRE(g_planner.replan(g_grid, from, 2U) == mpso::Status::kOk);
      CHECK(g_planner.replan_kind() != Planner::Replan::kRerouted);
    }
    CHECK(rerouted >= 1);
  }

  SUBCASE("refusals have their own status and leave no path") {
    load_world();
    // A refused start leaves nothing to replan from (as a planner never used).
    CHECK(g_planner.start(g_grid, kStart, kStart, mpso::tuned_preset(), 1U, &g_guide) == mpso::Status::kStartEqualsGoal);
    CHECK(g_planner.replan_start(g_grid, kStart, 1U) == mpso::Status::kNoEarlierSearch);
    CHECK(g_planner.best_point_count() == 2);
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
}
