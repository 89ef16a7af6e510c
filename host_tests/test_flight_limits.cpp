// Flight limits: the float tests of flight_limits.hpp against an independent
// double-precision atan2/acos check, and the planner's contract with limits:
// a returned path within them, kNotFlyable when none is found, bad limits refused.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "mpso/mpso.hpp"
#include "support/flight_check.hpp"
#include "support/path_validator.hpp"
#include "support/suite_planner.hpp"

namespace {

// The suite's grid and guide scratch (suite_planner.hpp: the 128 KB target
// holds one of each beside doctest's heap); a planner of 32 waypoints of its
// own, for the longer routes the limits need.
using Grid = mpso_test::SuiteGrid;
using Planner = mpso::Planner<Grid, 10, 32>;

Grid& g_grid = mpso_test::g_suite_grid;
Planner::Scratch& g_scratch = mpso_test::g_suite_guide;
Planner g_planner;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

mpso::Vec3 lattice_point(mpso::Xorshift32& rng, float span) {
  mpso::Vec3 p;
  for (int a = 0; a < 3; ++a) p(a) = mpso::snap_to_lattice(rng.uniform(-span, span));
  return p;
}

mpso_test::FlightAngles planner_angles(const Planner& p) {
  static double pts[Planner::kMaxPathPoints][3];
  const int n = p.best_point_count();
  for (int i = 0; i < n; ++i) {
    const mpso::Vec3 q = p.best_point(i);
    for (int a = 0; a < 3; ++a) pts[i][a] = q(a);
  }
  return mpso_test::flight_angles(pts, static_cast<std::size_t>(n));
}

bool path_free(const Grid& grid, const Planner& p) {
  const int extent[3] = {grid.extent().x, grid.extent().y, grid.extent().z};
  const auto blocked = [&grid](int x, int y, int z) { return grid.blocked(x, y, z); };
  for (int i = 0; i + 1 < p.best_point_count(); ++i) {
    const mpso::Vec3 a = p.best_point(i), b = p.best_point(i + 1);
    const double pa[3] = {a.x(), a.y(), a.z()}, pb[3] = {b.x(), b.y(), b.z()};
    if (!mpso_test::brute_force_segment_free(blocked, extent, pa, pb, nullptr)) return false;
  }
  return true;
}

mpso::Params limited(float climb, float descent, float turn) {
  mpso::Params p = mpso::tuned_preset();
  p.max_climb_deg = climb;
  p.max_descent_deg = descent;
  p.max_turn_deg = turn;
  return p;
}

// One random case of a limit: its true angle (double precision) and the
// excess FlightLimits gave it.
struct LimitCase {
  double angle;
  float excess;
};

// 4000 cases of `limit` drawn by `draw(t)`: a case over the limit is never
// passed, one more than 0.01 degrees under it never refused, and both
// answers are common.
template <class Draw>
void check_cases_at(float limit, Draw draw) {
  CAPTURE(limit);
  int passed = 0, refused = 0;
  for (int t = 0; t < 4000; ++t) {
    const LimitCase c = draw(t);
    CAPTURE(c.angle);
    if (c.angle > static_cast<double>(limit)) REQUIRE(c.excess > 0.0F);  // never passes a broken limit
    if (c.angle < static_cast<double>(limit) - 0.01) REQUIRE(c.excess == 0.0F);  // and the margin is small
    (c.excess == 0.0F ? passed : refused) += 1;
  }
  CHECK(passed > 10);
  CHECK(refused > 10);
}

// A wall across the grid, 7 cells high: the path must climb over it.
void wall_world() {
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  g_grid.fill_box(mpso::CellBox{{11, 0, 0}, {13, 24, 6}});
}

}  // namespace

