// libFuzzer target for the core API: arbitrary grids (two capacities, any
// extent, any occupancy, any clearance), start/goal cells, Params with any
// floats and sizes, seeds and step() budgets, plus arbitrary lattice and float
// segments. Every invariant below is a promise of the core's headers; a broken
// one aborts, which libFuzzer (and the replay test) reports as a crash.
// How the bytes become grids, cells and Params: fuzz_core_input.hpp.
//
// Built twice: with -fsanitize=fuzzer (MPSO_FUZZ, clang) for fuzzing, and with
// replay_main.cpp (MPSO_FUZZ_REPLAY, any compiler) to run the committed corpus
// and every input that ever crashed as a ctest.
//
// MPSO_FUZZ_PENDING (a bit mask) enables the checks of known core bugs that
// are not fixed yet (see host_tests/fuzz/README.md); none is pending now
// (F2 stale path and F3 lattice overflow are fixed and always checked).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_input.hpp"
#include "mpso/mpso.hpp"
#include "support/counting_grid.hpp"
#include "support/flight_check.hpp"
#include "support/path_validator.hpp"

#ifndef MPSO_FUZZ_PENDING
#define MPSO_FUZZ_PENDING 0
#endif
// MPSO_FUZZ_GUIDE (default on) also drives the guide route: Params::guide_after
// and the scratch argument of Planner::start (a GuideScratch half the time).
#ifndef MPSO_FUZZ_GUIDE
#define MPSO_FUZZ_GUIDE 1
#endif

#include "fuzz_core_input.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_core";

namespace {

using mpso::Cell;
using mpso::LatticePoint;
using mpso::Params;
using mpso::Status;
using mpso::Vec3;
using mpso_fuzz::Input;
using mpso_fuzz::read_cell;
using mpso_fuzz::require;
using mpso_fuzz::require_valid_status;

// MPSO_FUZZ_TRACE=1 in the environment prints what each input did (for
// writing seeds and reading crashes).
bool tracing() {
  static const bool on = std::getenv("MPSO_FUZZ_TRACE") != nullptr;
  return on;
}

// Independent 6-connected flood fill (a queue, unlike the core's sweeps).
template <class Grid>
bool brute_reachable(const Grid& g, const Cell& s, const Cell& d) {
  const Cell e = g.extent();
  const auto idx = [&](int x, int y, int z) {
    return static_cast<std::size_t>((z * e.y + y) * e.x + x);
  };
  std::vector<bool> seen(static_cast<std::size_t>(e.x * e.y * e.z), false);
  std::vector<Cell> queue;
  queue.push_back(s);
  seen[idx(s.x, s.y, s.z)] = true;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    if (c == d) return true;
    const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& o : nb) {
      const Cell n{c.x + o[0], c.y + o[1], c.z + o[2]};
      if (!g.contains(n) || g.blocked(n) || seen[idx(n.x, n.y, n.z)]) continue;
      seen[idx(n.x, n.y, n.z)] = true;
      queue.push_back(n);
    }
  }
  return false;
}

template <class Grid>
bool brute_segment_free(const Grid& g, const Vec3& a, const Vec3& b) {
  const int ext[3] = {g.extent().x, g.extent().y, g.extent().z};
  const double pa[3] = {static_cast<double>(a.x()), static_cast<double>(a.y()), static_cast<double>(a.z())};
  const double pb[3] = {static_cast<double>(b.x()), static_cast<double>(b.y()), static_cast<double>(b.z())};
  const auto blocked = [&g](int x, int y, int z) { return g.blocked(x, y, z); };
  return mpso_test::brute_force_segment_free(blocked, ext, pa, pb);
}

bool is_finite(float v) { return v - v == 0.0F; }  // false for NaN and the infinities

