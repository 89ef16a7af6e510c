// The Modified Particle Swarm Optimisation planner (MPSO).
//
// A particle is a sequence of n intermediate waypoints between the fixed start
// S and destination D; its path is S, P1 .. Pn, D joined by straight
// segments. n is Params::waypoints, raised (up to MaxWaypoints) to the number
// of turning points of the guide routes when they have more. Everything is
// sized by the template parameters; the planner holds pointers to the
// caller's grid and guide scratch and nothing else outside itself.
//
// The parts: the swarm and its phase machine are this class; the path costs
// are PathEvaluator's, the local search on gbest GbestRefiner's, the guide
// routes GuideSeeder's. This file holds the class, its public interface and
// its state; the members that do the work are defined in the files it
// includes at its end: the swarm (planner_swarm.hpp), the routes it is
// given and the end of a search (planner_routes.hpp), the replan
// (planner_replan.hpp).
//
// Every member starts as zero bits: a Planner (like the grid and the
// scratch) is constant-initialised into .bss when it is a static object, with
// no static constructor and no .data image (tested on the firmware ELF).
//
// Use: start(grid, s, d, params, seed), then step(budget) until it returns
// something other than kRunning (or plan() to do both at once). The best path
// so far is readable at any time through best_point()/best_cost().
//
// A search belongs to the grid contents it started on: start() notes the
// grid's change count, and once the grid is written (any OccupancyGrid writer)
// status() and step() say kGridChanged and the readers show no path, so a
// path through an obstacle added after start() is never reported kOk. The
// grid must stay alive as long as status(), progress() or best_cost() are read.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/flyable_search.hpp"
#include "mpso/gbest_refiner.hpp"
#include "mpso/guide_seeder.hpp"
#include "mpso/lattice.hpp"
#include "mpso/params.hpp"
#include "mpso/path_cost.hpp"
#include "mpso/path_evaluator.hpp"
#include "mpso/point_store.hpp"
#include "mpso/status.hpp"
#include "mpso/stop_reason.hpp"
#include "mpso/vec3.hpp"
#include "mpso/xorshift.hpp"

namespace mpso {


// Any flight limit set in `p` (a turn radius included): the searches that
// use a flight-limit lattice store when one is lent.
inline bool has_flight_limits(const Params& p) {
  return FlightLimits(p.max_climb_deg, p.max_descent_deg, p.max_turn_deg, p.min_turn_radius).any();
}

struct Progress {
  Status status;              // kRunning while the search goes on
  std::uint16_t iteration;    // completed swarm iterations
  std::uint32_t evaluations;  // fitness evaluations so far (refinement trials included)
  PathCost best;              // gbest cost
  StopReason stop_reason;
};

template <class Grid, int MaxParticles, int MaxWaypoints>
class Planner {
  static_assert(MaxParticles >= 1 && MaxParticles <= 1024, "MaxParticles out of range");
  static_assert(MaxWaypoints >= 1 && MaxWaypoints <= 256, "MaxWaypoints out of range");

 public:
  using Evaluator = PathEvaluator<Grid, MaxWaypoints>;
  using Waypoints = typename Evaluator::Waypoints;
  using Scratch = typename GuideSeeder<Grid, MaxWaypoints>::Scratch;
  static constexpr int kMaxParticles = MaxParticles;
  static constexpr int kMaxWaypoints = MaxWaypoints;
  static constexpr int kMaxPathPoints = MaxWaypoints + 2;

