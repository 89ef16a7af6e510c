// The result of one planning run and its JSON form, schema "mpso-result/1"
// (port/host/schema/result.schema.json checks it). One object on one line,
// newline-terminated, keys in this order (the order is part of the format;
// keys marked [frame] are there only for a scenario with a frame):
//
//   "schema"              "mpso-result/1"
//   "status"              mpso::status_name(): "ok", "no_path", "unreachable", "route_over_capacity", "not_flyable",
//                         "flyable_undecided"
//   "length"              path length in cells (float), null without a path
//   "waypoints"           [[x, y, z], ...] cells: the start, the path's points, the goal; [] without a path
//   "waypoints_m"         [frame] ENU metres per waypoint (frame.hpp); [] without a path
//   "waypoints_geodetic"  [frame with geodetic_origin] [lat deg, lon deg, alt m AMSL] per waypoint (geodesy.hpp)
//   "iterations"          swarm iterations run
//   "evaluations"         path evaluations run
//   "seed"                the random seed
//   "stop_reason"         mpso::stop_reason_name(): "converged", "iteration_limit", "evaluation_limit",
//                         "proven_unreachable", "none" (the search did not run: the separate proof said unreachable)
//   "preset"              the named preset (mpso::kNamedPresets): "paper", "tuned", "plain-pso"
//   "particles"           swarm size in effect (the preset's or --particles)
//   "waypoint_count"      the search's waypoint count n in effect (the preset's or --waypoints, raised for a
//                         guide route's turns); a path has n + 2 points (start and goal included)
//   "grid"                [x, y, z] the scenario's extent, cells
//   "limits"              {"max_climb_deg": d|null, "max_descent_deg": d|null, "max_turn_deg": d|null,
//                         "min_turn_radius": cells|null}: the flight limits in effect (flight_limits.hpp),
//                         null = none
//   "tightest_turn_radius" cells: the largest fillet radius that fits at the path's tightest corner (each
//                         corner's R with R tan(theta / 2) = half of its shorter straight run), null
//                         without a path or a corner
//   "replans"             [--events only] one object per event, in order: {"at": F, "from": [x, y, z] the
//                         vehicle's cell, "status", "stop_reason", "kind": "kept"|"repaired"|"widened"|"none"
//                         (Planner::Replan; "none": refused), "length" (null without a path), "waypoints"
//                         (from the vehicle's cell centre to the goal; [] without a path), "evaluations",
//                         "time_ms"}; the events after a replan without a path are not run
//   "timings"             {"plan_ms": t, "reach_ms": t}: planner start + search, the separate reachability
//                         proof (0 when the preset's guide wave is the proof), milliseconds to 1 us. The only
//                         key that differs between two runs with the same input; always last.
//
// Example (paper-env2, tuned preset, seed 1):
//   {"schema": "mpso-result/1", "status": "ok", "length": 38.224552,
//    "waypoints": [[2, 2, 2], [5.25390625, 4.18359375, 4.328125], ..., [23, 23, 23]],
//    "iterations": 25, "evaluations": 210, "seed": 1, "stop_reason": "converged", "preset": "tuned",
//    "particles": 10, "waypoint_count": 8, "grid": [25, 25, 25],
//    "limits": {"max_climb_deg": null, "max_descent_deg": null, "max_turn_deg": null, "min_turn_radius": null},
//    "tightest_turn_radius": 1.46,
//    "timings": {"plan_ms": 0.719, "reach_ms": 0.0}}
//
// Numbers. Waypoint coordinates lie on the planner's 1/256-cell lattice; each
// is printed as its exact value, which is also the shortest decimal that reads
// back to the same float (and double): 11.81640625, never 11.8164062; whole
// numbers without a fraction (2). The length, a computed float, is the shortest
// decimal that reads back to the same float (at most 9 significant digits).
// waypoints_m, waypoints_geodetic and timings are doubles in the shortest text
// that reads back to the same double, in nlohmann-json's notation (4.0 keeps
// its ".0"). Limits are floats, as the planner holds them, printed like the length.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mpso_host {

// The "schema" value: bumped when a key changes meaning or disappears.
inline constexpr const char* kResultSchema = "mpso-result/1";

// One replan of mpso-plan --events (replan_events.hpp).
struct ReplanRecord {
  double at = 0.0;                              // the event's fraction of the path
  int from[3] = {0, 0, 0};                      // the vehicle's cell
  std::string status;                           // mpso::status_name()
  std::string stop_reason = "none";             // mpso::stop_reason_name()
  std::string kind = "none";                    // kept, repaired, widened; none when refused
  float length = 0.0F;                          // only meaningful when status is "ok"
  std::vector<std::array<float, 3>> waypoints;  // the vehicle's cell centre .. the goal; empty unless "ok"
  std::vector<std::array<float, 3>> flown;      // not in the JSON: the path flown since the last plan (the SVG)
  std::uint32_t evaluations = 0;
  double time_ms = 0.0;
};

// gbest after an iteration (iteration 0 = after the swarm's initialisation).
struct ConvergenceSample {
  std::uint32_t iteration;
  std::uint32_t blocked_cells;  // 0 once gbest is collision-free
  float length;
};

struct PlanResult {
  std::string status;  // mpso::status_name(): "ok", "no_path", "unreachable", ...
  float length = 0.0F;  // gbest length; only meaningful when status is "ok"
  std::vector<std::array<float, 3>> waypoints;  // start, intermediate points, goal; empty unless "ok"
  std::uint32_t iterations = 0;
  std::uint32_t evaluations = 0;
  std::uint32_t seed = 0;
  std::vector<ConvergenceSample> convergence;  // not part of the JSON; drawn in the SVG
  // Filled by apply_frame() (geodesy.hpp). The flags say the scenario has a
  // frame, so the keys are printed even when there is no path.
  bool has_waypoints_m = false;
  bool has_waypoints_geodetic = false;
  std::vector<std::array<double, 3>> waypoints_m;         // ENU metres, one per waypoint
  std::vector<std::array<double, 3>> waypoints_geodetic;  // lat deg, lon deg, alt m AMSL
  // What the run was (echoed in the JSON).
  std::string stop_reason = "none";  // mpso::stop_reason_name()
  std::string preset;                // mpso::kNamedPresets name
  int particles = 0;                 // in effect
  int waypoint_count = 0;            // the search's n in effect
  int grid[3] = {0, 0, 0};           // scenario extent, cells
  float limits_deg[3] = {0.0F, 0.0F, 0.0F};  // climb, descent, turn in effect; 0 = none
  float min_turn_radius = 0.0F;              // cells in effect; 0 = none
  double tightest_radius = -1.0;             // cells (flight_profile.hpp); < 0: no path or no corner
  double plan_ms = 0.0;
  double reach_ms = 0.0;
  bool has_replans = false;             // --events given: the key is printed
  std::vector<ReplanRecord> replans;
};

// The shortest decimal that reads back (strtof) to the same float, in plain
// notation, whole numbers without a fraction: 2, 37.25, 38.224552.
std::string format_float(float v);

// A lattice value's exact decimal (the shortest text that reads back to the
// same double, which for a multiple of 1/256 is its exact value): 2, 11.81640625.
std::string format_lattice(float v);

// Shortest text that reads back to the same double: 4.0, 47.39777797535712.
std::string format_double(double v);

// One JSON object, one line, newline-terminated; key order as documented above.
// A result without a path has "length": null and "waypoints": [].
std::string result_to_json(const PlanResult& r);

}  // namespace mpso_host