// The documented refusals of Planner::start, in its documented order.
template <class Grid, int MaxP, int MaxW>
Status expected_start(const Grid& g, const Cell& s, const Cell& d, const Params& p) {
  if (!g.contains(s)) return Status::kStartOutsideGrid;
  if (!g.contains(d)) return Status::kGoalOutsideGrid;
  if (s == d) return Status::kStartEqualsGoal;
  if (g.blocked(s)) return Status::kStartBlocked;
  if (g.blocked(d)) return Status::kGoalBlocked;
  const auto coeff = [](float v) { return is_finite(v) && v >= 0.0F && v <= mpso::kMaxCoefficient; };
  const bool ok = p.particles >= 1 && p.particles <= MaxP && p.waypoints >= 1 && p.waypoints <= MaxW &&
                  coeff(p.inertia) && coeff(p.inertia_improved) && coeff(p.c1) && coeff(p.c2) &&
                  is_finite(p.max_speed) && p.max_speed > 0.0F && p.max_speed <= mpso::kMaxSpeedLimit &&
                  p.max_iterations >= 1 && is_finite(p.error_factor) && p.error_factor >= 0.0F &&
                  p.error_factor <= 1.0F && p.repair_radius <= mpso::kMaxRepairRadius &&
                  (!p.stop_on_error_factor || p.stall_iterations >= 1);
  const auto angle = [](float v, float hi) { return is_finite(v) && v >= 0.0F && v <= hi; };
  const bool limits_ok = angle(p.max_climb_deg, 90.0F) && angle(p.max_descent_deg, 90.0F) && angle(p.max_turn_deg, 180.0F);
  return ok && limits_ok ? Status::kOk : Status::kInvalidParameter;
}

// Whatever the planner reports as its best path: if its cost says feasible,
// the path must really be free, start at S, end at D, and stay in the grid.
template <class Grid, class Planner>
void check_best(const Grid& g, const Planner& pl, const Cell& s, const Cell& d, bool reachable) {
  const mpso::PathCost c = pl.best_cost();
  if (!c.feasible()) return;
  require(reachable, "a feasible path on a world where the goal is unreachable");
  const int n = pl.best_point_count();
  require(pl.waypoints() >= pl.params().waypoints && pl.waypoints() <= Planner::kMaxWaypoints,
          "the search's waypoint count is at least Params::waypoints and within the capacity");
  require(n == pl.waypoints() + 2, "feasible best path has every waypoint");
  require(pl.best_point(0) == mpso::cell_centre(s), "best path starts at the start cell");
  require(pl.best_point(n - 1) == mpso::cell_centre(d), "best path ends at the goal cell");
  float length = 0.0F;
  for (int i = 0; i + 1 < n; ++i) {
    const Vec3 a = pl.best_point(i);
    const Vec3 b = pl.best_point(i + 1);
    require(mpso::segment_free(g, a, b), "feasible best path has a segment segment_free() rejects");
    require(brute_segment_free(g, a, b), "feasible best path has a segment the exact validator rejects");
    length = length + mpso::segment_length(a, b);
  }
  require(is_finite(c.length) && c.length >= 0.0F, "path length is finite");
  require(length == c.length, "reported length is the sum of the segment lengths");
  // Within the flight limits, by the independent double-precision check.
  static double pts[Planner::kMaxPathPoints][3];
  for (int i = 0; i < n; ++i) {
    const Vec3 q = pl.best_point(i);
    for (int a = 0; a < 3; ++a) pts[i][a] = static_cast<double>(q(a));
  }
  const mpso::Params& p = pl.params();
  const auto limit = [](float v, float off) { return v >= off ? 0.0 : static_cast<double>(v); };
  require(mpso_test::check_flight_limits(mpso_test::flight_angles(pts, static_cast<std::size_t>(n)),
                                         limit(p.max_climb_deg, 90.0F), limit(p.max_descent_deg, 90.0F),
                                         limit(p.max_turn_deg, 180.0F))
              .empty(),
          "feasible best path breaks a flight limit");
}

