// Command lines of mpso-plan and mpso-convert (CLI11, cli_support.hpp).
// Parsing is strict for the same reason the scenario reader is: a mistyped
// option must not silently plan something else. Both tools read their input
// through the same map options.
#pragma once

#include <cstdint>
#include <string>

namespace mpso_host {

// Which world to read and how (map_input.hpp loads it).
struct MapOptions {
  std::string path;  // JSON scenario ("-": standard input), Moving AI .3dmap or OctoMap .bt/.ot
  std::string scen;  // Moving AI .3dscen, with index
  long index = -1;
  // OctoMap: start/goal in the map's metres, the box, unknown space.
  bool has_start = false;
  double start[3] = {0.0, 0.0, 0.0};
  bool has_goal = false;
  double goal[3] = {0.0, 0.0, 0.0};
  bool has_bbox = false;
  double bbox_min[3] = {0.0, 0.0, 0.0};
  double bbox_max[3] = {0.0, 0.0, 0.0};
  bool unknown_given = false;
  bool unknown_free = false;
};

struct CliOptions {
  MapOptions map;
  std::uint32_t seed = 1;
  std::string preset = "tuned";
  bool json = false;
  std::string print;  // --help or --version: the text to print on stdout, then exit 0
  std::string svg;
  long particles = -1;  // -1: keep the preset's value
  long waypoints = -1;
  long max_iterations = -1;
  long clearance = 0;         // cells (--clearance K)
  double clearance_m = -1.0;  // metres (--clearance-m M), rounded up to cells; -1: not given
  // What the clearance keeps away from (--clearance-from): obstacles, the
  // ground (below z = 0) and the grid's other five faces.
  bool clear_obstacles = true;
  bool clear_ground = true;
  bool clear_faces = true;
  // Flight limits, degrees (0 = none): --max-climb, --max-descent, --max-turn.
  double max_climb = 0.0;
  double max_descent = 0.0;
  double max_turn = 0.0;
  // Fixed-wing turn radius: --min-turn-radius (cells) or --min-turn-radius-m
  // (metres, needs a frame); 0 = none, -1: the metres option not given.
  double min_turn_radius = 0.0;
  double min_turn_radius_m = -1.0;
  // Replanning (replan_events.hpp): --events FILE, empty: none.
  std::string events;
  // Missions out (mission.hpp): --qgc-plan, --wpl, --mission-altitude, --takeoff, --land.
  std::string qgc_plan;
  std::string wpl;
  bool mission_relative = false;
  bool takeoff = false;
  bool land = false;
};

struct ConvertOptions {
  MapOptions map;
  std::string output;        // .json or .bt
  double resolution = 0.0;   // metres per cell of a .bt; 0: the scenario's cell size
  std::string print;         // --help or --version: the text to print on stdout, then exit 0
};

// "" on success, else one line naming the offending argument. --help and
// --version leave their text in `out.print` (success: print it, exit 0).
std::string parse_cli(int argc, char** argv, CliOptions& out);
std::string parse_convert_cli(int argc, char** argv, ConvertOptions& out);

}  // namespace mpso_host
