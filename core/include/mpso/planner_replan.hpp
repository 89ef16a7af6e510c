// mpso::Planner, the replan (replan_start(), replan() and what they use):
// the path ahead of the vehicle kept, repaired with a detour, or widened to
// a full plan; the refinement of a replan's path. The contract is at the
// declarations in planner.hpp, which includes this file at its end (include
// planner.hpp, not this file); the geometry is replan_path.hpp's.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/params.hpp"
#include "mpso/replan_path.hpp"
#include "mpso/segment.hpp"
#include "mpso/status.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid, int MaxParticles, int MaxWaypoints>
inline Status Planner<Grid, MaxParticles, MaxWaypoints>::replan_start(const Grid& grid, const Cell& from,
                                                                      std::uint32_t seed) {
  if (phase_ == Phase::kIdle || !have_gbest_) return refuse(Status::kNoEarlierSearch);
  const Status valid = validate(grid, from, goal_cell_, params_);
  if (valid != Status::kOk) return refuse(valid);
  replan_step_ = &Planner::replan_step_hook;
  // A full plan only after the path's arrays are off the stack (the
  // static stack bound sums the deepest chain).
  if (!replan_ahead(grid, from, seed)) widen();
  return Status::kOk;
}

// One unit of a replan's own phases (step()). kReplanEnd: a candidate's
// refinement ended (finish()); the next one is refined, or the replan
// widens when none gave a flyable path, or the search ends.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::replan_step_hook(Planner& p) {
  switch (p.phase_) {
    case Phase::kDetour:
      p.detour_step();
      break;
    case Phase::kRetrace:
      if (!p.guide_.grow(p.start_cell_)) p.finish_retrace();
      break;
    case Phase::kRetraceTail:
      if (!p.guide_.grow(p.detour_after_)) p.finish_tail();
      break;
    default:  // kReplanEnd
      if (!p.pick_replan_candidate()) break;
      if (!p.best_cost().feasible()) {
        p.widen();  // the detour did not give a flyable path
        break;
      }
      p.end_search(p.stop_reason_);
      break;
  }
}

template <class Grid, int MaxParticles, int MaxWaypoints>
inline Status Planner<Grid, MaxParticles, MaxWaypoints>::replan(const Grid& grid, const Cell& from,
                                                                std::uint32_t seed) {
  const Status s = replan_start(grid, from, seed);
  return s == Status::kOk ? step_to_end() : s;
}

// The replan's first part (`from` and the goal validated): the path ahead
// kept, or a detour begun; false when it must widen to a full plan.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::replan_ahead(const Grid& grid, const Cell& from,
                                                                    std::uint32_t seed) {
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
  const Vec3 off = here - onto;
  off_path_ = FlightLimits::dot3(off, off) > 1.0F;
  Evaluator::snap(onto);
  Vec3 path[static_cast<std::size_t>(MaxWaypoints) + 2U];
  int ahead = 0;
  path[ahead++] = here;
  for (int i = seg + 1; i < count; ++i)
    if (ahead > 1 || !(points[i] == here)) path[ahead++] = points[i];
  if (ahead < 2) path[ahead++] = eval_.goal();  // `from` is where the last path ended
  // (The retraced route and a refined candidate wait in particles 0 and 1.)
  const bool wave_held = MaxParticles >= 2 && guide_.holds_wave_to(grid, goal_cell_);  // before setup() forgets it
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
  for (int i = 1; i + 1 < ahead; ++i) fly_route_.col(i - 1) = path[i];  // free until a widened search's lattice
  ahead_count_ = ahead;
  if (wave_held) {
    // First the route the last wave's labels give from here, as a cold plan
    // would trace it from a new wave: it competes with the path ahead.
    guide_.begin_retrace(grid, from);
    phase_ = Phase::kRetrace;
    return true;
  }
  return keep_or_detour();
}