  // Validates everything and sets up the swarm; no evaluation happens yet.
  // On failure the planner is left not started and the status says why.
  // `scratch` (optional, may be null) lets the search trace guide routes
  // (Params::guide_first, or guide_after as a fallback when the swarm has no
  // free path); it must stay valid until the search ends. With a guide route
  // that fits MaxWaypoints the search ends kOk (unless max_evaluations cut it
  // short, or flight limits are set: the route itself is a collision-free
  // path, but its corners may break them). `fly` (optional) lets a search
  // with flight limits run the limit-aware lattice search
  // (flyable_search.hpp) before the swarm, after the guide waves. Its route
  // (feasible by construction) waits while the swarm runs as it would
  // without it; then the refinement shortens the route too, and the shorter
  // of the two is the answer, so the lattice never makes a path worse. Only
  // that search can prove kNotFlyable, and then the swarm does not run. It
  // must stay valid until the search ends.
  //
  // The lattice search is linked only through the form with `fly` (and the
  // replan only through replan_start()): a firmware that plans without them
  // carries none of their code (bench/qemu: the planner's flash).
  Status start(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
               std::uint32_t seed, Scratch* scratch = nullptr) {
    fly_step_ = nullptr;
    return begin_search(grid, start_cell, goal_cell, params, seed, scratch, nullptr);
  }
  Status start(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
               std::uint32_t seed, Scratch* scratch, FlyableStore* fly) {
    fly_step_ = &Planner::fly_step_hook;
    return begin_search(grid, start_cell, goal_cell, params, seed, scratch, fly);
  }

  // Plans again, to the last search's goal from the cell `from` (where the
  // vehicle is now), on `grid` as it is now (the grid the last search
  // planned on, edited since), with the last search's params, scratch and
  // store; then step() as after start(). Cheapest first:
  //  - the last path ahead of `from` (from `from` to the next waypoint of
  //    the segment nearest it, then on) is still free and within the limits:
  //    it is kept, only refined (stop reason kPathStillFree): when `from`
  //    is on it (within a cell), only its first kKeptRefined waypoints (the
  //    rest was refined by the last search);
  //  - an obstacle cuts it: a detour from the last free point before the cut
  //    to the first point after it from which the path is free to the goal
  //    (a 26-neighbour guide wave from just past the obstacle on the way
  //    into that point, which grows only as far as the point before the
  //    cut, first in the box of the two grown by kDetourRegion cells, then
  //    over the grid when the box holds no detour), spliced in and refined (the error factor over kReplanStall
  //    iterations);
  //  - when the last search's guide wave is still in the scratch (grown
  //    from this goal over this extent; MaxParticles >= 2), the route its
  //    labels give on the grid as it is now, from `from` (and, past a cut,
  //    from the rejoining point), is traced too, as a cold plan would trace
  //    one from a new wave: when free and within the limits it is refined as
  //    a second candidate and the shorter path is kept (replan_kind()
  //    kRerouted when it wins); beside a kept path with `from` on it, only
  //    when it strays from it by kSameCorridor cells or more (nearer, its
  //    refinement ends where the kept path is);
  //  - none of these gives a flyable path (no scratch, the detour needs more
  //    than MaxWaypoints, the refinement ends infeasible, flight limits
  //    broken): a full plan from `from`, as start() would (kWidened).
  // A wave that cannot reach the point before the cut proves the goal
  // unreachable. Refused: kNoEarlierSearch (no search since the planner
  // was built, or the last start or replan was refused), or what start()
  // refuses for `from` and the goal (outside, blocked, the same cell); a
  // refused replan leaves no path behind.
  Status replan_start(const Grid& grid, const Cell& from, std::uint32_t seed);

  // replan_start() and step() to the end in one call.
  Status replan(const Grid& grid, const Cell& from, std::uint32_t seed);

  // How the last search began: a plan (kNone), or a replan that kept the
  // path ahead, repaired it with a detour, widened to a full plan, or took
  // the route the last search's guide wave gives from the vehicle.
  enum class Replan : std::uint8_t { kNone, kKept, kRepaired, kWidened, kRerouted };
  Replan replan_kind() const { return replan_; }
  // A kept path's waypoints refined when the vehicle is on it: those next to it.
  static constexpr int kKeptRefined = 2;
  // Cells: a retraced route that keeps nearer a kept path is not refined
  // (on 100 unseen 64^3 cities, refined, one of them would have flown 1.7 %
  // shorter and none other 0.3 %; skipping them took a third off the
  // median replan time).
  static constexpr float kSameCorridor = 3.0F;

