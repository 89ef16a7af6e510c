// Flyability (issue 10): the vehicle's climb, descent and turn limits, as
// constraints on a path of straight segments.
//
//  climb of a segment a->b   = atan2(dz, h), dz = b.z - a.z, h = |(dx, dy)|
//  a segment climbs when dz > 0 (limit max_climb), descends when dz < 0
//  (limit max_descent, on atan2(-dz, h)); a vertical segment is 90 degrees.
//  turn at a waypoint        = the angle between the directions of the
//  segments before and after it; zero-length segments have no direction and
//  are skipped (a repeated waypoint cannot hide a turn). No turn is counted
//  at the start or the goal (the planner knows no heading there).
//
// The tests are done without trigonometry on the path: angles become
// comparisons of squares (dz^2 <= tan^2(limit) h^2, (u.v)^2 against
// cos^2(limit) |u|^2 |v|^2) in float, in a fixed order, so every target gets
// the same bits. The limits' tan^2 and cos^2 come from short series in this
// file (no libm: its sin/cos differ between targets) and are tightened by a
// relative 2^-16 so that float rounding can only refuse a path, never pass
// one that breaks a limit: for limits of 10 degrees and more the margin
// costs under 0.003 degrees.
//
// A broken limit also has a size, the excess, so that the search can rank
// two unflyable paths: per segment (dz - tan(limit) h) / length (at most 1),
// per turn cos(limit) - cos(turn) (at most 2), summed in path order.
//
//  minimum turn radius R (fixed wings): a corner is a waypoint where the
//  direction changes (exactly collinear waypoints, such as the midpoints the
//  planner splits segments at, are none); a run is the straight stretch
//  between two corners (or the start or goal). At a corner of angle theta
//  the fillet of radius R starts R tan(theta / 2) before it and ends as far
//  after it; both fillets of a run must fit in its halves, so each
//  R tan(theta / 2) <= run / 2 (with the same 2^-16 margin), and a reversal
//  (theta = 180) never fits. tan(theta / 2) = |u x v| / (|u| |v| + u.v),
//  with IEEE square roots (the same bits everywhere). Its excess per run:
//  (t - run / 2) / (t + run / 2) for the larger tangent t (at most 1).
#pragma once

#include <cmath>

#include "mpso/vec3.hpp"

namespace mpso {

namespace flight_detail {

constexpr float kPi = 3.14159265358979F;
constexpr float kTighten = 1.0F / 65536.0F;  // some 60 times float's rounding in these tests

// sin and cos for 0 <= x <= pi/2 by Taylor series to x^17 (error below
// float's resolution there), evaluated in one fixed order.
constexpr void sin_cos(float x, float& s, float& c) {
  float term_s = x;     // x^(2k+1) / (2k+1)!
  float term_c = 1.0F;  // x^(2k) / (2k)!
  s = 0.0F;
  c = 0.0F;
  const float x2 = x * x;
  for (int k = 0; k < 9; ++k) {
    const float sign = (k % 2 == 0) ? 1.0F : -1.0F;
    s = s + sign * term_s;
    c = c + sign * term_c;
    const float a = static_cast<float>(2 * k + 2);
    const float b = static_cast<float>(2 * k + 3);
    term_c = term_c * x2 / (static_cast<float>(2 * k + 1) * a);
    term_s = term_s * x2 / (a * b);
  }
}

}  // namespace flight_detail

class FlightLimits {
 public:
  // Degrees; 0 (or >= 90 for climb and descent, >= 180 for turns) is no limit.
  // Values must be finite and non-negative (Planner::start checks).
  constexpr FlightLimits() = default;
  constexpr FlightLimits(float max_climb_deg, float max_descent_deg, float max_turn_deg,
                         float min_turn_radius = 0.0F) {
    if (min_turn_radius > 0.0F) {
      radius_on_ = true;
      radius_ = min_turn_radius;
    }
    set_slope(max_climb_deg, climb_on_, tan_climb_, tan2_climb_);
    set_slope(max_descent_deg, descent_on_, tan_descent_, tan2_descent_);
    if (max_turn_deg > 0.0F && max_turn_deg < 180.0F) {
      turn_on_ = true;
      // cos of the limit; past 90 degrees through cos(x) = -cos(pi - x).
      const bool obtuse = max_turn_deg > 90.0F;
      const float deg = obtuse ? 180.0F - max_turn_deg : max_turn_deg;
      float s = 0.0F, c = 0.0F;
      flight_detail::sin_cos(deg * (flight_detail::kPi / 180.0F), s, c);
      cos_turn_ = obtuse ? -c : c;
      // Stricter either way: a larger cos^2 when the turn must stay under 90
      // degrees, a smaller one when it may go past.
      const float c2 = c * c;
      cos2_turn_ = obtuse ? c2 * (1.0F - flight_detail::kTighten) : c2 * (1.0F + flight_detail::kTighten);
    }
  }

