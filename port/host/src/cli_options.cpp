#include "cli_options.hpp"

#include <string>
#include <vector>

#include "cli_support.hpp"
#include "mpso_host/capacities.hpp"
#include "mpso/params.hpp"

namespace mpso_host {
namespace {

using cli::FileName;
using cli::Integer;
using cli::OneOf;
using cli::Real;
using cli::Reals;
using cli::WordList;

const char* const kMapGroup = "Map input (Moving AI, OctoMap)";

// The texts of the map options whose values are read after parsing.
struct MapTexts {
  std::string start, goal, bbox, unknown = "occupied";
  CLI::Option* start_opt = nullptr;
  CLI::Option* goal_opt = nullptr;
  CLI::Option* bbox_opt = nullptr;
  CLI::Option* unknown_opt = nullptr;
};

// The options both tools take to read a world.
void add_map_options(CLI::App& app, MapOptions& m, MapTexts& t) {
  app.add_option("--scen", m.scen, "Moving AI scenario list (.3dscen) for a .3dmap; needs --index")
      ->type_name("FILE")
      ->check(FileName())
      ->group(kMapGroup);
  app.add_option("--index", m.index, "row of the --scen file, 0 = the first row")
      ->type_name("K")
      ->transform(Integer(0, 100000000))
      ->group(kMapGroup);
  const char* xyz = "X,Y,Z (three numbers, metres)";
  t.start_opt = app.add_option("--start", t.start, "OctoMap: the start, metres in the map's frame")
                    ->type_name("X,Y,Z")
                    ->check(Reals(3, xyz))
                    ->group(kMapGroup);
  t.goal_opt = app.add_option("--goal", t.goal, "OctoMap: the goal, metres in the map's frame")
                   ->type_name("X,Y,Z")
                   ->check(Reals(3, xyz))
                   ->group(kMapGroup);
  t.bbox_opt = app.add_option("--bbox", t.bbox,
                              "OctoMap: the cells are the voxels whose centres lie in this box (metres); "
                              "default: the bounding box of the known voxels")
                   ->type_name("MINX,MINY,MINZ,MAXX,MAXY,MAXZ")
                   ->check(Reals(6, "MINX,MINY,MINZ,MAXX,MAXY,MAXZ (six numbers, metres)"))
                   ->group(kMapGroup);
  t.unknown_opt = app.add_option("--unknown", t.unknown, "OctoMap: what unknown space is")
                      ->type_name("occupied|free")
                      ->check(OneOf({"occupied", "free"}, "value"))
                      ->capture_default_str()
                      ->group(kMapGroup);
}

std::string finish_map_options(MapOptions& m, const MapTexts& t) {
  // The texts were validated while parsing; this reads them.
  if (t.start_opt->count() > 0) m.has_start = cli::parse_reals(t.start, 3, m.start);
  if (t.goal_opt->count() > 0) m.has_goal = cli::parse_reals(t.goal, 3, m.goal);
  if (t.bbox_opt->count() > 0) {
    double v[6] = {0, 0, 0, 0, 0, 0};
    (void)cli::parse_reals(t.bbox, 6, v);
    for (int k = 0; k < 3; ++k) {
      if (v[k] > v[k + 3]) {
        return "--bbox: the box is empty (its minimum is above its maximum on the " + std::string(1, "xyz"[k]) +
               " axis)";
      }
      m.bbox_min[k] = v[k];
      m.bbox_max[k] = v[k + 3];
    }
    m.has_bbox = true;
  }
  m.unknown_given = t.unknown_opt->count() > 0;
  m.unknown_free = t.unknown == "free";
  return {};
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const mpso::NamedPreset& p : mpso::kNamedPresets) names.emplace_back(p.name);
  return names;
}

const char* const kPlanFooter =
    "SCENARIO is a JSON scenario ('-' reads it from standard input), a Moving AI .3dmap (which needs\n"
    "--scen and --index) or an OctoMap .bt/.ot octree (which needs --start and --goal, metres in the\n"
    "map's frame; its cells are the voxels of the bounding box of the known space, or of the voxel\n"
    "centres inside --bbox, metres; unknown space is occupied unless --unknown free).\n"
    "The tuned preset traces its guide routes on every world; a route with more turning points than\n"
    "--waypoints raises the waypoint count, up to this build's waypoint capacity.\n"
    "--clearance K (cells) or --clearance-m M (metres, rounded up to cells; needs a frame) keeps the path\n"
    "that far from what --clearance-from names (default: obstacles, the ground and the grid's faces).\n"
    "--max-climb/--max-descent (0..90) and --max-turn (0..180) are limits in degrees, 0 = none: climb =\n"
    "atan2(dz, horizontal length) of a segment, turn = angle between consecutive segment directions.\n"
    "--min-turn-radius R (cells) or --min-turn-radius-m M (metres; needs a frame): at every corner of angle t,\n"
    "R tan(t/2) fits within half of each straight run beside it (a fixed wing's fillet of radius R fits).\n"
    "--events FILE: [{\"at\": F, \"add_boxes\": [[x0,y0,z0,x1,y1,z1], ...], \"remove_boxes\": [...]}, ...]; at each\n"
    "event the vehicle is at fraction F of the current path, the boxes change the grid, and the planner\n"
    "replans from the vehicle's cell (JSON \"replans\"; the SVG draws the flown part and each new path).\n"
    "--qgc-plan and --wpl write the path as a QGroundControl mission (needs a frame with a\n"
    "geodetic_origin); altitudes AMSL (frame 0) or, with --mission-altitude relative, above the start.\n"
    "--json prints one object (\"schema\": \"mpso-result/1\"; port/host/schema/result.schema.json).\n"
    "A value that begins with '-' is taken only where it is a number (\"--svg --json\" is an error).\n"
    "Exit status: 0 path found, 1 an output could not be written (a file: none of them is; or standard\n"
    "output), 2 bad input or not enough memory for it (nothing written), 3 no path (no_path, unreachable,\n"
    "route_over_capacity, not_flyable or flyable_undecided).\n";

const char* const kConvertFooter =
    "INPUT is anything mpso-plan reads, with the same options ('-': a JSON scenario on standard input).\n"
    "OUTPUT is written whole or not at all:\n"
    "  NAME.json  the scenario (it needs a start and a goal: --scen/--index for Moving AI,\n"
    "             --start/--goal for OctoMap)\n"
    "  NAME.bt    an OctoMap binary octree, every cell known, cell (x,y,z) the voxel centred at\n"
    "             ((x+0.5) R, (y+0.5) R, (z+0.5) R); R is --resolution (metres), by default the\n"
    "             scenario's cell size.\n"
    "Exit status: 0 written, 1 the output could not be written (nothing written), 2 bad input or not\n"
    "enough memory for it (nothing written).\n";

// The map options added (the last options of both tools), the command line
// parsed and the map options read: "" or what is wrong. `stop`: the parse
// ended in help or version (its text in `print`) or in an error.
std::string parse_with_map_options(CLI::App& app, int argc, char** argv, const char* positional, std::string& print,
                                   MapOptions& map, bool& stop) {
  MapTexts texts;
  add_map_options(app, map, texts);
  const cli::Parsed p = cli::parse(app, argc, argv, positional);
  stop = p.stop || p.exit_code != 0;
  if (p.stop && p.exit_code == 0) print = p.text;
  if (stop) return p.exit_code == 0 ? std::string() : p.text;
  return finish_map_options(map, texts);
}

}  // namespace