template <class Grid, class Planner>
void run_planner(Input& in, const Grid& g, Planner& pl) {
  constexpr int MaxP = Planner::kMaxParticles;
  constexpr int MaxW = Planner::kMaxWaypoints;
  const Cell s = read_cell<Grid>(in);
  const Cell d = read_cell<Grid>(in);
  const Params p = mpso_fuzz::read_params<MaxP, MaxW>(in);
  const std::uint32_t seed = in.u32();

  // Reachability: the core's proof against an independent flood fill.
  bool reachable = true;
  if (g.contains(s) && g.contains(d) && !g.blocked(s) && !g.blocked(d)) {
    static mpso::ReachScratch<Grid> scratch;
    const Status r = mpso::check_reachable(g, s, d, scratch);
    reachable = brute_reachable(g, s, d);
    require(r == (reachable ? Status::kOk : Status::kUnreachable), "check_reachable() agrees with a flood fill");
  }

  const Status want = expected_start<Grid, MaxP, MaxW>(g, s, d, p);
#if MPSO_FUZZ_GUIDE
  static typename Planner::Scratch scratch_memory;
  typename Planner::Scratch* scratch = in.flag() ? nullptr : &scratch_memory;
  const Status st = pl.start(g, s, d, p, seed, scratch);
  const std::uint64_t guide_evals = scratch != nullptr && p.guide_after != 0U ? 1U : 0U;
#else
  const Status st = pl.start(g, s, d, p, seed);
  const std::uint64_t guide_evals = 0U;
#endif
  require_valid_status(st);
  if (tracing()) {
    std::fprintf(stderr, "start (%d,%d,%d)->(%d,%d,%d) extent (%d,%d,%d) particles %u waypoints %u iterations %u: %s\n",
                 s.x, s.y, s.z, d.x, d.y, d.z, g.extent().x, g.extent().y, g.extent().z, unsigned{p.particles},
                 unsigned{p.waypoints}, unsigned{p.max_iterations}, mpso::status_name(st));
  }
  require(st == want, "start() refuses exactly what its contract refuses, with the documented status");
  if (st != Status::kOk) {
    require(pl.status() == Status::kNotStarted, "refused start leaves the planner not started");
    require(pl.step(1) == Status::kNotStarted, "step() after a refused start: kNotStarted");
    require(!pl.best_cost().feasible(), "F2: a refused start must not offer the previous plan as feasible");
    return;
  }
  require(pl.status() == Status::kRunning, "started planner is running");
  require(pl.progress().evaluations == 0U, "start() evaluates nothing");

  // Bounded fuzz time: the work of one unit grows with the waypoints and the
  // repair volume; give each input about the same amount of work.
  std::uint64_t repair_cells = 0U;
  for (int r = 1; r <= p.repair_radius; ++r) repair_cells += static_cast<std::uint64_t>((2 * r + 1) * (2 * r + 1) * (2 * r + 1));
  const std::uint64_t unit_work = static_cast<std::uint64_t>(p.waypoints + 1) * 64U + p.waypoints * repair_cells;
  const std::uint64_t unit_cap = 1U + 4000000U / unit_work;

  // Evaluations a whole plan may take (one per unit of work): initialise every
  // particle, then per iteration move every particle and, with refinement,
  // try every gbest waypoint once. A guide route may raise the waypoint count
  // (up to the capacity; the bound is checked against the count the search
  // ended with, which only grows), and the guide_after fallback re-expresses
  // gbest once per route that raises it (+2).
  const auto max_evals_for = [&p, guide_evals](int waypoints) {
    const std::uint64_t per_iter = static_cast<std::uint64_t>(p.particles) + (p.refine_gbest ? static_cast<std::uint64_t>(waypoints) : 0U);
    const std::uint64_t regrow = waypoints > p.waypoints ? 2U : 0U;
    return p.particles + static_cast<std::uint64_t>(p.max_iterations) * per_iter + guide_evals + regrow;
  };

  Status r = Status::kRunning;
  std::uint64_t units = 0U;
  while (r == Status::kRunning && units < unit_cap) {
    // Out of input: run to the end (within the cap).
    std::uint32_t budget = in.remaining() == 0U ? UINT32_MAX
                           : in.flag()          ? in.u32()
                                                : static_cast<std::uint32_t>(in.range(0, 40));
    if (budget > unit_cap - units) budget = static_cast<std::uint32_t>(unit_cap - units);
    const mpso::Progress before = pl.progress();
    r = pl.step(budget);
    const mpso::Progress after = pl.progress();
    require_valid_status(r);
    require(r == Status::kRunning || r == Status::kOk || r == Status::kNoPathFound || r == Status::kUnreachable ||
                r == Status::kRouteOverCapacity || r == Status::kNotFlyable || r == Status::kFlyableUndecided,
            "step() after a good start returns kRunning, kOk, kNoPathFound, kUnreachable, kRouteOverCapacity, "
            "kNotFlyable or kFlyableUndecided");
    if (r == Status::kNotFlyable) {
      require(pl.best_cost().collision_free() && !pl.best_cost().feasible(),
              "kNotFlyable without a collision-free path that breaks a limit");
    }
    if (r == Status::kRouteOverCapacity) {
      require(pl.guide_turns() > Planner::kMaxWaypoints, "kRouteOverCapacity without a route over the capacity");
    }
    if (r == Status::kUnreachable) require(!reachable, "step() claims kUnreachable on a reachable goal");
    require(r == pl.status() && after.status == r, "step() returns status()");
    require(after.evaluations >= before.evaluations, "evaluations never go back");
    const std::uint64_t done = after.evaluations - before.evaluations;
    require(done <= budget, "step(budget) did more than budget evaluations");
    if (budget == 0U) require(done == 0U && r == Status::kRunning, "step(0) does nothing");
    require(after.iteration <= p.max_iterations, "iteration count over max_iterations");
    check_best(g, pl, s, d, reachable);
    units += budget == 0U ? 1U : budget;
  }
  const mpso::Progress fin = pl.progress();
  if (tracing()) {
    std::fprintf(stderr, "  -> %s after %u evaluations, %u iterations, best blocked %u length %g\n",
                 mpso::status_name(r), fin.evaluations, unsigned{fin.iteration}, fin.best.blocked_cells,
                 static_cast<double>(fin.best.length));
  }
  require(pl.waypoints() >= p.waypoints && pl.waypoints() <= Planner::kMaxWaypoints, "waypoint count within capacity");
  require(fin.evaluations <= max_evals_for(pl.waypoints()), "a plan did more evaluations than its documented bound");
  if (p.max_evaluations != 0U) {
    require(fin.evaluations <= p.max_evaluations, "evaluations over max_evaluations");
  }
  if (r == Status::kOk) {
    require(pl.best_cost().feasible(), "kOk with an infeasible best path");
    require(fin.stop_reason != mpso::StopReason::kNone, "finished without a stop reason");
  }
  if (r == Status::kNoPathFound || r == Status::kUnreachable || r == Status::kRouteOverCapacity ||
      r == Status::kNotFlyable || r == Status::kFlyableUndecided) {
    require(!pl.best_cost().feasible(), "a failed search reports a feasible path");
  }
  if (r == Status::kRunning) require(fin.stop_reason == mpso::StopReason::kNone, "running with a stop reason");
}

