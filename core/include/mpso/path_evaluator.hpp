// The fitness of paths S, P1 .. Pn, D over one grid: whole paths for the
// swarm, two-segment pieces for the gbest refinement, summed in one fixed
// order so that the same path always has the same bits. Also the two rules
// every waypoint obeys: inside the grid's cell-centre box, on the lattice.
// With flight limits set, a path's cost also carries its excess over them.
#pragma once

#include <cstdint>

#include "mpso/flight_limits.hpp"
#include "mpso/lattice.hpp"
#include "mpso/path_cost.hpp"
#include "mpso/point_store.hpp"
#include "mpso/vec3.hpp"

namespace mpso {

template <class Grid, int MaxWaypoints>
class PathEvaluator {
 public:
  using Waypoints = PointStore<MaxWaypoints>;

  void reset(const Grid& grid, const Vec3& start, const Vec3& goal, int waypoints) {
    grid_ = &grid;
    start_ = start;
    goal_ = goal;
    n_ = waypoints;
    const Cell e = grid.extent();
    upper_ = Vec3(static_cast<float>(e.x - 1), static_cast<float>(e.y - 1), static_cast<float>(e.z - 1));
  }
  void set_waypoints(int n) { n_ = n; }
  void set_limits(const FlightLimits& limits) { limits_ = limits; }

  const Grid& grid() const { return *grid_; }
  Vec3 start() const { return start_; }
  Vec3 goal() const { return goal_; }
  Vec3 upper() const { return upper_; }  // largest cell-centre coordinate on each axis
  int waypoints() const { return n_; }
  const FlightLimits& limits() const { return limits_; }

  // Cost of a whole path. Once more than `cap` blocked cells are found the
  // walk stops early and the (partial) cost returned is certain to compare
  // worse than any cost with at most `cap` blocked cells; below the cap the
  // result is exact.
  [[gnu::noinline]] PathCost evaluate(const Waypoints& x, std::uint32_t cap = UINT32_MAX - kMaxBlockedPerSegment) const {
    PathCost total{0U, 0.0F, 0.0F};
    Vec3 prev = start_;
    const Vec3 end = goal_;
    for (int i = 0; i <= n_; ++i) {
      const Vec3 next = i == n_ ? end : Vec3(x.col(i));
      const std::uint32_t room = cap - total.blocked_cells + 1U;
      const PathCost c = segment_cost(*grid_, prev, next, room < kMaxBlockedPerSegment ? room : kMaxBlockedPerSegment);
      total.blocked_cells += c.blocked_cells;
      total.length = total.length + c.length;
      if (total.blocked_cells > cap) return total;
      prev = next;
    }
    total.excess = excess(x);
    return total;
  }

  // The flight-limit excess of S, x, D (flight_limits.hpp), with column
  // `moved` read as `p` when moved >= 0 (a refinement trial); 0 without
  // limits. Summed in path order; O(n), no grid access.
  // With a turn radius, each straight run (between corners) is judged when
  // it ends: at the next corner, or at the goal.
  float excess(const Waypoints& x, int moved = -1, const Vec3& p = Vec3::Zero()) const {
    if (!limits_.any()) return 0.0F;
    float total = 0.0F;
    Vec3 prev = start_;
    const Vec3 end = goal_;
    Vec3 heading = Vec3::Zero();  // the last segment of non-zero length
    bool have_heading = false;
    float run = 0.0F;   // the current straight run's length
    float t_in = 0.0F;  // the tangent of the corner it started at
    for (int i = 0; i <= n_; ++i) {
      const Vec3 next = i == n_ ? end : (i == moved ? p : Vec3(x.col(i)));
      const Vec3 d = next - prev;
      if (d.x() != 0.0F || d.y() != 0.0F || d.z() != 0.0F) {
        total = total + limits_.segment_excess(prev, next);
        total = total + limits_.turn_excess(heading, d);
        if (limits_.radius()) {
          const float length = segment_length(prev, next);
          if (have_heading && FlightLimits::is_corner(heading, d)) {
            const float t = limits_.corner_tangent(heading, d);
            total = total + limits_.run_excess(t_in, t, run);
            t_in = t;
            run = length;
          } else {
            run = run + length;
          }
        }
        heading = d;
        have_heading = true;
      }
      prev = next;
    }
    if (limits_.radius()) total = total + limits_.run_excess(t_in, 0.0F, run);
    return total;
  }

  // The length part of evaluate(), summed in the same order (so the same bits).
  float path_length(const Waypoints& x) const {
    float length = 0.0F;
    Vec3 prev = start_;
    const Vec3 end = goal_;
    for (int i = 0; i <= n_; ++i) {
      const Vec3 next = i == n_ ? end : Vec3(x.col(i));
      length = length + segment_length(prev, next);
      prev = next;
    }
    return length;
  }

  // Cost of the two segments a-b-c, counted per segment as evaluate() does;
  // a segment stops counting past `cap` blocked cells (the result then
  // compares worse than any cost with at most `cap`). No excess: a turn
  // depends on more than these points (see excess()).
  PathCost local_cost(const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t cap = kMaxBlockedPerSegment) const {
    const std::uint32_t stop = cap < kMaxBlockedPerSegment ? cap + 1U : kMaxBlockedPerSegment;
    const PathCost ab = segment_cost(*grid_, a, b, stop);
    const PathCost bc = segment_cost(*grid_, b, c, stop);
    return PathCost{ab.blocked_cells + bc.blocked_cells, 0.0F, ab.length + bc.length};
  }

  void clamp_to_grid(Vec3& p) const {
    for (int a = 0; a < 3; ++a) p(a) = p(a) < 0.0F ? 0.0F : (p(a) > upper_(a) ? upper_(a) : p(a));
  }
  static void snap(Vec3& p) {
    for (int a = 0; a < 3; ++a) p(a) = snap_to_lattice(p(a));
  }

 private:
  const Grid* grid_ = nullptr;
  StoredVec3 start_{};
  StoredVec3 goal_{};
  StoredVec3 upper_{};
  FlightLimits limits_{};
  int n_ = 0;
};

}  // namespace mpso
