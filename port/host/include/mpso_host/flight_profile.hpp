// A result's path as a flight: horizontal distance flown, altitude, and the
// angles the flight limits constrain, measured as mpso/flight_limits.hpp
// defines them (climb = atan2(dz, horizontal length) per segment, turn =
// angle between consecutive segment directions, zero-length segments
// skipped). The verdicts come from mpso::FlightLimits itself, so what the
// SVG and mpso-plan's summary flag is exactly what the planner refuses.
#pragma once

#include <cstddef>
#include <vector>

#include "mpso_host/result.hpp"

namespace mpso_host {

struct FlightProfile {
  struct Turn {
    std::size_t at;  // waypoint index
    double deg;
    bool over;  // beyond the turn limit
  };
  std::vector<double> dist;   // cumulated horizontal length at each waypoint, cells
  std::vector<double> z;      // at each waypoint, cells
  std::vector<double> climb;  // per segment, degrees (negative: descent)
  std::vector<bool> seg_over;  // per segment: beyond the climb or descent limit
  std::vector<Turn> turns;    // between consecutive segments of non-zero length
  // The largest fillet radius that fits at the tightest corner (the
  // smallest over corners of min(run before, run after) / 2 / tan(theta / 2),
  // runs between corners as FlightLimits counts them), cells; < 0 without a corner.
  double tightest_radius = -1.0;

  double steepest_climb() const;    // degrees, 0 without climbs
  double steepest_descent() const;  // degrees, positive, 0 without descents
  double sharpest_turn() const;     // degrees, 0 without turns
};

// Limits in degrees as Params takes them (0, or 90/180 and more, is none).
FlightProfile flight_profile(const PlanResult& r, float max_climb_deg, float max_descent_deg, float max_turn_deg);

// A limit as FlightLimits reads it: 0 or from `off_from` degrees on is none (0).
double flight_limit_deg(float v, double off_from);

}  // namespace mpso_host
