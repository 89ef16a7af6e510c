// mpso::Planner, the routes it is given: the guide waves' (seeding a
// particle, or offered to gbest as the guide_after fallback) and the
// limit-aware lattice search's (polished after the swarm), both spread over
// the search's waypoints; and the end of the swarm's search (finish()).
// planner.hpp includes this file at its end (include planner.hpp, not this
// file).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/path_cost.hpp"
#include "mpso/stop_reason.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// A guide wave has ended. Before the swarm (guide_first) its route waits
// for its particle; as the guide_after fallback it is offered to gbest at
// once. A wave that proved the goal unreachable ends the search.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_guide() {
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
    if (guide_seeded_ < pass + 1) guide_seeded_ = pass + 1;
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
  if (before_swarm && pass == 1 && both_guides_first()) {
    guide_.begin(eval_.grid(), goal_cell_, start_cell_, 0);
    phase_ = Phase::kGuide;
    return;
  }
  if (pass == 0 && params_.guide_diagonal && !before_swarm) {
    guide_.begin(eval_.grid(), goal_cell_, start_cell_, 1);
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

// Both guide routes seed particles before the swarm: the diagonal wave runs
// first, so the face wave's labels are the ones left in the scratch for a
// replan to retrace (on 64^3 cities its routes refine shorter more often).
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::both_guides_first() const {
  return params_.guide_diagonal && params_.particles > 2;
}

// The guide_after fallback found a route with more turning points than the
// swarm's n: gbest keeps its path with n' > n points (its segments split,
// one evaluation), every pbest becomes that path, the new velocity columns
// start at rest.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::grow_waypoints(int n) {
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
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::spread_along(const Vec3* turns, int m, Waypoints& out) const {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::exact_midpoint(const Vec3& a, const Vec3& b) {
  LatticePoint la{}, lb{};
  if (!to_lattice(a, la) || !to_lattice(b, lb)) return false;
  return ((la.x + lb.x) % 2 == 0) && ((la.y + lb.y) % 2 == 0) && ((la.z + lb.z) % 2 == 0);
}

// The swarm's search ends. With a lattice route waiting, its best path is
// put aside and the route is refined from the next iteration on, for up
// to max_iterations more (ending by the error factor as usual); then the
// shorter of the two is gbest. (Not after an evaluation limit: the caller
// asked for no more work.)
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish(StopReason why) {
  stop_reason_ = why;
  if (replan_refining_ && why != StopReason::kEvaluationLimit && phase_ != Phase::kReplanEnd) {
    phase_ = Phase::kReplanEnd;  // the next unit: the replan's candidates (replan_step_hook), then end_search()
    return;
  }
  end_search(why);
}

// finish() but a replan's choice of candidate.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::end_search(StopReason why) {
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

// Before the swarm, with flight limits and a store: the lattice search.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::begin_flyable() {
  if (fly_store_ == nullptr || fly_step_ == nullptr || fly_outcome_ != FlyOutcome::kNotRun) return;
  fly_begun_ = false;
  fly_outcome_ = FlyOutcome::kUndecided;
  phase_ = Phase::kFlyable;
}

// One unit of the lattice search (step()): its begin(), then its steps.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::fly_step_hook(Planner& p) {
  if (!p.fly_begun_) {
    p.fly_.begin(p.eval_.grid(), p.start_cell_, p.goal_cell_, p.eval_.limits(), *p.fly_store_);
    p.fly_begun_ = true;
  } else if (!p.fly_.step()) {
    p.finish_flyable();
  }
}

// The lattice search ended. Proven: the search ends kNotFlyable. A route
// that fits MaxWaypoints waits for the end of the swarm (finish()); every
// particle gets the room it needs. Otherwise the swarm runs as it would
// without the lattice (kFlyableUndecided or kRouteOverCapacity if it finds
// no flyable path).
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_flyable() {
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

}  // namespace mpso
