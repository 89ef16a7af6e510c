// mpso::Planner, the swarm: its particles placed and moved (one fitness
// evaluation each), the end of an iteration (the error factor, the guide
// fallback, the iteration cap), and the waypoints settled on the grid.
// planner.hpp includes this file at its end (include planner.hpp, not this
// file).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mpso/cell.hpp"
#include "mpso/lattice.hpp"
#include "mpso/path_cost.hpp"
#include "mpso/segment.hpp"
#include "mpso/stop_reason.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

// --- one unit of work each ---------------------------------------------

// Guide pass p (0: face wave, 1: diagonal wave) seeds particle p + 1; its
// turning points wait in that particle's first columns until it is placed.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline int Planner<Grid, MaxParticles, MaxWaypoints>::guide_particle(int pass) const {
  return params_.particles > pass + 1 ? pass + 1 : 0;
}

template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::guide_seeded(int k) const {
  for (int pass = 0; pass < guide_seeded_; ++pass)
    if (k == guide_particle(pass)) return true;
  return false;
}

template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::init_particle(int k) {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::move_particle(int k) {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::finish_iteration_work(bool count_iteration) {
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
      guide_.begin(eval_.grid(), goal_cell_, start_cell_, 0);
      phase_ = Phase::kGuide;
      return;
    }
  } else if (!count_iteration || measure < stall_reference_ * (1.0F - required_progress(on_length)) ||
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

// The error factor, but for a swarm that still breaks the flight limits
// while the lattice's feasible route waits to be polished: its excess must
// halve within every stall window, or it gives way to the route. (Its
// refinement can shave the excess by a sliver an iteration for hundreds of
// iterations, each a relative step far above the error factor, and end
// infeasible all the same; a swarm that does reach the limits halves its
// excess every few iterations on the way.)
template <class Grid, int MaxParticles, int MaxWaypoints>
inline float Planner<Grid, MaxParticles, MaxWaypoints>::required_progress(bool on_length) const {
  return !on_length && fly_outcome_ == FlyOutcome::kAdopted && !polishing_ ? kLimitedProgress : params_.error_factor;
}

// A guide route seeded the swarm and gbest is feasible (collision-free and
// within the flight limits): with Params::swarm_when_guided off, an
// iteration is the gbest refinement alone. While the lattice's route is
// polished (finish()), always.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline bool Planner<Grid, MaxParticles, MaxWaypoints>::refine_only() const {
  if (polishing_ || replan_refining_) return true;
  return !params_.swarm_when_guided && params_.refine_gbest && guide_seeded_ > 0 && best_cost().feasible();
}

// --- helpers ------------------------------------------------------------

// Insertion sort of the waypoints by their projection on S->D, so a random
// particle starts as a path that goes forward rather than a zig-zag.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::sort_along_route(Waypoints& x) const {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline float Planner<Grid, MaxParticles, MaxWaypoints>::along(const Vec3& p, const Vec3& dir) const {
  const Vec3 r = p - eval_.start();
  return r.x() * dir.x() + r.y() * dir.y() + r.z() * dir.z();
}

// Clamp into the grid, round onto the lattice, repair waypoints in obstacles.
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::settle(Waypoints& x) const {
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
template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::repair(Vec3& p) const {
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

template <class Grid, int MaxParticles, int MaxWaypoints>
inline void Planner<Grid, MaxParticles, MaxWaypoints>::offer_gbest(const Waypoints& x, const PathCost& c) {
  if (!has_gbest() || c < gbest_cost_) {
    gbest_ = x;
    gbest_cost_ = c;
    have_gbest_ = true;
  }
}

}  // namespace mpso