// The path ahead (gbest, evaluated) kept and refined (next to the vehicle
// when it is on the path) when it is free and within the limits; else a
// detour begun; false when it must widen.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::keep_or_detour() {
  Vec3 path[static_cast<std::size_t>(MaxWaypoints) + 2U];
  for (int i = 0; i < ahead_count_; ++i) path[i] = ahead_point(i);
  const Grid& grid = eval_.grid();
  if (gbest_cost_.feasible()) {
    if (retraced_is_shorter()) {
      adopt_retraced();
      return true;
    }
    // The vehicle on the last path: that path was refined once, but next
    // to the vehicle; a retraced route near it would end where it does.
    if (!off_path_ && have_retraced_ && !strays_from(path, ahead_count_)) have_retraced_ = false;
    begin_refining();
    if (!off_path_ && kKeptRefined < waypoints()) refine_end_ = kKeptRefined;
    return true;
  }
  const int cut = blocked_segment(grid, path, ahead_count_);
  if (cut < 0 || !guide_.available()) return false;  // free but over the flight limits, or no scratch for a detour
  replan_ = Replan::kRepaired;
  detour_from_ = cut;
  detour_to_ = rejoin(grid, path, ahead_count_, cut);
  detour_before_ = cell_at(path[cut]);
  detour_after_ = cell_at(first_free_after(grid, path[detour_to_ - 1], path[detour_to_]));
  if (MaxParticles >= 2 && guide_.holds_wave_to(grid, goal_cell_)) {
    // Past the cut, the route the last wave gives from there, before the
    // detour's wave clears it: a cold plan would not keep the old tail.
    guide_.begin_retrace(grid, detour_after_);
    phase_ = Phase::kRetraceTail;
    return true;
  }
  begin_detour();
  return true;
}

// The detour's wave: 26-neighbour moves (pass 1), as a cold plan's second guide.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::begin_detour() {
  // First in the box of the cut's two ends grown by kDetourRegion cells on
  // every side (a 7x7x7 box on the path needs 4): a wave over the whole
  // grid labels the ball around the rejoining point, most of a small grid.
  const CellBox region = box_around(detour_before_, detour_after_, Cell{kDetourRegion, kDetourRegion, kDetourRegion});
  guide_.begin(eval_.grid(), detour_after_, detour_before_, 1, &region);
  phase_ = Phase::kDetour;
}

// One unit of the detour's wave; a region that holds no detour is widened
// to the whole grid, whose wave alone can prove the goal unreachable.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::detour_step() {
  if (guide_.grow(detour_before_)) return;
  if (guide_.region_exhausted()) {
    guide_.begin(eval_.grid(), detour_after_, detour_before_, 1);
  } else {
    finish_detour();
  }
}

// The tail's retrace ended: its turning points, when it has a route that
// fits, replace the path ahead after the cut; then the detour.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_tail() {
  Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
  const int m = guide_.take_retrace(detour_after_, turns);
  if (m >= 0 && detour_to_ + m - 1 <= MaxWaypoints) {
    for (int k = 0; k < m; ++k) fly_route_.col(detour_to_ + k - 1) = turns[k];
    ahead_count_ = detour_to_ + m + 1;  // then the goal
  }
  begin_detour();
}

// The retrace ended: its route, when it has one free and within the
// limits, waits in spare(0) as a second candidate; the path ahead goes on
// as without a held wave. When that cannot go on, the retraced route is
// refined alone (kRerouted), else the replan widens.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_retrace() {
  const int kept_n = waypoints();
  const int m = retraced_into(spare(0));
  if (m >= 0) {
    ++evaluations_;
    const PathCost traced = eval_.evaluate(spare(0));
    if (traced.feasible()) {
      retraced_cost_ = traced;
      retraced_n_ = waypoints();
      have_retraced_ = true;
    }
    eval_.set_waypoints(kept_n);  // gbest keeps the path ahead's count
  }
  if (keep_or_detour()) return;
  if (have_retraced_) adopt_retraced();  // rather than a full plan
  else widen();
}

// A replan refines up to two candidates, one after the other: the path
// ahead (kept or detoured) and the retraced route. When the first ends, it
// waits in spare(1) and the second is refined (false: the search goes on);
// when the second ends, gbest becomes the better of the two.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::pick_replan_candidate() {
  if (have_retraced_) {
    if (best_cost().feasible()) {
      spare(1) = gbest_;
      other_cost_ = gbest_cost_;
      other_n_ = waypoints();
      other_kind_ = replan_;
      have_other_ = true;
    }
    adopt_retraced();
    return false;
  }
  if (have_other_ && (!gbest_cost_.feasible() || other_cost_ < gbest_cost_)) {
    eval_.set_waypoints(other_n_);
    gbest_ = spare(1);
    gbest_cost_ = other_cost_;
    replan_ = other_kind_;
  }
  have_other_ = false;
  return true;
}

// The retraced route, as it is, is clearly shorter than the path ahead as
// it is (kept or spliced; kClearlyShorter): only the retraced route is
// refined, as the refinement rarely makes up that much.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::retraced_is_shorter() const {
  return have_retraced_ && (!gbest_cost_.feasible() || retraced_cost_.length < kClearlyShorter * gbest_cost_.length);
}