TEST_CASE("flight limits: a segment passes exactly when its climb or descent is within the limit") {
  const float limits[] = {10.0F, 30.0F, 40.0F, 60.0F, 85.0F};
  mpso::Xorshift32 rng(7U);
  for (const float limit : limits) {
    const mpso::FlightLimits fl(limit, limit, 0.0F);
    REQUIRE(fl.any());
    check_cases_at(limit, [&rng, &fl, limit](int t) {
      const mpso::Vec3 a = lattice_point(rng, 40.0F);
      mpso::Vec3 b = lattice_point(rng, 40.0F);
      if (t % 2 == 1) {
        // Within 0.02 degrees of the limit, where rounding decides.
        const double hd = std::hypot(static_cast<double>(b.x() - a.x()), static_cast<double>(b.y() - a.y()));
        const double angle = (static_cast<double>(limit) + 0.02 * static_cast<double>(rng.uniform(-1.0F, 1.0F))) / kDeg;
        const double sign = (t % 4 == 1) ? 1.0 : -1.0;
        b.z() = mpso::snap_to_lattice(a.z() + static_cast<float>(sign * hd * std::tan(angle)));
      }
      const double h = std::hypot(static_cast<double>(b.x() - a.x()), static_cast<double>(b.y() - a.y()));
      const double slope = std::fabs(std::atan2(static_cast<double>(b.z() - a.z()), h) * kDeg);
      const float e = fl.segment_excess(a, b);
      CAPTURE(slope);
      REQUIRE(e >= 0.0F);
      return LimitCase{slope, e};
    });
  }
  // Climb and descent are separate limits.
  const mpso::FlightLimits climb_only(40.0F, 0.0F, 0.0F);
  CHECK(climb_only.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(1, 0, 1)) > 0.0F);  // 45 deg up
  CHECK(climb_only.segment_excess(mpso::Vec3(0, 0, 1), mpso::Vec3(1, 0, 0)) == 0.0F);  // 45 deg down
  CHECK(climb_only.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(0, 0, 3)) > 0.0F);  // vertical
  CHECK(climb_only.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(5, 0, 4)) == 0.0F);  // 38.7 deg
  // A steeper segment has the larger excess: the search can rank them.
  CHECK(climb_only.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(1, 0, 3)) >
        climb_only.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(1, 0, 1)));
}

TEST_CASE("flight limits: a turn passes exactly when it is within the limit, acute and obtuse limits") {
  const float limits[] = {20.0F, 75.0F, 90.0F, 120.0F, 170.0F};
  mpso::Xorshift32 rng(11U);
  for (const float limit : limits) {
    const mpso::FlightLimits fl(0.0F, 0.0F, limit);
    REQUIRE(fl.turns());
    check_cases_at(limit, [&rng, &fl, limit](int t) {
      const mpso::Vec3 u = lattice_point(rng, 20.0F);
      mpso::Vec3 v = lattice_point(rng, 20.0F);
      if (t % 2 == 1) {
        // v at the limit's angle from u, give or take 0.02 degrees, in the plane of u and v.
        const double ud[3] = {static_cast<double>(u.x()), static_cast<double>(u.y()), static_cast<double>(u.z())};
        const double vd[3] = {static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z())};
        const double nu2 = ud[0] * ud[0] + ud[1] * ud[1] + ud[2] * ud[2];
        const double k = (ud[0] * vd[0] + ud[1] * vd[1] + ud[2] * vd[2]) / nu2;
        double w[3] = {vd[0] - k * ud[0], vd[1] - k * ud[1], vd[2] - k * ud[2]};
        const double nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), nu = std::sqrt(nu2);
        const double angle = (static_cast<double>(limit) + 0.02 * static_cast<double>(rng.uniform(-1.0F, 1.0F))) / kDeg;
        for (int a = 0; a < 3; ++a) {
          v(a) = mpso::snap_to_lattice(static_cast<float>(10.0 * (std::cos(angle) * ud[a] / nu + std::sin(angle) * w[a] / nw)));
        }
      }
      const Eigen::Vector3d ud = u.cast<double>(), vd = v.cast<double>();
      const double dot = ud.x() * vd.x() + ud.y() * vd.y() + ud.z() * vd.z();
      const double nu = std::sqrt(ud.x() * ud.x() + ud.y() * ud.y() + ud.z() * ud.z());
      const double nv = std::sqrt(vd.x() * vd.x() + vd.y() * vd.y() + vd.z() * vd.z());
      double c = dot / (nu * nv);
      c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
      const double turn = std::acos(c) * kDeg;
      return LimitCase{turn, fl.turn_excess(u, v)};
    });
  }
  const mpso::FlightLimits fl(0.0F, 0.0F, 75.0F);
  CHECK(fl.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(0, 1, 0)) > 0.0F);  // 90 deg
  CHECK(fl.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(1, 1, 0)) == 0.0F);  // 45 deg
  CHECK(fl.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(0, 0, 0)) == 0.0F);  // no direction
  CHECK(fl.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(-1, 0, 0)) > fl.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(0, 1, 0)));
}