 private:
  // start() but the hooks: widen() keeps the last start's.
  Status begin_search(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
                      std::uint32_t seed, Scratch* scratch, FlyableStore* fly) {
    const Status s = setup(grid, start_cell, goal_cell, params, seed, scratch, fly);
    if (s != Status::kOk) return s;
    replan_ = Replan::kNone;
    if (guide_.available() && params_.guide_first) {
      guide_.begin(eval_.grid(), goal_cell_, start_cell_, both_guides_first() ? 1 : 0);
      phase_ = Phase::kGuide;
    } else {
      begin_flyable();
    }
    return Status::kOk;
  }

  // Everything start() does but choosing the first phase.
  Status setup(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
               std::uint32_t seed, Scratch* scratch, FlyableStore* fly) {
    phase_ = Phase::kIdle;
    // A refused start leaves no path behind, and no progress of the last search.
    have_gbest_ = false;
    iteration_ = 0;
    evaluations_ = 0;
    stop_reason_ = StopReason::kNone;
    guide_.reset(nullptr);
    fly_store_ = nullptr;
    fly_lent_ = nullptr;
    fly_outcome_ = FlyOutcome::kNotRun;
    replan_refining_ = false;
    have_retraced_ = false;
    have_other_ = false;
    eval_.set_waypoints(0);
    const Status s = validate(grid, start_cell, goal_cell, params);
    if (s != Status::kOk) return s;
    grid_changes_ = grid.changes();
    params_ = params;
    seed_ = seed;
    rng_ = Xorshift32(seed);
    guide_.reset(scratch);
    fly_lent_ = fly;
    fly_store_ = has_flight_limits(params) ? fly : nullptr;
    fly_turns_ = 0;
    polishing_ = false;
    iteration_limit_ = params.max_iterations;
    start_cell_ = start_cell;
    goal_cell_ = goal_cell;
    eval_.reset(grid, cell_centre(start_cell), cell_centre(goal_cell), params.waypoints);
    eval_.set_limits(FlightLimits(params.max_climb_deg, params.max_descent_deg, params.max_turn_deg, params.min_turn_radius));
    refiner_.reset();
    const Vec3 origin = eval_.start();
    const Vec3 target = eval_.goal();
    const Vec3 top = eval_.upper();
    // Random particles start in the S-D box grown by half the S-D distance
    // (at least 4 cells), clipped to the grid: on a big map with a short
    // route, uniform over the whole grid would start them far from it.
    const float margin_raw = 0.5F * segment_length(origin, target);
    const float margin = margin_raw > 4.0F ? margin_raw : 4.0F;
    for (int a = 0; a < 3; ++a) {
      const float lo = (origin(a) < target(a) ? origin(a) : target(a)) - margin;
      const float hi = (origin(a) > target(a) ? origin(a) : target(a)) + margin;
      init_lo_(a) = lo > 0.0F ? lo : 0.0F;
      init_hi_(a) = hi < top(a) ? hi : top(a);
    }
    cursor_ = 0;
    stall_since_ = 0;
    stall_reference_ = -1.0F;
    stall_on_length_ = true;
    guide_seeded_ = 0;
    for (int& c : route_turns_) c = 0;
    phase_ = Phase::kInit;
    return Status::kOk;
  }

 public:

  // Does at most `budget` units of work, then returns kRunning or the final
  // status: kOk (collision-free best path within the flight limits),
  // kNotFlyable (collision-free, but no path found within the limits), kNoPathFound, kUnreachable
  // (proven by the guide wave) or kRouteOverCapacity (no free path, and the
  // guide route needs more waypoints than MaxWaypoints). A unit is one fitness evaluation or one
  // refinement trial (both counted in progress().evaluations), or one layer of
  // the guide wave or one step of its route trace, one step of the lattice
  // search (its begin() the first), or a replan's choice between its
  // candidates (all counted as none); so evaluations grow by at most `budget`.
  // step(0) does nothing. Before a successful start(): kNotStarted. Once the
  // grid was written after start(): kGridChanged, and no more work (checked
  // on every call and in the status it returns: within one call nothing else
  // may write the grid).
  Status step(std::uint32_t budget) {
    if (phase_ == Phase::kIdle) return Status::kNotStarted;
    if (grid_changed()) return Status::kGridChanged;
    for (std::uint32_t used = 0; used < budget && phase_ != Phase::kDone; ++used) {
      switch (phase_) {
        case Phase::kInit:
          init_particle(cursor_);
          if (++cursor_ == params_.particles) finish_iteration_work(/*count_iteration=*/false);
          break;
        case Phase::kSwarm:
          move_particle(cursor_);
          if (++cursor_ == params_.particles) {
            cursor_ = 0;
            if (params_.refine_gbest) phase_ = Phase::kRefine;
            else finish_iteration_work(true);
          }
          break;
        case Phase::kRefine:
          ++evaluations_;  // one refinement trial
          refiner_.refine(eval_, gbest_, gbest_cost_, cursor_);
          if (++cursor_ >= refine_stop()) finish_iteration_work(true);
          break;
        case Phase::kGuide:
          if (!guide_.grow(start_cell_)) finish_guide();
          break;
        case Phase::kFlyable:
          fly_step_(*this);
          break;
        case Phase::kDetour:
        case Phase::kRetrace:
        case Phase::kRetraceTail:
        case Phase::kReplanEnd:
          replan_step_(*this);
          break;
        case Phase::kIdle:
        case Phase::kDone:
          break;
      }
      // (A replan's pending end is no work: its choice of candidate comes first.)
      if (phase_ != Phase::kDone && phase_ != Phase::kReplanEnd && params_.max_evaluations != 0U &&
          evaluations_ >= params_.max_evaluations) {
        finish(StopReason::kEvaluationLimit);
      }
    }
    return status();
  }

  // start() and step() to the end in one call.
  Status plan(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
              std::uint32_t seed, Scratch* scratch = nullptr) {
    const Status s = start(grid, start_cell, goal_cell, params, seed, scratch);
    return s == Status::kOk ? step_to_end() : s;
  }
  Status plan(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
              std::uint32_t seed, Scratch* scratch, FlyableStore* fly) {
    const Status s = start(grid, start_cell, goal_cell, params, seed, scratch, fly);
    return s == Status::kOk ? step_to_end() : s;
  }

  Status status() const {
    if (phase_ == Phase::kIdle) return Status::kNotStarted;
    if (grid_changed()) return Status::kGridChanged;
    if (phase_ != Phase::kDone) return Status::kRunning;
    const PathCost best = best_cost();
    if (best.feasible()) return Status::kOk;
    if (guide_.proven_unreachable()) return Status::kUnreachable;
    switch (fly_outcome_) {
      case FlyOutcome::kProvenNone: return Status::kNotFlyable;
      case FlyOutcome::kOverWaypoints: return Status::kRouteOverCapacity;
      case FlyOutcome::kUndecided: return Status::kFlyableUndecided;
      case FlyOutcome::kNotRun:
      case FlyOutcome::kAdopted: break;
    }
    if (eval_.limits().any() && best.collision_free()) return Status::kFlyableUndecided;
    return guide_.over_capacity() ? Status::kRouteOverCapacity : Status::kNoPathFound;
  }

  Progress progress() const { return Progress{status(), iteration_, evaluations_, best_cost(), stop_reason_}; }

