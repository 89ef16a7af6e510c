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
// routes GuideSeeder's.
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
#include "mpso/replan_path.hpp"
#include "mpso/segment.hpp"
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
  Status start(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
               std::uint32_t seed, Scratch* scratch = nullptr, FlyableStore* fly = nullptr) {
    const Status s = setup(grid, start_cell, goal_cell, params, seed, scratch, fly);
    if (s != Status::kOk) return s;
    replan_ = Replan::kNone;
    if (guide_.available() && params_.guide_first) {
      guide_.begin(eval_.grid(), goal_cell_, 0);
      phase_ = Phase::kGuide;
    } else {
      begin_flyable();
    }
    return Status::kOk;
  }

  // Plans again, to the last search's goal from the cell `from` (where the
  // vehicle is now), on `grid` as it is now (the grid the last search
  // planned on, edited since), with the last search's params, scratch and
  // store; then step() as after start(). Cheapest first:
  //  - the last path ahead of `from` (from `from` to the next waypoint of
  //    the segment nearest it, then on) is still free and within the limits:
  //    it is kept, only refined (stop reason kPathStillFree; evaluations of
  //    that path only, whatever the grid's size);
  //  - an obstacle cuts it: a detour from the last free point before the cut
  //    to the first point after it from which the path is free to the goal
  //    (a face-move guide wave from just past the obstacle on the way into
  //    that point, which grows only as far as the point before the cut),
  //    spliced in and refined around the detour (kDetourMargin waypoints on
  //    either side, the error factor over kReplanStall iterations);
  //  - that finds no flyable path (no scratch, the detour needs more than
  //    MaxWaypoints, the refinement ends infeasible, flight limits broken):
  //    a full plan from `from`, as start() would (replan_kind() kWidened).
  // A wave that cannot reach the point before the cut proves the goal
  // unreachable. Refused: kNoEarlierSearch (no search since the planner
  // was built, or the last start or replan was refused), or what start()
  // refuses for `from` and the goal (outside, blocked, the same cell); a
  // refused replan leaves no path behind.
  Status replan_start(const Grid& grid, const Cell& from, std::uint32_t seed) {
    if (phase_ == Phase::kIdle || !have_gbest_) return refuse(Status::kNoEarlierSearch);
    const Status valid = validate(grid, from, goal_cell_, params_);
    if (valid != Status::kOk) return refuse(valid);
    // A full plan only after the path's arrays are off the stack (the
    // static stack bound sums the deepest chain).
    if (!replan_ahead(grid, from, seed)) widen();
    return Status::kOk;
  }

 private:
  // The replan's first part (`from` and the goal validated): the path ahead
  // kept, or a detour begun; false when it must widen to a full plan.
  bool replan_ahead(const Grid& grid, const Cell& from, std::uint32_t seed) {
    // The last path, then the part of it still ahead of the vehicle.
    Vec3 points[static_cast<std::size_t>(MaxWaypoints) + 2U];
    int count = 0;
    points[count++] = eval_.start();
    for (int i = 0; i < waypoints(); ++i) points[count++] = gbest_.col(i);
    points[count++] = eval_.goal();
    const Vec3 here = cell_centre(from);
    const int seg = nearest_segment(points, count, here);
    // From the vehicle's cell centre straight to the next waypoint, then on;
    // if that is not free, back onto the path first (the point of it nearest
    // the centre, on the waypoint lattice).
    Vec3 onto = nearest_on_segment(here, points[seg], points[seg + 1]);
    Evaluator::snap(onto);
    Vec3 path[static_cast<std::size_t>(MaxWaypoints) + 2U];
    int ahead = 0;
    path[ahead++] = here;
    for (int i = seg + 1; i < count; ++i)
      if (ahead > 1 || !(points[i] == here)) path[ahead++] = points[i];
    if (ahead < 2) path[ahead++] = eval_.goal();  // `from` is where the last path ended
    const Params last = params_;  // a copy: setup() assigns params_
    (void)setup(grid, from, goal_cell_, last, seed, guide_.scratch(), fly_lent_);  // validated above
    seed_ = seed;
    replan_ = Replan::kKept;
    evaluate_ahead(path, ahead);
    if (!gbest_cost_.feasible() && !(onto == here) && !(onto == path[1]) && ahead - 1 <= MaxWaypoints) {
      for (int i = ahead; i > 1; --i) path[i] = path[i - 1];
      path[1] = onto;
      evaluate_ahead(path, ++ahead);
    }
    if (gbest_cost_.feasible()) {
      begin_refining();
      return true;
    }
    const int cut = blocked_segment(grid, path, ahead);
    if (cut < 0 || !guide_.available()) return false;  // free but over the flight limits, or no scratch for a detour
    replan_ = Replan::kRepaired;
    detour_from_ = cut;
    detour_to_ = rejoin(grid, path, ahead, cut);
    for (int i = 1; i + 1 < ahead; ++i) fly_route_.col(i - 1) = path[i];  // free until a widened search's lattice
    ahead_count_ = ahead;
    detour_before_ = cell_at(path[cut]);
    detour_after_ = cell_at(first_free_after(grid, path[detour_to_ - 1], path[detour_to_]));
    guide_.begin(eval_.grid(), detour_after_, 0);
    phase_ = Phase::kDetour;
    return true;
  }

  // gbest becomes path[0..count) (its first point the search's start),
  // evaluated.
  void evaluate_ahead(const Vec3* path, int count) {
    if (count - 2 > waypoints()) eval_.set_waypoints(count - 2);
    spread_along(path + 1, count - 2, gbest_);
    ++evaluations_;
    gbest_cost_ = eval_.evaluate(gbest_);
    have_gbest_ = true;
  }

 public:
  // replan_start() and step() to the end in one call.
  Status replan(const Grid& grid, const Cell& from, std::uint32_t seed) {
    const Status s = replan_start(grid, from, seed);
    return s == Status::kOk ? step_to_end() : s;
  }

  // How the last search began: a plan (kNone), or a replan that kept the
  // path ahead, repaired it with a detour, or widened to a full plan.
  enum class Replan : std::uint8_t { kNone, kKept, kRepaired, kWidened };
  Replan replan_kind() const { return replan_; }

 private:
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

  // A refused replan: like a refused start, no path behind.
  Status refuse(Status why) {
    phase_ = Phase::kIdle;
    have_gbest_ = false;
    replan_ = Replan::kNone;
    return why;
  }

 public:

  // Does at most `budget` units of work, then returns kRunning or the final
  // status: kOk (collision-free best path within the flight limits),
  // kNotFlyable (collision-free, but no path found within the limits), kNoPathFound, kUnreachable
  // (proven by the guide wave) or kRouteOverCapacity (no free path, and the
  // guide route needs more waypoints than MaxWaypoints). A unit is one fitness evaluation or one
  // refinement trial (both counted in progress().evaluations), or one layer of
  // the guide wave or one step of its route trace (both counted as none); so evaluations grow by at most `budget`.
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
          if (!fly_.step()) finish_flyable();
          break;
        case Phase::kDetour:
          if (!guide_.grow(detour_before_)) finish_detour();
          break;
        case Phase::kIdle:
        case Phase::kDone:
          break;
      }
      if (phase_ != Phase::kDone && params_.max_evaluations != 0U && evaluations_ >= params_.max_evaluations) {
        finish(StopReason::kEvaluationLimit);
      }
    }
    return status();
  }

  // start() and step() to the end in one call.
  Status plan(const Grid& grid, const Cell& start_cell, const Cell& goal_cell, const Params& params,
              std::uint32_t seed, Scratch* scratch = nullptr, FlyableStore* fly = nullptr) {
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
  enum class Phase : std::uint8_t { kIdle, kInit, kSwarm, kRefine, kGuide, kFlyable, kDetour, kDone };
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

  // --- one unit of work each ---------------------------------------------

  // Guide pass p (0: face wave, 1: diagonal wave) seeds particle p + 1; its
  // turning points wait in that particle's first columns until it is placed.
  int guide_particle(int pass) const { return params_.particles > pass + 1 ? pass + 1 : 0; }
  bool guide_seeded(int k) const {
    for (int pass = 0; pass < guide_seeded_; ++pass)
      if (k == guide_particle(pass)) return true;
    return false;
  }

  void init_particle(int k) {
    Waypoints& x = x_[k];
    const int n = waypoints();
    const Vec3 origin = eval_.start();
    const Vec3 target = eval_.goal();
    if (guide_seeded(k)) {
      const int pass = k == guide_particle(1) && guide_seeded_ > 1 ? 1 : 0;
      Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
      for (int i = 0; i < route_turns_[pass]; ++i) turns[i] = x.col(i);
      spread_along(turns, route_turns_[pass], x);
    } else if (params_.straight_line_particle && k == 0) {
      for (int i = 0; i < n; ++i) {
        const float f = static_cast<float>(i + 1) / static_cast<float>(n + 1);
        x.col(i) = origin + f * (target - origin);
      }
    } else {
      for (int i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) x(a, i) = rng_.uniform(init_lo_(a), init_hi_(a));
      sort_along_route(x);
    }
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) v_[k](a, i) = rng_.uniform(-params_.max_speed, params_.max_speed);
    settle(x);
    ++evaluations_;
    cost_[k] = eval_.evaluate(x);
    pbest_[k] = x;
    pbest_cost_[k] = cost_[k];
    improved_[k] = true;
    offer_gbest(pbest_[k], pbest_cost_[k]);
  }

  void move_particle(int k) {
    Waypoints& x = x_[k];
    Waypoints& v = v_[k];
    const int n = waypoints();
    const float w = (params_.adaptive_inertia && improved_[k]) ? params_.inertia_improved : params_.inertia;
    const float vmax = params_.max_speed;
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        const float r1 = rng_.uniform();
        const float r2 = rng_.uniform();
        const float xi = x(a, i);
        float vi = w * v(a, i);
        vi = vi + params_.c1 * r1 * (pbest_[k](a, i) - xi);
        vi = vi + params_.c2 * r2 * (gbest_(a, i) - xi);
        vi = vi > vmax ? vmax : (vi < -vmax ? -vmax : vi);
        v(a, i) = vi;
        x(a, i) = xi + vi;
      }
    }
    settle(x);
    ++evaluations_;
    cost_[k] = eval_.evaluate(x, pbest_cost_[k].blocked_cells);  // worse than pbest: no need to finish
    improved_[k] = cost_[k] < pbest_cost_[k];
    if (improved_[k]) {
      pbest_[k] = x;
      pbest_cost_[k] = cost_[k];
      offer_gbest(pbest_[k], pbest_cost_[k]);
    }
  }

  // A guide wave has ended. Before the swarm (guide_first) its route waits
  // for its particle; as the guide_after fallback it is offered to gbest at
  // once. A wave that proved the goal unreachable ends the search.
  void finish_guide() {
    const bool before_swarm = !has_gbest();
    const int pass = guide_.pass();
    phase_ = before_swarm ? Phase::kInit : Phase::kSwarm;
    cursor_ = 0;
    Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
    const int m = guide_.take_route(start_cell_, goal_cell_, turns);
    if (m < 0) {
      finish(StopReason::kProvenUnreachable);
      return;
    }
    if (before_swarm) {
      Waypoints& x = x_[guide_particle(pass)];
      for (int i = 0; i < m; ++i) x.col(i) = turns[i];
      route_turns_[pass] = m;
      guide_seeded_ = pass + 1;
      if (m > waypoints()) eval_.set_waypoints(m);  // every particle gets the room the route needs
    } else {
      if (m > waypoints()) grow_waypoints(m);
      Waypoints guide;
      spread_along(turns, m, guide);
      ++evaluations_;
      offer_gbest(guide, eval_.evaluate(guide));
    }
    // The face wave's and the diagonal wave's routes often go different ways
    // round a building; the swarm keeps whichever is shorter.
    if (pass == 0 && params_.guide_diagonal && (!before_swarm || params_.particles > 2)) {
      guide_.begin(eval_.grid(), goal_cell_, 1);
      phase_ = Phase::kGuide;
      return;
    }
    if (before_swarm) {
      begin_flyable();
      return;
    }
    // Restart the swarm around the best route.
    for (int k = 0; k < params_.particles; ++k) {
      for (int i = 0; i < waypoints(); ++i)
        for (int a = 0; a < 3; ++a) x_[k](a, i) = gbest_(a, i) + rng_.uniform(-1.0F, 1.0F);
      settle(x_[k]);
    }
  }

  // The guide_after fallback found a route with more turning points than the
  // swarm's n: gbest keeps its path with n' > n points (its segments split,
  // one evaluation), every pbest becomes that path, the new velocity columns
  // start at rest.
  void grow_waypoints(int n) {
    const int old = waypoints();
    Vec3 pts[static_cast<std::size_t>(MaxWaypoints)];
    for (int i = 0; i < old; ++i) pts[i] = gbest_.col(i);
    eval_.set_waypoints(n);
    spread_along(pts, old, gbest_);
    ++evaluations_;
    gbest_cost_ = eval_.evaluate(gbest_);
    for (int k = 0; k < params_.particles; ++k) {
      for (int i = old; i < n; ++i) v_[k].col(i) = Vec3::Zero();
      pbest_[k] = gbest_;
      pbest_cost_[k] = gbest_cost_;
    }
  }

  // Fills the particle's n waypoints from m turning points: the longest
  // segment is split at its midpoint (exact on the lattice, so the halves
  // of a free segment stay free) until there are n.
  void spread_along(const Vec3* turns, int m, Waypoints& out) const {
    Vec3 pts[static_cast<std::size_t>(MaxWaypoints) + 2U];
    int count = 0;
    pts[count++] = eval_.start();
    for (int i = 0; i < m; ++i) pts[count++] = turns[i];
    pts[count++] = eval_.goal();
    while (count < waypoints() + 2) {
      int longest = 0;
      float best = -1.0F;
      for (int j = 0; j + 1 < count; ++j) {
        const float len = segment_length(pts[j], pts[j + 1]);
        if (len > best && exact_midpoint(pts[j], pts[j + 1])) {
          best = len;
          longest = j;
        }
      }
      // With no exact midpoint left, a repeated point (a zero-length segment) is still free.
      const Vec3 mid = best >= 0.0F ? Vec3(0.5F * (pts[longest] + pts[longest + 1])) : pts[longest];
      for (int j = count; j > longest + 1; --j) pts[j] = pts[j - 1];
      pts[longest + 1] = mid;
      ++count;
    }
    for (int i = 0; i < waypoints(); ++i) out.col(i) = pts[i + 1];
  }

  static bool exact_midpoint(const Vec3& a, const Vec3& b) {
    LatticePoint la{}, lb{};
    if (!to_lattice(a, la) || !to_lattice(b, lb)) return false;
    return ((la.x + lb.x) % 2 == 0) && ((la.y + lb.y) % 2 == 0) && ((la.z + lb.z) % 2 == 0);
  }

  void finish_iteration_work(bool count_iteration) {
    cursor_ = refine_begin();
    phase_ = Phase::kSwarm;
    if (count_iteration) ++iteration_;
    // The error factor measures the progress of free paths: of their excess
    // over the flight limits while they break them, of their length after.
    const PathCost best = best_cost();
    const bool on_length = best.feasible();
    const float measure = on_length ? best.length : best.excess;
    if (on_length != stall_on_length_) {
      stall_on_length_ = on_length;
      stall_reference_ = -1.0F;
    }
    if (!best.collision_free()) {
      stall_reference_ = -1.0F;
      stall_since_ = iteration_;
      if (guide_.available() && params_.guide_after != 0U && !guide_.tried() && iteration_ >= params_.guide_after) {
        guide_.begin(eval_.grid(), goal_cell_, 0);
        phase_ = Phase::kGuide;
        return;
      }
    } else if (!count_iteration || measure < stall_reference_ * (1.0F - params_.error_factor) ||
               stall_reference_ < 0.0F) {
      stall_reference_ = measure;
      stall_since_ = iteration_;
    } else if (params_.stop_on_error_factor && iteration_ - stall_since_ >= stall_window()) {
      finish(StopReason::kConverged);
      return;
    }
    if (iteration_ >= iteration_limit_) {
      finish(StopReason::kIterationLimit);
    } else if (refine_only()) {
      phase_ = Phase::kRefine;  // no particle moves this iteration
    }
  }

  // A guide route seeded the swarm and gbest is feasible (collision-free and
  // within the flight limits): with Params::swarm_when_guided off, an
  // iteration is the gbest refinement alone. While the lattice's route is
  // polished (finish()), always.
  bool refine_only() const {
    if (polishing_ || replan_refining_) return true;
    return !params_.swarm_when_guided && params_.refine_gbest && guide_seeded_ > 0 && best_cost().feasible();
  }

  // The swarm's search ends. With a lattice route waiting, its best path is
  // put aside and the route is refined from the next iteration on, for up
  // to max_iterations more (ending by the error factor as usual); then the
  // shorter of the two is gbest. (Not after an evaluation limit: the caller
  // asked for no more work.)
  void finish(StopReason why) {
    stop_reason_ = why;
    if (replan_refining_ && !best_cost().feasible() && why != StopReason::kEvaluationLimit) {
      widen();  // the detour did not give a flyable path
      return;
    }
    if (replan_ == Replan::kKept && why != StopReason::kEvaluationLimit) stop_reason_ = StopReason::kPathStillFree;
    if (fly_outcome_ == FlyOutcome::kAdopted && !polishing_ && why != StopReason::kEvaluationLimit &&
        why != StopReason::kProvenNotFlyable) {
      polishing_ = true;
      swarm_best_ = gbest_;
      swarm_best_cost_ = gbest_cost_;
      Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
      for (int i = 0; i < fly_turns_; ++i) turns[i] = fly_route_.col(i);
      spread_along(turns, fly_turns_, gbest_);
      ++evaluations_;
      gbest_cost_ = eval_.evaluate(gbest_);
      refiner_.reset();
      const std::uint32_t limit = static_cast<std::uint32_t>(iteration_) + params_.max_iterations;
      iteration_limit_ = static_cast<std::uint16_t>(limit > 65535U ? 65535U : limit);
      stall_reference_ = -1.0F;
      stall_since_ = iteration_;
      stall_on_length_ = true;
      stop_reason_ = StopReason::kNone;
      cursor_ = 0;
      phase_ = Phase::kRefine;
      return;
    }
    if (polishing_ && swarm_best_cost_ < gbest_cost_) {
      gbest_ = swarm_best_;
      gbest_cost_ = swarm_best_cost_;
    }
    phase_ = Phase::kDone;
  }

  // The detour's wave ended: splice its route between the last free point
  // before the cut and the rejoining point, then refine around it.
  void finish_detour() {
    // The arrays of the splice are off the stack before a full plan starts.
    const Splice r = splice_detour();
    if (r == Splice::kUnreachable) {
      finish(StopReason::kProvenUnreachable);  // the goal's side of the cut does not reach the vehicle's
    } else if (r == Splice::kWiden) {
      widen();
    } else {
      refine_detour();
    }
  }
  enum class Splice : std::uint8_t { kSpliced, kUnreachable, kWiden };
  Splice splice_detour() {
    const Cell before = detour_before_;
    const Cell after = detour_after_;
    Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
    const int m = guide_.take_route(before, after, turns);
    if (m < 0) return Splice::kUnreachable;
    if (guide_.over_capacity()) return Splice::kWiden;
    // Start, the kept points before the cut, the detour from the cell
    // before it to the cell after it, the kept points after it, the goal.
    Vec3 path[2U * static_cast<std::size_t>(MaxWaypoints) + 4U];
    int n = 0;
    const auto put = [&](const Vec3& p) {
      if (n == 0 || !(path[n - 1] == p)) path[n++] = p;
    };
    put(eval_.start());
    for (int i = 1; i <= detour_from_; ++i) put(ahead_point(i));
    put(cell_centre(before));
    for (int i = 0; i < m; ++i) put(turns[i]);
    put(cell_centre(after));
    for (int i = detour_to_; i < ahead_count_; ++i) put(ahead_point(i));
    // Over the capacity: drop the points the path can do without (from the
    // last kept point the segment past them is free), first to last.
    if (n - 2 > MaxWaypoints) {
      int kept = 1;
      for (int i = 1; i + 1 < n; ++i) {
        if (n - 1 - i + kept - 1 > MaxWaypoints && segment_free(eval_.grid(), path[kept - 1], path[i + 1])) continue;
        path[kept++] = path[i];
      }
      path[kept++] = path[n - 1];
      n = kept;
      if (n - 2 > MaxWaypoints) return Splice::kWiden;
    }
    if (n - 2 > waypoints()) eval_.set_waypoints(n - 2);
    spread_along(path + 1, n - 2, gbest_);
    return Splice::kSpliced;
  }
  // The spliced path evaluated, then refined around the detour.
  void refine_detour() {
    const Cell before = detour_before_;
    const Cell after = detour_after_;
    ++evaluations_;
    gbest_cost_ = eval_.evaluate(gbest_);
    begin_refining();
    // Only the detour and kDetourMargin waypoints on either side are refined (the
    // kept parts were refined by the last search): from the cell before the
    // cut to the cell after it, where they are still waypoints.
    int lo = 0, hi = waypoints() - 1;
    const Vec3 from_centre = cell_centre(before), to_centre = cell_centre(after);
    for (int j = 0; j < waypoints(); ++j)
      if (Vec3(gbest_.col(j)) == from_centre) {
        lo = j;
        break;
      }
    for (int j = waypoints() - 1; j >= 0; --j)
      if (Vec3(gbest_.col(j)) == to_centre) {
        hi = j;
        break;
      }
    refine_first_ = lo > kDetourMargin ? lo - kDetourMargin : 0;
    refine_end_ = hi + 1 + kDetourMargin < waypoints() ? hi + 1 + kDetourMargin : waypoints();
    if (refine_first_ >= refine_end_) refine_first_ = 0;
    cursor_ = refine_first_;
  }
  void begin_refining() {
    replan_refining_ = true;
    refine_first_ = 0;
    refine_end_ = waypoints();
    refiner_.reset();
    stall_reference_ = -1.0F;
    stall_since_ = iteration_;
    stall_on_length_ = true;
    cursor_ = 0;
    phase_ = Phase::kRefine;
  }
  // The error factor's window: a replan's refinement starts from a path
  // refined once already, so it stops after kReplanStall iterations without
  // progress (or the params' window, when shorter).
  static constexpr std::uint16_t kReplanStall = 5;
  static constexpr int kDetourMargin = 2;  // waypoints refined on either side of a detour
  std::uint16_t stall_window() const {
    return replan_refining_ && params_.stall_iterations > kReplanStall ? kReplanStall : params_.stall_iterations;
  }
  // The waypoints one refinement iteration visits: all, or a replan's detour.
  int refine_begin() const { return replan_refining_ ? refine_first_ : 0; }
  int refine_stop() const { return replan_refining_ ? refine_end_ : waypoints(); }

  // Point i of the path ahead: the start, fly_route_'s, the goal.
  Vec3 ahead_point(int i) const {
    if (i <= 0) return eval_.start();
    if (i >= ahead_count_ - 1) return eval_.goal();
    return fly_route_.col(i - 1);
  }

  // The replan widens to a full plan from the vehicle's cell (the work so
  // far stays counted).
  void widen() {
    const std::uint32_t spent = evaluations_;
    const Params last = params_;  // a copy: start() assigns params_
    const Cell from = start_cell_;
    if (start(eval_.grid(), from, goal_cell_, last, seed_, guide_.scratch(), fly_lent_) != Status::kOk)
      return;  // cannot happen: the replan validated the same cells and params
    evaluations_ = spent;
    replan_ = Replan::kWidened;
  }

  // Before the swarm, with flight limits and a store: the lattice search.
  void begin_flyable() {
    if (fly_store_ == nullptr || fly_outcome_ != FlyOutcome::kNotRun) return;
    fly_.begin(eval_.grid(), start_cell_, goal_cell_, eval_.limits(), *fly_store_);
    fly_outcome_ = FlyOutcome::kUndecided;
    phase_ = Phase::kFlyable;
  }

  // The lattice search ended. Proven: the search ends kNotFlyable. A route
  // that fits MaxWaypoints waits for the end of the swarm (finish()); every
  // particle gets the room it needs. Otherwise the swarm runs as it would
  // without the lattice (kFlyableUndecided or kRouteOverCapacity if it finds
  // no flyable path).
  void finish_flyable() {
    phase_ = Phase::kInit;
    cursor_ = 0;
    if (fly_.exhausted()) {
      if (fly_.decides()) {
        fly_outcome_ = FlyOutcome::kProvenNone;
        finish(StopReason::kProvenNotFlyable);
      }
      return;
    }
    if (!fly_.found()) return;  // over its store's capacity: undecided
    fly_turns_ = fly_.route(MaxWaypoints, [this](int k, const Vec3& p) { fly_route_.col(k) = p; });
    if (fly_turns_ > MaxWaypoints) {
      fly_outcome_ = FlyOutcome::kOverWaypoints;
      return;
    }
    fly_outcome_ = FlyOutcome::kAdopted;
    if (fly_turns_ > waypoints()) eval_.set_waypoints(fly_turns_);
  }

  // --- helpers ------------------------------------------------------------

  // Insertion sort of the waypoints by their projection on S->D, so a random
  // particle starts as a path that goes forward rather than a zig-zag.
  void sort_along_route(Waypoints& x) const {
    const Vec3 dir = eval_.goal() - eval_.start();
    const int n = waypoints();
    for (int i = 1; i < n; ++i) {
      const Vec3 key = x.col(i);
      const float kp = along(key, dir);
      int j = i - 1;
      while (j >= 0 && along(x.col(j), dir) > kp) {
        x.col(j + 1) = x.col(j);
        --j;
      }
      x.col(j + 1) = key;
    }
  }
  float along(const Vec3& p, const Vec3& dir) const {
    const Vec3 r = p - eval_.start();
    return r.x() * dir.x() + r.y() * dir.y() + r.z() * dir.z();
  }

  // Clamp into the grid, round onto the lattice, repair waypoints in obstacles.
  void settle(Waypoints& x) const {
    for (int i = 0; i < waypoints(); ++i) {
      Vec3 p = x.col(i);
      eval_.clamp_to_grid(p);
      Evaluator::snap(p);
      if (params_.repair_radius > 0U && !point_free(eval_.grid(), p)) repair(p);
      x.col(i) = p;
    }
  }

  // The paper's repair: a waypoint inside an obstacle is relocated outside it,
  // to the centre of the nearest free cell within repair_radius (Chebyshev
  // shells, nearest by Euclidean distance within the first shell that has one).
  void repair(Vec3& p) const {
    const Cell c = cell_at(p);
    const int radius = params_.repair_radius;
    for (int r = 1; r <= radius; ++r) {
      bool found = false;
      float best_d2 = 0.0F;
      Cell best{0, 0, 0};
      for (int dz = -r; dz <= r; ++dz)
        for (int dy = -r; dy <= r; ++dy)
          // Inside the shell's y/z faces every x is on the shell; elsewhere only x = -r and x = r.
          for (int dx = -r; dx <= r; dx += (dy == -r || dy == r || dz == -r || dz == r) ? 1 : 2 * r) {
            const Cell q{c.x + dx, c.y + dy, c.z + dz};
            if (eval_.grid().blocked(q)) continue;
            const float ex = static_cast<float>(q.x) - p.x();
            const float ey = static_cast<float>(q.y) - p.y();
            const float ez = static_cast<float>(q.z) - p.z();
            const float d2 = ex * ex + ey * ey + ez * ez;
            if (!found || d2 < best_d2) {
              found = true;
              best_d2 = d2;
              best = q;
            }
          }
      if (found) {
        p = cell_centre(best);
        return;
      }
    }
    // Nothing free nearby: leave it; the cost counts the collision.
  }

  void offer_gbest(const Waypoints& x, const PathCost& c) {
    if (!has_gbest() || c < gbest_cost_) {
      gbest_ = x;
      gbest_cost_ = c;
      have_gbest_ = true;
    }
  }

  GuideSeeder<Grid, MaxWaypoints> guide_{};
  FlyableSearch<Grid> fly_{};
  FlyableStore* fly_store_ = nullptr;  // lent to this search (flight limits set)
  FlyableStore* fly_lent_ = nullptr;   // lent by the caller, kept for a replan
  FlyOutcome fly_outcome_ = FlyOutcome::kNotRun;
  // A replan: how it began; the path ahead of the vehicle (ahead_count_
  // points, the vehicle's cell first) and the detour's ends in it.
  Replan replan_ = Replan::kNone;
  int ahead_count_ = 0;  // its interior points wait in fly_route_, unused by a replan's detour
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