TEST_CASE("flight limits: 0 and the upper ends mean no limit") {
  CHECK_FALSE(mpso::FlightLimits().any());
  CHECK_FALSE(mpso::FlightLimits(0.0F, 0.0F, 0.0F).any());
  CHECK_FALSE(mpso::FlightLimits(90.0F, 90.0F, 180.0F).any());
  const mpso::FlightLimits off(0.0F, 0.0F, 0.0F);
  CHECK(off.segment_excess(mpso::Vec3(0, 0, 0), mpso::Vec3(0, 0, 5)) == 0.0F);
  CHECK(off.turn_excess(mpso::Vec3(1, 0, 0), mpso::Vec3(-1, 0, 0)) == 0.0F);
}

TEST_CASE("flight limits: a repeated waypoint cannot hide a turn") {
  // S (0,0,0) -> (5,0,0) -> (5,0,0) -> G (5,5,0): a 90 degree turn at the repeated point.
  mpso::Planner<Grid, 10, 2>::Evaluator eval;
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  eval.reset(g_grid, mpso::Vec3(0, 0, 0), mpso::Vec3(5, 5, 0), 2);
  eval.set_limits(mpso::FlightLimits(0.0F, 0.0F, 75.0F));
  mpso::Planner<Grid, 10, 2>::Waypoints x;
  x.col(0) = mpso::Vec3(5, 0, 0);
  x.col(1) = mpso::Vec3(5, 0, 0);
  CHECK(eval.excess(x) > 0.0F);
  x.col(1) = mpso::Vec3(5, 2, 0);
  CHECK(eval.excess(x) > 0.0F);
  eval.set_limits(mpso::FlightLimits(0.0F, 0.0F, 95.0F));
  CHECK(eval.excess(x) == 0.0F);
}

TEST_CASE("planner with flight limits: the path over a wall stays within them, without limits it does not") {
  wall_world();
  const mpso::Cell s{2, 12, 1}, d{22, 12, 1};
  // The world makes the limits bite: the unconstrained path climbs and turns harder.
  REQUIRE(g_planner.plan(g_grid, s, d, mpso::tuned_preset(), 1U, &g_scratch) == mpso::Status::kOk);
  const mpso_test::FlightAngles free_flight = planner_angles(g_planner);
  CHECK(mpso_test::check_flight_limits(free_flight, 40.0, 30.0, 75.0) != "");
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    const mpso::Status st = g_planner.plan(g_grid, s, d, limited(40.0F, 30.0F, 75.0F), seed, &g_scratch);
    REQUIRE((st == mpso::Status::kOk || st == mpso::Status::kFlyableUndecided));
    if (st != mpso::Status::kOk) continue;
    ++solved;
    CHECK(g_planner.best_cost().feasible());
    CHECK(path_free(g_grid, g_planner));
    const std::string why = mpso_test::check_flight_limits(planner_angles(g_planner), 40.0, 30.0, 75.0);
    CAPTURE(why);
    CHECK(why.empty());
  }
  CHECK(solved >= 4);
}

TEST_CASE("planner with flight limits: a vertical shaft ends with no path; without the lattice store, undecided") {
  // The goal is at the top of a one-cell shaft: every free path ends vertically.
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  g_grid.fill_box(mpso::CellBox{{0, 0, 10}, {24, 24, 20}});
  g_grid.set(mpso::Cell{12, 12, 10}, false);
  for (int z = 10; z <= 20; ++z) g_grid.set(mpso::Cell{12, 12, z}, false);
  const mpso::Cell s{12, 12, 2}, d{12, 12, 22};
  REQUIRE(g_planner.plan(g_grid, s, d, mpso::tuned_preset(), 1U, &g_scratch) == mpso::Status::kOk);
  const mpso::Status st = g_planner.plan(g_grid, s, d, limited(40.0F, 0.0F, 0.0F), 1U, &g_scratch);
  // Only the lattice search (host_tests/flyable) can prove kNotFlyable; none was lent.
  CHECK(st == mpso::Status::kFlyableUndecided);
  CHECK(g_planner.best_cost().collision_free());  // the swarm's path through the shaft, shown, not flyable
  CHECK_FALSE(g_planner.best_cost().feasible());
  CHECK(std::string(mpso::status_name(st)) == "flyable_undecided");
}