  // Best path so far: S, the waypoints, D. Before any evaluation (and after
  // a refused start or a grid change) it is the straight line's end points
  // only (count 2). Check best_cost().feasible() (or status() == kOk) before
  // flying it.
  int best_point_count() const { return path_valid() ? waypoints() + 2 : 2; }
  Vec3 best_point(int i) const {
    if (i <= 0) return eval_.start();
    if (i >= best_point_count() - 1) return eval_.goal();
    return gbest_.col(i - 1);
  }
  // Before any evaluation (or with a void path): UINT32_MAX blocked cells (worse than any path).
  PathCost best_cost() const { return path_valid() ? gbest_cost_ : PathCost{UINT32_MAX, 0.0F, 0.0F}; }
  const Params& params() const { return params_; }
  // The search's waypoint count n (Params::waypoints, or more for a guide route).
  int waypoints() const { return eval_.waypoints(); }
  // Most turning points of a guide route traced so far (0 before any): more
  // than kMaxWaypoints means the route did not fit (kRouteOverCapacity).
  int guide_turns() const { return guide_.needed_waypoints(); }
  // The limit-aware lattice search of this search (flyable_search.hpp):
  // whether it ran, its expansions and the waypoints its route needed.
  bool flyable_search_ran() const { return fly_outcome_ != FlyOutcome::kNotRun; }
  const FlyableSearch<Grid>& flyable_search() const { return fly_; }
  int flyable_turns() const { return fly_turns_; }

 private:
  enum class Phase : std::uint8_t {
    kIdle, kInit, kSwarm, kRefine, kGuide, kFlyable, kDetour, kRetrace, kRetraceTail, kReplanEnd, kDone
  };
  // What the limit-aware search gave: not run, a route (waiting in
  // fly_route_, then polished), a proof that the lattice holds no flyable
  // path, a route over MaxWaypoints, or no answer (its store ran out, or
  // the lattice cannot decide these limits: flyable_search.hpp).
  enum class FlyOutcome : std::uint8_t { kNotRun, kAdopted, kProvenNone, kOverWaypoints, kUndecided };

  bool has_gbest() const { return have_gbest_; }

  // step() until the search ends. Each step call is bounded; the search
  // itself ends by its iteration cap.
  Status step_to_end() {
    Status r = Status::kRunning;
    while (r == Status::kRunning) r = step(UINT32_MAX);
    return r;
  }

  // The grid was written since start(). Never inside step()'s loop (checked on entry).
  bool grid_changed() const { return phase_ != Phase::kIdle && eval_.grid().changes() != grid_changes_; }
  // gbest exists and belongs to the grid as it is.
  bool path_valid() const { return have_gbest_ && !grid_changed(); }

  static bool finite_in(float v, float lo, float hi) { return v >= lo && v <= hi; }  // false for NaN

  static Status validate(const Grid& grid, const Cell& s, const Cell& d, const Params& p) {
    const Cell e = grid.extent();
    if (e.x < 1 || e.y < 1 || e.z < 1) return Status::kInvalidExtent;
    if (!grid.contains(s)) return Status::kStartOutsideGrid;
    if (!grid.contains(d)) return Status::kGoalOutsideGrid;
    if (s == d) return Status::kStartEqualsGoal;
    if (grid.blocked(s)) return Status::kStartBlocked;
    if (grid.blocked(d)) return Status::kGoalBlocked;
    const bool ok = p.particles >= 1 && p.particles <= MaxParticles && p.waypoints >= 1 &&
                    p.waypoints <= MaxWaypoints && finite_in(p.inertia, 0.0F, kMaxCoefficient) &&
                    finite_in(p.inertia_improved, 0.0F, kMaxCoefficient) &&
                    finite_in(p.c1, 0.0F, kMaxCoefficient) && finite_in(p.c2, 0.0F, kMaxCoefficient) &&
                    p.max_speed > 0.0F && p.max_speed <= kMaxSpeedLimit && p.max_iterations >= 1 &&
                    finite_in(p.error_factor, 0.0F, 1.0F) && p.repair_radius <= kMaxRepairRadius &&
                    finite_in(p.max_climb_deg, 0.0F, 90.0F) && finite_in(p.max_descent_deg, 0.0F, 90.0F) &&
                    finite_in(p.max_turn_deg, 0.0F, 180.0F) && finite_in(p.min_turn_radius, 0.0F, kMaxTurnRadius) &&
                    (!p.stop_on_error_factor || p.stall_iterations >= 1);
    return ok ? Status::kOk : Status::kInvalidParameter;
  }