std::string parse_cli(int argc, char** argv, CliOptions& out) {
  CLI::App app{"mpso-plan: plans a collision-free, short 3D flight path through a grid world (MPSO)", "mpso-plan"};
  app.set_version_flag("--version", cli::version_line("mpso-plan"), "Print the version and exit");
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.footer(mpso_host::capacity_help_line() + kPlanFooter);
  app.add_option("SCENARIO", out.map.path, "the world to plan in (see below)")->type_name("FILE|-")->required();

  const char* planner = "Planner";
  app.add_option("--seed", out.seed, "random seed")
      ->type_name("S")
      ->transform(Integer(0, 4294967295LL))
      ->capture_default_str()
      ->group(planner);
  app.add_option("--preset", out.preset, "parameter set: " + cli::join(preset_names()))
      ->type_name("NAME")
      ->check(OneOf(preset_names(), "preset"))
      ->capture_default_str()
      ->group(planner);
  // A count 1..65535 of the planner's, -1 when not given (the preset's).
  const auto count = [&app, planner](const char* name, long& field, const char* help) {
    app.add_option(name, field, help)->type_name("N")->transform(Integer(1, 65535))->group(planner);
  };
  count("--particles", out.particles, "swarm size (default: the preset's; at most the build's capacity)");
  count("--waypoints", out.waypoints, "intermediate waypoints (default: the preset's; a guide route may raise it)");
  count("--max-iterations", out.max_iterations, "iteration limit (default: the preset's)");

  const char* constraints = "Clearance and flight limits";
  app.add_option("--clearance", out.clearance, "clearance in cells (Chebyshev), 0 = none")
      ->type_name("K")
      ->transform(Integer(0, 64))
      ->capture_default_str()
      ->group(constraints);
  CLI::Option* clearance_m =
      app.add_option("--clearance-m", out.clearance_m, "clearance in metres, rounded up to cells (needs a frame)")
          ->type_name("M")
          ->transform(Real(0.0, 1e6, "metres"))
          ->group(constraints);
  std::string clearance_from = "obstacles,ground,faces";
  app.add_option("--clearance-from", clearance_from, "what the clearance keeps away from")
      ->type_name("LIST")
      ->check(WordList({"obstacles", "ground", "faces"}))
      ->capture_default_str()
      ->group(constraints);
  // A flight limit in degrees, 0..most.
  const auto limit = [&app, constraints](const char* name, double& field, const char* help, double most) {
    app.add_option(name, field, help)
        ->type_name("DEG")
        ->transform(Real(0.0, most, "degrees"))
        ->capture_default_str()
        ->group(constraints);
  };
  limit("--max-climb", out.max_climb, "steepest climb, degrees 0..90, 0 = none", 90.0);
  limit("--max-descent", out.max_descent, "steepest descent, degrees 0..90, 0 = none", 90.0);
  limit("--max-turn", out.max_turn, "sharpest turn, degrees 0..180, 0 = none", 180.0);
  CLI::Option* radius = app.add_option("--min-turn-radius", out.min_turn_radius,
                                       "fixed-wing turn radius, cells 0..16384, 0 = none")
                            ->type_name("R")
                            ->transform(Real(0.0, 16384.0, "cells"))
                            ->capture_default_str()
                            ->group(constraints);
  CLI::Option* radius_m = app.add_option("--min-turn-radius-m", out.min_turn_radius_m,
                                         "fixed-wing turn radius in metres (needs a frame)")
                              ->type_name("M")
                              ->transform(Real(0.0, 1.0e9, "metres"))
                              ->group(constraints);
  app.add_option("--events", out.events,
                 "map changes in flight, each followed by a replan from where the vehicle is (JSON)")
      ->type_name("FILE")
      ->check(FileName())
      ->group(constraints);

  const char* output = "Output";
  app.add_flag("--json", out.json, "print the result as one JSON object (else a summary)")
      ->disable_flag_override()
      ->group(output);
  app.add_option("--svg", out.svg, "draw the world and the path")->type_name("FILE")->check(FileName())->group(output);
  app.add_option("--qgc-plan", out.qgc_plan, "write a QGroundControl .plan mission")
      ->type_name("FILE")
      ->check(FileName())
      ->group(output);
  app.add_option("--wpl", out.wpl, "write a QGC WPL 110 mission")->type_name("FILE")->check(FileName())->group(output);
  std::string altitude = "amsl";
  app.add_option("--mission-altitude", altitude, "mission altitudes: AMSL or above the start")
      ->type_name("amsl|relative")
      ->check(OneOf({"amsl", "relative"}, "altitude reference"))
      ->capture_default_str()
      ->group(output);
  app.add_flag("--takeoff", out.takeoff, "mission: take off at the start first")
      ->disable_flag_override()
      ->group(output);
  app.add_flag("--land", out.land, "mission: land at the goal last")->disable_flag_override()->group(output);

  bool stop = false;
  std::string e = parse_with_map_options(app, argc, argv, "scenario file", out.print, out.map, stop);
  if (stop || !e.empty()) return e;
  out.clear_obstacles = clearance_from.find("obstacles") != std::string::npos;
  out.clear_ground = clearance_from.find("ground") != std::string::npos;
  out.clear_faces = clearance_from.find("faces") != std::string::npos;
  out.mission_relative = altitude == "relative";
  if (clearance_m->count() == 0) out.clearance_m = -1.0;
  if (radius_m->count() == 0) out.min_turn_radius_m = -1.0;
  if (radius->count() > 0 && radius_m->count() > 0) {
    return "--min-turn-radius (cells) and --min-turn-radius-m (metres) exclude each other";
  }

  if (out.map.path.empty()) return "no scenario file given (see --help)";
  if (out.map.scen.empty() != (out.map.index < 0)) return "--scen and --index go together";
  if (out.clearance > 0 && clearance_m->count() > 0) {
    return "--clearance (cells) and --clearance-m (metres) exclude each other";
  }
  const bool mission = !out.qgc_plan.empty() || !out.wpl.empty();
  if (!mission && (out.takeoff || out.land || out.mission_relative)) {
    return "--takeoff, --land and --mission-altitude shape a mission: add --qgc-plan FILE or --wpl FILE";
  }
  return {};
}