// Segments on the lattice against the exact validator, counted voxel reads
// against max_segment_events, and the float front door with any float.
template <class Grid>
void run_segments(Input& in, const Grid& g) {
  const Cell e = g.extent();
  const int n = in.u8() % 24;
  if (tracing()) std::fprintf(stderr, "segments: %d lattice\n", n);
  const mpso_test::CountingGrid<Grid> counted(g);
  for (int k = 0; k < n; ++k) {
    const auto coord = [&in](int extent) {
      const std::uint8_t how = in.u8();
      if ((how & 0xF0U) == 0xF0U) {
        return in.i32();  // any int32 lattice coordinate, INT32_MIN and INT32_MAX included (F3, fixed)
      }
      if ((how & 0xF0U) == 0xE0U) return in.range(0, extent - 1) * mpso::kLatticeScale;  // cell centres
      if ((how & 0xF0U) == 0xD0U) return in.range(0, extent) * mpso::kLatticeScale - mpso::kLatticeScale / 2;  // faces
      return in.range(-mpso::kLatticeScale, extent * mpso::kLatticeScale);
    };
    const LatticePoint a{coord(e.x), coord(e.y), coord(e.z)};
    const LatticePoint b{coord(e.x), coord(e.y), coord(e.z)};
    counted.reset_reads();
    const bool free = mpso::segment_free(counted, a, b);
    const std::uint64_t reads = counted.reads();
    const bool inside = [&] {
      const std::int64_t lim[3] = {std::int64_t{e.x} * 256, std::int64_t{e.y} * 256, std::int64_t{e.z} * 256};
      const std::int64_t pa[3] = {std::int64_t{a.x} + 128, std::int64_t{a.y} + 128, std::int64_t{a.z} + 128};
      const std::int64_t pb[3] = {std::int64_t{b.x} + 128, std::int64_t{b.y} + 128, std::int64_t{b.z} + 128};
      for (int i = 0; i < 3; ++i)
        if (pa[i] <= 0 || pb[i] <= 0 || pa[i] >= lim[i] || pb[i] >= lim[i]) return false;
      return true;
    }();
    if (!inside) {
      require(!free, "a segment leaving the grid volume is free");
      continue;
    }
    // Voxel steps: the start point reads at most 8 cells, every boundary event at most 8.
    const std::uint32_t events = mpso::max_segment_events(b.x - a.x, b.y - a.y, b.z - a.z);
    require(reads <= 8U * (static_cast<std::uint64_t>(events) + 1U), "segment read more cells than 8*(events+1)");
    const Vec3 fa(mpso::from_lattice(a.x), mpso::from_lattice(a.y), mpso::from_lattice(a.z));
    const Vec3 fb(mpso::from_lattice(b.x), mpso::from_lattice(b.y), mpso::from_lattice(b.z));
    require(free == brute_segment_free(g, fa, fb), "segment_free() disagrees with the exact validator");
    require(free == mpso::segment_free(g, fa, fb), "float and lattice segment_free() disagree");
    // The blocked-cell count is exact: every distinct blocked cell the closed segment meets, once.
    const std::uint32_t count = mpso::count_blocked_cells(g, a, b, UINT32_MAX);
    std::uint32_t brute = 0U;
    const std::int64_t p0[3] = {std::int64_t{a.x} + 128, std::int64_t{a.y} + 128, std::int64_t{a.z} + 128};
    const std::int64_t p1[3] = {std::int64_t{b.x} + 128, std::int64_t{b.y} + 128, std::int64_t{b.z} + 128};
    for (int z = 0; z < e.z; ++z)
      for (int y = 0; y < e.y; ++y)
        for (int x = 0; x < e.x; ++x) {
          const std::int64_t c[3] = {x, y, z};
          if (g.blocked(x, y, z) && mpso_test::segment_meets_cell(p0, p1, c)) ++brute;
        }
    require(count == brute, "count_blocked_cells() is not the number of blocked cells met");
  }
  // Any floats at all through the float front door: never a crash, never
  // "free" for a non-finite point.
  const int m = in.u8() % 8;
  for (int k = 0; k < m; ++k) {
    const Vec3 a(in.f32(), in.f32(), in.f32());
    const Vec3 b(in.f32(), in.f32(), in.f32());
    const bool free = mpso::segment_free(g, a, b);
    const bool finite = is_finite(a.x()) && is_finite(a.y()) && is_finite(a.z()) && is_finite(b.x()) &&
                        is_finite(b.y()) && is_finite(b.z());
    if (!finite) require(!free, "a segment with a non-finite end is free");
    const mpso::PathCost c = mpso::segment_cost(g, a, b, mpso::kMaxBlockedPerSegment);
    require(c.blocked_cells <= mpso::kMaxBlockedPerSegment, "segment_cost() stops at stop_after");
    require(free == (c.blocked_cells == 0U), "segment_cost() and segment_free() disagree");
  }
}