  constexpr bool any() const { return climb_on_ || descent_on_ || turn_on_ || radius_on_; }
  constexpr bool turns() const { return turn_on_; }
  constexpr bool radius() const { return radius_on_; }

  // R tan(theta / 2) of the corner between directions u and v (both not
  // zero, and is_corner(u, v)), kNoFillet for a reversal. Only with a
  // radius set.
  float corner_tangent(const Vec3& u, const Vec3& v) const {
    const Vec3 c = cross3(u, v);
    const float nu = std::sqrt(dot3(u, u));
    const float nv = std::sqrt(dot3(v, v));
    const float den = nu * nv + dot3(u, v);
    if (!(den > 0.0F)) return kNoFillet;
    return radius_ * std::sqrt(dot3(c, c)) / den;
  }
  // A corner at all: the direction changes.
  static bool is_corner(const Vec3& u, const Vec3& v) {
    const Vec3 c = cross3(u, v);
    return !(c.x() == 0.0F && c.y() == 0.0F && c.z() == 0.0F && dot3(u, v) > 0.0F);
  }
  // Excess of a run of length `run` whose corners need tangents t_in and
  // t_out (0 at the start or goal); 0 when both fit in its halves.
  float run_excess(float t_in, float t_out, float run) const {
    if (!radius_on_) return 0.0F;
    const float t = (t_in > t_out ? t_in : t_out) * (1.0F + flight_detail::kTighten);
    const float half = 0.5F * run;
    if (t <= half) return 0.0F;
    if (t >= kNoFillet) return 1.0F;
    const float e = (t - half) / (t + half);
    return e > kMinExcess ? e : kMinExcess;
  }
  static constexpr float kNoFillet = 1.0e30F;

  // Written out in one order (no Eigen reduction: see vec3.hpp).
  static float dot3(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }
  static Vec3 cross3(const Vec3& a, const Vec3& b) {
    return Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
  }

  // Excess of segment a->b over the climb or descent limit; 0 when within.
  float segment_excess(const Vec3& a, const Vec3& b) const {
    const float dx = b.x() - a.x();
    const float dy = b.y() - a.y();
    const float dz = b.z() - a.z();
    const bool up = dz > 0.0F;
    if (!(up ? climb_on_ : descent_on_) || dz == 0.0F) return 0.0F;
    const float rise = up ? dz : -dz;
    const float h2 = dx * dx + dy * dy;
    if (rise * rise <= (up ? tan2_climb_ : tan2_descent_) * h2) return 0.0F;
    const float h = std::sqrt(h2);
    const float length = std::sqrt(h2 + rise * rise);
    const float e = (rise - (up ? tan_climb_ : tan_descent_) * h) / length;
    return e > kMinExcess ? e : kMinExcess;  // broken, however little
  }

  // Excess of the turn between directions u and v over the turn limit; 0
  // when within or when either is the zero vector.
  float turn_excess(const Vec3& u, const Vec3& v) const {
    if (!turn_on_) return 0.0F;
    const float uu = u.x() * u.x() + u.y() * u.y() + u.z() * u.z();
    const float vv = v.x() * v.x() + v.y() * v.y() + v.z() * v.z();
    if (uu == 0.0F || vv == 0.0F) return 0.0F;
    const float dot = u.x() * v.x() + u.y() * v.y() + u.z() * v.z();
    const float d2 = dot * dot;
    const float bound = cos2_turn_ * (uu * vv);
    const bool within = cos_turn_ >= 0.0F ? (dot > 0.0F && d2 >= bound) : (dot >= 0.0F || d2 <= bound);
    if (within) return 0.0F;
    const float e = cos_turn_ - dot / std::sqrt(uu * vv);
    return e > kMinExcess ? e : kMinExcess;
  }

 private:
  static constexpr float kMinExcess = 1.0F / 1048576.0F;

  static constexpr void set_slope(float deg, bool& on, float& t, float& t2) {
    if (!(deg > 0.0F && deg < 90.0F)) return;
    on = true;
    float s = 0.0F, c = 0.0F;
    flight_detail::sin_cos(deg * (flight_detail::kPi / 180.0F), s, c);
    t = s / c;
    t2 = t * t * (1.0F - flight_detail::kTighten);
  }

  bool climb_on_ = false;
  bool descent_on_ = false;
  bool turn_on_ = false;
  float tan_climb_ = 0.0F;
  float tan2_climb_ = 0.0F;
  float tan_descent_ = 0.0F;
  float tan2_descent_ = 0.0F;
  float cos_turn_ = 0.0F;  // zero bits while off: a static planner stays in .bss
  float cos2_turn_ = 0.0F;
  bool radius_on_ = false;
  float radius_ = 0.0F;
};

}  // namespace mpso