  // The swarm (planner_swarm.hpp).
  // --- one unit of work each ---------------------------------------------
  int guide_particle(int pass) const;
  bool guide_seeded(int k) const;
  void init_particle(int k);
  void move_particle(int k);
  void finish_iteration_work(bool count_iteration);
  bool refine_only() const;
  // --- helpers ------------------------------------------------------------
  void sort_along_route(Waypoints& x) const;
  float along(const Vec3& p, const Vec3& dir) const;
  void settle(Waypoints& x) const;
  void repair(Vec3& p) const;
  void offer_gbest(const Waypoints& x, const PathCost& c);

  // The guide and lattice routes, and the end of the search (planner_routes.hpp).
  void finish_guide();
  bool both_guides_first() const;
  void grow_waypoints(int n);
  void spread_along(const Vec3* turns, int m, Waypoints& out) const;
  static bool exact_midpoint(const Vec3& a, const Vec3& b);
  void finish(StopReason why);
  void begin_flyable();
  void finish_flyable();

  // The replan (planner_replan.hpp).
  bool replan_ahead(const Grid& grid, const Cell& from, std::uint32_t seed);
  bool keep_or_detour();
  void begin_detour();
  void detour_step();
  static constexpr int kDetourRegion = 6;  // cells around the cut's ends a detour's wave searches first
  void finish_tail();
  void finish_retrace();
  bool pick_replan_candidate();
  Waypoints& spare(int k);
  void adopt_retraced();
  bool retraced_is_shorter() const;
  static constexpr float kClearlyShorter = 0.90F;  // retraced / path ahead, both as they are
  bool strays_from(const Vec3* path, int count);
  int retraced_into(Waypoints& out);
  void evaluate_ahead(const Vec3* path, int count);
  Status refuse(Status why);
  void finish_detour();
  enum class Splice : std::uint8_t { kSpliced, kUnreachable, kWiden };
  Splice splice_detour();
  void refine_detour();
  void begin_refining();
  // The error factor's window: a replan's refinement starts from a path
  // refined once already, so it stops after kReplanStall iterations without
  // progress (or the params' window, when shorter).
  static constexpr std::uint16_t kReplanStall = 3;
  // Waypoints refined on either side of a detour: a cold plan refines the
  // whole path, and a replan that refined less measured longer.
  static constexpr int kDetourMargin = 64;
  std::uint16_t stall_window() const;
  float required_progress(bool on_length) const;
  // The excess an infeasible swarm must shed per stall window while a
  // lattice route waits (required_progress()).
  static constexpr float kLimitedProgress = 0.5F;
  int refine_begin() const;
  int refine_stop() const;
  Vec3 ahead_point(int i) const;
  void widen();

  // The lattice search's and the replan's phases, run by step() only
  // through these (set by start() with a store, and by replan_start()), so
  // that the compiler instantiates their code only for a caller that uses
  // them. With fly_store_ set, fly_step_ is; in a replan's phases,
  // replan_step_ is. No hook calls step(): the static stack bound
  // (toolchains/analysis/stack_usage.py) relies on it.
  using Hook = void (*)(Planner&);
  static void fly_step_hook(Planner& p);
  static void replan_step_hook(Planner& p);
  void end_search(StopReason why);
  Hook fly_step_ = nullptr;
  Hook replan_step_ = nullptr;
  bool fly_begun_ = false;  // the lattice search's begin() ran (its first unit)