TEST_CASE("planner with flight limits: limits off gives the same bits as before limits existed") {
  // The excess is 0 for every path, so the search is the unlimited one.
  wall_world();
  const mpso::Cell s{2, 12, 1}, d{22, 12, 1};
  REQUIRE(g_planner.plan(g_grid, s, d, mpso::tuned_preset(), 3U, &g_scratch) == mpso::Status::kOk);
  Planner other;
  REQUIRE(other.plan(g_grid, s, d, limited(90.0F, 90.0F, 180.0F), 3U, &g_scratch) == mpso::Status::kOk);
  REQUIRE(g_planner.best_point_count() == other.best_point_count());
  for (int i = 0; i < g_planner.best_point_count(); ++i) CHECK(g_planner.best_point(i) == other.best_point(i));
}

TEST_CASE("planner with flight limits: bad limits are refused") {
  wall_world();
  const mpso::Cell s{2, 12, 1}, d{22, 12, 1};
  const float nan = std::nanf("");
  const mpso::Params bad[] = {limited(-1.0F, 0.0F, 0.0F), limited(91.0F, 0.0F, 0.0F), limited(0.0F, 90.5F, 0.0F),
                              limited(0.0F, 0.0F, 181.0F), limited(nan, 0.0F, 0.0F), limited(0.0F, 0.0F, nan)};
  for (const mpso::Params& p : bad) CHECK(g_planner.start(g_grid, s, d, p, 1U, &g_scratch) == mpso::Status::kInvalidParameter);
}

TEST_CASE("turn radius: the core's run test agrees with an independent double tan on random paths") {
  // Random lattice paths, some corners with exactly collinear midpoints
  // (not corners), radius against the path's tightest corner away from the
  // boundary: the excess is 0 exactly when every fillet fits.
  mpso::Xorshift32 rng(90210U);
  using Evaluator = mpso::PathEvaluator<Grid, 6>;
  REQUIRE(g_grid.reset(25, 25, 25) == mpso::Status::kOk);
  int fits = 0, breaks = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Evaluator::Waypoints x;
    mpso::Vec3 pts[8];
    for (int i = 0; i < 8; ++i) pts[i] = lattice_point(rng, 12.0F) + mpso::Vec3(12.0F, 12.0F, 12.0F);
    if (trial % 3 == 0) pts[3] = mpso::Vec3(0.5F * (pts[2] + pts[4]));  // collinear: no corner at 3
    for (int i = 0; i < 6; ++i) x.col(i) = pts[i + 1];
    std::array<double, 3> dp[8];
    for (int i = 0; i < 8; ++i) dp[i] = {pts[i].x(), pts[i].y(), pts[i].z()};
    const double fit = mpso_test::tightest_turn_radius(dp, 8);
    if (fit <= 0.0) continue;
    const float radius = static_cast<float>(fit * (trial % 2 == 0 ? 0.98 : 1.02));
    Evaluator eval;
    eval.reset(g_grid, pts[0], pts[7], 6);
    eval.set_limits(mpso::FlightLimits(0.0F, 0.0F, 0.0F, radius));
    const float e = eval.excess(x);
    CAPTURE(trial);
    CAPTURE(fit);
    if (trial % 2 == 0) {
      CHECK(e == 0.0F);
      ++fits;
    } else {
      CHECK(e > 0.0F);
      ++breaks;
    }
  }
  CHECK(fits > 1000);
  CHECK(breaks > 1000);
}

TEST_CASE("turn radius: a planned path keeps every fillet; a bad radius is refused") {
  wall_world();
  const mpso::Cell s{2, 12, 1}, d{22, 12, 1};
  mpso::Params p = limited(40.0F, 30.0F, 0.0F);
  p.min_turn_radius = 3.0F;
  const mpso::Status st = g_planner.plan(g_grid, s, d, p, 1U, &g_scratch);
  REQUIRE((st == mpso::Status::kOk || st == mpso::Status::kFlyableUndecided));
  if (st == mpso::Status::kOk) {
    std::array<double, 3> pts[Planner::kMaxPathPoints];
    const int n = g_planner.best_point_count();
    for (int i = 0; i < n; ++i) {
      const mpso::Vec3 q = g_planner.best_point(i);
      pts[i] = {q.x(), q.y(), q.z()};
    }
    const double fit = mpso_test::tightest_turn_radius(pts, static_cast<std::size_t>(n));
    CHECK((fit < 0.0 || fit >= 3.0));
    CHECK(path_free(g_grid, g_planner));
  }
  const float nan = std::nanf("");
  for (float bad : {-1.0F, nan, 20000.0F}) {
    p.min_turn_radius = bad;
    CHECK(g_planner.start(g_grid, s, d, p, 1U, &g_scratch) == mpso::Status::kInvalidParameter);
  }
}