// The retraced route (spare(0)) strays kSameCorridor cells or more from the
// path ahead (path[0..count)), or the path ahead from it.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::strays_from(const Vec3* path, int count) {
  const Waypoints& traced = spare(0);
  const int n = retraced_n_ + 2;
  const Vec3 first = eval_.start(), last = eval_.goal();
  const auto traced_point = [&](int i) -> Vec3 { return i == 0 ? first : (i == n - 1 ? last : Vec3(traced.col(i - 1))); };
  const auto ahead = [path](int i) -> Vec3 { return path[i]; };
  return corridor_gap2(traced_point, n, ahead, count) >= kSameCorridor * kSameCorridor;
}

// A replan's particle storage, unused while it refines (two particles or more).
template <class Grid, int MaxParticles, int MaxWaypoints>
inline auto Planner<Grid, MaxParticles, MaxWaypoints>::spare(int k) -> Waypoints& {
  return x_[MaxParticles > 1 ? k : 0];
}

// The retraced route (waiting in spare(0)) becomes gbest, refined whole.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::adopt_retraced() {
  eval_.set_waypoints(retraced_n_);
  gbest_ = spare(0);
  gbest_cost_ = retraced_cost_;
  have_retraced_ = false;
  replan_ = Replan::kRerouted;
  begin_refining();
}

// The retraced route spread over `out` (the waypoint count grown when its
// turns need more); its turn count, or -1 when there is none.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline int Planner<Grid, MaxParticles, MaxWaypoints>::retraced_into(Waypoints& out) {
  Vec3 turns[static_cast<std::size_t>(MaxWaypoints)];
  const int m = guide_.take_retrace(start_cell_, turns);
  if (m < 0) return -1;
  if (m > waypoints()) eval_.set_waypoints(m);
  spread_along(turns, m, out);
  return m;
}

// gbest becomes path[0..count) (its first point the search's start),
// evaluated.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::evaluate_ahead(const Vec3* path, int count) {
  if (count - 2 > waypoints()) eval_.set_waypoints(count - 2);
  spread_along(path + 1, count - 2, gbest_);
  ++evaluations_;
  gbest_cost_ = eval_.evaluate(gbest_);
  have_gbest_ = true;
}

// A refused replan: like a refused start, no path behind.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline Status Planner<Grid, MaxParticles, MaxWaypoints>::refuse(Status why) {
  phase_ = Phase::kIdle;
  have_gbest_ = false;
  replan_ = Replan::kNone;
  return why;
}

// The detour's wave ended: splice its route between the last free point
// before the cut and the rejoining point, then refine around it.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_detour() {
  // The arrays of the splice are off the stack before a full plan starts.
  const Splice r = splice_detour();
  if (r == Splice::kUnreachable) {
    finish(StopReason::kProvenUnreachable);  // the goal's side of the cut does not reach the vehicle's
  } else if (r == Splice::kWiden) {
    if (have_retraced_) adopt_retraced();
    else widen();
  } else {
    ++evaluations_;
    gbest_cost_ = eval_.evaluate(gbest_);
    if (retraced_is_shorter()) adopt_retraced();
    else refine_detour();
  }
}

template <class Grid, int MaxParticles, int MaxWaypoints>
inline auto Planner<Grid, MaxParticles, MaxWaypoints>::splice_detour() -> Splice {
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

// The spliced path (gbest, evaluated) refined around the detour.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::refine_detour() {
  const Cell before = detour_before_;
  const Cell after = detour_after_;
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::begin_refining() {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline std::uint16_t Planner<Grid, MaxParticles, MaxWaypoints>::stall_window() const {
  return replan_refining_ && params_.stall_iterations > kReplanStall ? kReplanStall : params_.stall_iterations;
}

// The waypoints one refinement iteration visits: all, or a replan's detour.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline int Planner<Grid, MaxParticles, MaxWaypoints>::refine_begin() const {
  return replan_refining_ ? refine_first_ : 0;
}

template <class Grid, int MaxParticles, int MaxWaypoints>
inline int Planner<Grid, MaxParticles, MaxWaypoints>::refine_stop() const {
  return replan_refining_ ? refine_end_ : waypoints();
}

// Point i of the path ahead: the start, fly_route_'s, the goal.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline Vec3 Planner<Grid, MaxParticles, MaxWaypoints>::ahead_point(int i) const {
  if (i <= 0) return eval_.start();
  if (i >= ahead_count_ - 1) return eval_.goal();
  return fly_route_.col(i - 1);
}

// The replan widens to a full plan from the vehicle's cell (the work so
// far stays counted).
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::widen() {
  const std::uint32_t spent = evaluations_;
  const Params last = params_;  // a copy: setup() assigns params_
  const Cell from = start_cell_;
  if (begin_search(eval_.grid(), from, goal_cell_, last, seed_, guide_.scratch(), fly_lent_) != Status::kOk)
    return;  // cannot happen: the replan validated the same cells and params
  evaluations_ = spent;
  replan_ = Replan::kWidened;
}

}  // namespace mpso