  GuideSeeder<Grid, MaxWaypoints> guide_{};
  FlyableSearch<Grid> fly_{};
  FlyableStore* fly_store_ = nullptr;  // lent to this search (flight limits set)
  FlyableStore* fly_lent_ = nullptr;   // lent by the caller, kept for a replan
  FlyOutcome fly_outcome_ = FlyOutcome::kNotRun;
  // A replan: how it began; the path ahead of the vehicle (ahead_count_
  // points, the vehicle's cell first) and the detour's ends in it.
  Replan replan_ = Replan::kNone;
  int ahead_count_ = 0;  // its interior points wait in fly_route_, unused by a replan's detour
  // A replan's retraced route, free and within the limits, waiting in spare(0)
  // while the path ahead is tried: its cost and waypoint count.
  bool have_retraced_ = false;
  bool off_path_ = false;  // the replan's `from` is more than a cell from the last path
  int retraced_n_ = 0;
  PathCost retraced_cost_{0U, 0.0F, 0.0F};
  // The first of two refined candidates, waiting in spare(1): its cost, count, kind.
  bool have_other_ = false;
  int other_n_ = 0;
  Replan other_kind_ = Replan::kNone;
  PathCost other_cost_{0U, 0.0F, 0.0F};
  Cell detour_before_{0, 0, 0};
  Cell detour_after_{0, 0, 0};
  int detour_from_ = 0;
  int detour_to_ = 0;
  bool replan_refining_ = false;  // a replan's path (kept or detoured) is refined (refine_only)
  int refine_first_ = 0;  // while replan_refining_: the waypoints refined, [refine_first_, refine_end_)
  int refine_end_ = 0;
  std::uint32_t seed_ = 0;
  int fly_turns_ = 0;
  PointStore<MaxWaypoints> fly_route_{};  // the lattice route's turning points, fly_turns_ of them
  bool polishing_ = false;                // the swarm ended; the refinement works on the lattice route
  std::uint16_t iteration_limit_ = 0;     // max_iterations, then raised for the polishing
  Waypoints swarm_best_{};                // the swarm's gbest while the route is polished
  PathCost swarm_best_cost_{0U, 0.0F, 0.0F};
  Cell start_cell_{0, 0, 0};
  Cell goal_cell_{0, 0, 0};
  int guide_seeded_ = 0;     // guide passes whose route seeds a particle
  int route_turns_[2] = {};  // turning points of each pass's route, waiting in its particle
  Params params_{};
  Evaluator eval_{};  // the grid, S, D and the waypoint count n of this search
  GbestRefiner<Grid, MaxWaypoints> refiner_{};
  Xorshift32 rng_{Xorshift32::Unseeded{}};
  StoredVec3 init_lo_{};  // box of the random initial waypoints
  StoredVec3 init_hi_{};

  Waypoints x_[static_cast<std::size_t>(MaxParticles)];      // positions
  Waypoints v_[static_cast<std::size_t>(MaxParticles)];      // velocities
  Waypoints pbest_[static_cast<std::size_t>(MaxParticles)];  // particle bests
  PathCost cost_[static_cast<std::size_t>(MaxParticles)]{};
  PathCost pbest_cost_[static_cast<std::size_t>(MaxParticles)]{};
  bool improved_[static_cast<std::size_t>(MaxParticles)]{};    // last move improved pbest: adaptive inertia keeps momentum
  Waypoints gbest_{};
  PathCost gbest_cost_{0U, 0.0F, 0.0F};  // meaningful once have_gbest_
  bool have_gbest_ = false;

  Phase phase_ = Phase::kIdle;
  StopReason stop_reason_ = StopReason::kNone;
  int cursor_ = 0;
  std::uint16_t iteration_ = 0;
  std::uint16_t stall_since_ = 0;
  float stall_reference_ = 0.0F;  // start() sets it: -1, no reference yet
  bool stall_on_length_ = false;  // the stall reference is a length (else an excess); start() sets it
  std::uint32_t evaluations_ = 0;
  std::uint32_t grid_changes_ = 0;  // grid.changes() at start()
};

}  // namespace mpso

// The members defined out of the class, one part of the planner each.
#include "mpso/planner_swarm.hpp"
#include "mpso/planner_routes.hpp"
#include "mpso/planner_replan.hpp"

