// Every way a core call can end. The core never throws and never aborts: a
// caller gets one of these values and a one-line message for it.
#pragma once

#include <cstdint>

namespace mpso {

enum class Status : std::uint8_t {
  kOk = 0,            // a collision-free path is available
  kRunning,           // step(): the search goes on, call again
  kInvalidExtent,     // grid extent is zero or larger than the compiled capacity
  kStartOutsideGrid,  // start cell is not inside the grid extent
  kGoalOutsideGrid,   // goal cell is not inside the grid extent
  kStartBlocked,      // start cell is occupied
  kGoalBlocked,       // goal cell is occupied
  kStartEqualsGoal,   // nothing to plan
  kInvalidParameter,  // a parameter is non-finite, out of range or over a capacity
  kNotStarted,        // step() or a result was asked for before a successful start()
  kUnreachable,       // proven: no free, face-connected route joins start and goal
  kNoPathFound,       // the search ended without a collision-free path
  kRouteOverCapacity, // no collision-free path, and the guide route has more turns than MaxWaypoints
  kNotFlyable,        // collision-free paths found, none within the climb, descent and turn limits
  kGridChanged,       // the grid was written after start(): the search ended, its path is void
  kFlyableUndecided,  // no path within the flight limits found, and none proven not to exist
  kNoEarlierSearch,   // replan_start() before any search that left a path to replan from
};

// Number of enumerators; keep in step with the enum (a test walks them all).
// New values go at the end, so that a status keeps its number (the C API's too).
constexpr std::uint8_t kStatusCount = 17;

constexpr const char* status_message(Status s) {
  switch (s) {
    case Status::kOk: return "ok: collision-free path found (within the flight limits, when set)";
    case Status::kRunning: return "running: search not finished";
    case Status::kInvalidExtent: return "invalid grid extent: zero or larger than the compiled capacity";
    case Status::kStartOutsideGrid: return "start cell is outside the grid";
    case Status::kGoalOutsideGrid: return "goal cell is outside the grid";
    case Status::kStartBlocked: return "start cell is inside an obstacle";
    case Status::kGoalBlocked: return "goal cell is inside an obstacle";
    case Status::kStartEqualsGoal: return "start and goal are the same cell";
    case Status::kInvalidParameter: return "invalid parameter: non-finite, out of range or over capacity";
    case Status::kNotStarted: return "planner not started";
    case Status::kUnreachable: return "goal unreachable: no free route joins start and goal";
    case Status::kNoPathFound: return "no collision-free path found";
    case Status::kRouteOverCapacity:
      return "no collision-free path within the waypoint capacity: the guide route has more turning points than "
             "the planner's compiled MaxWaypoints";
    case Status::kNotFlyable:
      return "not flyable: proven, no path along the flight-limit lattice joins start and goal within the climb, "
             "descent and turn limits";
    case Status::kGridChanged:
      return "grid changed during the search: the search ended and its path is void; start again";
    case Status::kFlyableUndecided:
      return "no path within the flight limits found, none proven impossible (no or too small lattice store, limits "
             "finer than the lattice's gentlest climb or finest turn, or a turn radius, which the lattice does not "
             "model)";
    case Status::kNoEarlierSearch:
      return "no earlier search to replan from: plan once first (a refused start or replan leaves none)";
  }
  return "unknown status";
}

// Short machine-readable names, used in the front end's JSON output.
constexpr const char* status_name(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kRunning: return "running";
    case Status::kInvalidExtent: return "invalid_extent";
    case Status::kStartOutsideGrid: return "start_outside_grid";
    case Status::kGoalOutsideGrid: return "goal_outside_grid";
    case Status::kStartBlocked: return "start_blocked";
    case Status::kGoalBlocked: return "goal_blocked";
    case Status::kStartEqualsGoal: return "start_equals_goal";
    case Status::kInvalidParameter: return "invalid_parameter";
    case Status::kNotStarted: return "not_started";
    case Status::kUnreachable: return "unreachable";
    case Status::kNoPathFound: return "no_path";
    case Status::kRouteOverCapacity: return "route_over_capacity";
    case Status::kNotFlyable: return "not_flyable";
    case Status::kGridChanged: return "grid_changed";
    case Status::kFlyableUndecided: return "flyable_undecided";
    case Status::kNoEarlierSearch: return "no_earlier_search";
  }
  return "unknown";
}

// The same for a raw number (a status read from a log, a message, another
// language): any int, the ones that are not a status give the fallback.
// Checked before the conversion: a Status holds 0..255, an int far more.
constexpr const char* status_message(int s) {
  return s >= 0 && s < kStatusCount ? status_message(static_cast<Status>(s)) : "unknown status";
}
constexpr const char* status_name(int s) {
  return s >= 0 && s < kStatusCount ? status_name(static_cast<Status>(s)) : "unknown";
}

}  // namespace mpso