template <class Grid, class Planner>
void run(Input& in, Grid& g, Planner& pl) {
  mpso_fuzz::build_grid(in, g);
  const std::uint8_t what = in.u8();
  if ((what & 1U) == 0U) run_segments(in, g);
  if ((what & 2U) == 0U) {
    pl = Planner{};
    require(pl.status() == Status::kNotStarted && pl.step(1) == Status::kNotStarted, "fresh planner: kNotStarted");
    run_planner(in, g, pl);
    // A second start on the same planner and grid (a re-plan), good or not.
    if ((what & 4U) != 0U) run_planner(in, g, pl);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Two capacities: a cube of the paper's size, and an odd one (no axis a
  // whole number of words).
  using BigGrid = mpso::OccupancyGrid<25, 25, 25>;
  using OddGrid = mpso::OccupancyGrid<7, 5, 3>;
  using BigPlanner = mpso::Planner<BigGrid, 12, 10>;
  using OddPlanner = mpso::Planner<OddGrid, 4, 3>;
  static BigGrid big_grid;
  static OddGrid odd_grid;
  static BigPlanner big_planner;
  static OddPlanner odd_planner;
  Input in(data, size);
  if ((in.u8() & 1U) == 0U) {
    run(in, odd_grid, odd_planner);
  } else {
    run(in, big_grid, big_planner);
  }
  return 0;
}
