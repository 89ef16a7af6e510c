// The geometry of a replan (Planner::replan_start): where the vehicle is on
// the last path, the part of it still ahead, and where a new obstacle cuts
// that part. Free functions over a path's points (start, waypoints, goal),
// so the planner's phases stay in planner.hpp.
//
// Work: each is one pass over the path's points; blocked_segment() and
// rejoin() walk segments (segment_walk.hpp), so their cost is the path's
// length in cells, whatever the grid's size.
#pragma once

#include <cmath>

#include "mpso/cell.hpp"
#include "mpso/flight_limits.hpp"
#include "mpso/lattice.hpp"
#include "mpso/path_cost.hpp"
#include "mpso/segment.hpp"
#include "mpso/vec3.hpp"

namespace mpso {
// The point of the segment a-b nearest to p (written out in one order: the
// same bits on every target).
inline Vec3 nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const float dd = FlightLimits::dot3(d, d);
  float t = dd > 0.0F ? FlightLimits::dot3(p - a, d) / dd : 0.0F;
  t = t < 0.0F ? 0.0F : (t > 1.0F ? 1.0F : t);
  return a + t * d;
}

// The segment of the polyline points(0..count) nearest to p (the first of
// equals; points(i) gives its points); its squared distance into `d2`.
template <class Points>
int nearest_segment_of(const Points& points, int count, const Vec3& p, float& d2) {
  int best = 0;
  d2 = -1.0F;
  for (int i = 0; i + 1 < count; ++i) {
    const Vec3 e = p - nearest_on_segment(p, points(i), points(i + 1));
    const float e2 = FlightLimits::dot3(e, e);
    if (d2 < 0.0F || e2 < d2) {
      d2 = e2;
      best = i;
    }
  }
  return best;
}

// The segment of points[0..count) nearest to p (the first of equals).
inline int nearest_segment(const Vec3* points, int count, const Vec3& p) {
  float d2 = 0.0F;
  return nearest_segment_of([points](int i) { return points[i]; }, count, p, d2);
}

// How far the polyline a(0..na) strays from the polyline b(0..nb) and back:
// the largest distance, squared, from a point of either to the other. a(i)
// and b(i) give the points (so that no copy of a path is on the stack).
template <class PointsA, class PointsB>
float corridor_gap2(const PointsA& a, int na, const PointsB& b, int nb) {
  const auto gap_from = [](const auto& p, int np, const auto& q, int nq) {
    float worst = 0.0F;
    for (int i = 0; i < np; ++i) {
      float d2 = 0.0F;
      nearest_segment_of(q, nq, p(i), d2);
      if (d2 > worst) worst = d2;
    }
    return worst;
  };
  const float there = gap_from(a, na, b, nb);
  const float back = gap_from(b, nb, a, na);
  return there > back ? there : back;
}

// The point at `fraction` (0..1, clamped) of the path's length (where the
// vehicle is when it has flown that much of points[0..count)) into `at`;
// returns the segment holding it (its first point's index).
inline int segment_along(const Vec3* points, int count, float fraction, Vec3& at) {
  at = count >= 1 ? points[count - 1] : Vec3::Zero();
  if (count < 2) return 0;
  float total = 0.0F;
  for (int i = 0; i + 1 < count; ++i) total += segment_length(points[i], points[i + 1]);
  const float f = fraction < 0.0F ? 0.0F : (fraction > 1.0F ? 1.0F : fraction);
  float left = f * total;
  for (int i = 0; i + 1 < count; ++i) {
    const float len = segment_length(points[i], points[i + 1]);
    if (left <= len && len > 0.0F) {
      at = points[i] + (left / len) * (points[i + 1] - points[i]);
      return i;
    }
    left -= len;
  }
  return count - 2;
}
inline Vec3 point_along(const Vec3* points, int count, float fraction) {
  Vec3 at;
  segment_along(points, count, fraction, at);
  return at;
}

// A planner's best path as points (at most `max`): the input of point_along().
template <class Planner>
int best_points(const Planner& planner, Vec3* out, int max) {
  const int n = planner.best_point_count() < max ? planner.best_point_count() : max;
  for (int i = 0; i < n; ++i) out[i] = planner.best_point(i);
  return n;
}

// Where a detour's wave starts: drawn back from the rejoining point b to the
// obstacle, so that the wave only has to reach from just past the obstacle
// to the point before the cut. Along b->a in steps of half a cell: the
// centre of the cell of the last sample before the first blocked one, when
// that centre -> b is free (else b itself). (The point before the cut is
// not drawn in: on unseen cities that lost the room a good detour needs.)
template <class Grid>
Vec3 first_free_after(const Grid& grid, const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  const int steps = 2 * static_cast<int>(segment_length(b, a)) + 2;
  Cell last = cell_at(b);
  for (int k = 1; k <= steps; ++k) {
    const Cell c = cell_at(b + (static_cast<float>(k) / static_cast<float>(steps)) * d);
    if (grid.blocked(c)) break;
    last = c;
  }
  const Vec3 centre = cell_centre(last);
  return segment_free(grid, centre, b) ? centre : b;
}

// The first segment of points[0..count) that touches an occupied cell, or
// -1 when the whole path is free.
template <class Grid>
int blocked_segment(const Grid& grid, const Vec3* points, int count) {
  for (int i = 0; i + 1 < count; ++i)
    if (!segment_free(grid, points[i], points[i + 1])) return i;
  return -1;
}

// Where a detour around a cut at segment `cut` rejoins the path: the first
// point after the cut whose cell is free and from which every segment to
// the goal is free. The goal (count - 1) when nothing nearer qualifies.
template <class Grid>
int rejoin(const Grid& grid, const Vec3* points, int count, int cut) {
  int from_here = count - 1;  // every segment from from_here on is free
  for (int i = count - 2; i > cut; --i) {
    if (!segment_free(grid, points[i], points[i + 1])) break;
    if (!grid.blocked(cell_at(points[i]))) from_here = i;
  }
  return from_here;
}

}  // namespace mpso