std::string parse_convert_cli(int argc, char** argv, ConvertOptions& out) {
  CLI::App app{"mpso-convert: writes any world mpso-plan reads as a JSON scenario or an OctoMap octree",
               "mpso-convert"};
  app.set_version_flag("--version", cli::version_line("mpso-convert"), "Print the version and exit");
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.footer(kConvertFooter);
  app.add_option("INPUT", out.map.path, "the world to convert (see below)")->type_name("FILE|-")->required();
  app.add_option("-o,--output", out.output, "NAME.json (scenario) or NAME.bt (OctoMap)")
      ->type_name("OUTPUT")
      ->check(FileName());
  CLI::Option* resolution =
      app.add_option("--resolution", out.resolution, "metres per voxel of a .bt output (default: the cell size)")
          ->type_name("R")
          ->transform(Real(0.0, 1e6, "metres"));
  bool stop = false;
  std::string e = parse_with_map_options(app, argc, argv, "input file", out.print, out.map, stop);
  if (stop || !e.empty()) return e;
  if (resolution->count() > 0 && !(out.resolution > 0.0)) return "--resolution: the resolution must be above 0 metres";
  if (out.map.path.empty()) return "no input file given (see --help)";
  if (out.output.empty()) return "no output file given: -o NAME.json or -o NAME.bt (see --help)";
  if (out.map.scen.empty() != (out.map.index < 0)) return "--scen and --index go together";
  return {};
}

}  // namespace mpso_host
