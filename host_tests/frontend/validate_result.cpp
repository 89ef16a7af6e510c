// validate_result SCENARIO.json RESULT.json [--seed S] [--metres CELL_SIZE OX,OY,OZ]
//                 [--limits CLIMB,DESCENT,TURN] [--radius CELLS] [--clearance K] [--events FILE]
// validate_result MAP.3dmap:SCEN.3dscen:INDEX RESULT.json [--seed S]
//
// --limits: every segment's climb/descent and every turn within these
// degrees (0 = none), by support/flight_check.hpp (double atan2/acos).
// --radius: every corner fits a fillet of that radius in cells (its
// tightest_turn_radius, double tan, at least the radius).
// --clearance: the path judged against the world with every obstacle grown
// by K cells (Chebyshev) and the K layers along the ground and the grid's
// faces blocked, as mpso-plan's clearance defines it.
// --events: the result of mpso-plan --events FILE: after the path, every
// event's boxes are applied to this validator's own grid in turn and its
// replan judged like the path: "ok", from its vehicle cell's centre to the
// goal, every segment free on the grid as edited, its length re-measured.
//
// Independent check of one mpso-plan --json result. With --metres the path
// judged is "waypoints_m" taken back to cells, c = (m - O) / CELL_SIZE (a map
// read in metres, e.g. an OctoMap whose cell (0, 0, 0) is centred at O), and
// it must agree with "waypoints" to 1e-6 cells. It reads the scenario with
// its own few lines of JSON handling and its own occupancy array (no
// mpso_host parser, no core grid, no core segment test) and judges every
// segment with host_tests/support/path_validator.hpp (exact rationals).
// Exit 0 when the path is valid, 1 with a reason otherwise.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/flight_check.hpp"
#include "support/path_validator.hpp"

namespace {

using nlohmann::json;

struct World {
  int extent[3] = {0, 0, 0};
  int start[3] = {0, 0, 0};
  int goal[3] = {0, 0, 0};
  std::vector<char> occupied;
  bool blocked(int x, int y, int z) const {
    return occupied[(static_cast<std::size_t>(z) * static_cast<std::size_t>(extent[1]) + static_cast<std::size_t>(y)) *
                        static_cast<std::size_t>(extent[0]) +
                    static_cast<std::size_t>(x)] != 0;
  }
};

[[noreturn]] void fail(const std::string& why);

// The number as written, rounded once to float (strtof), not via a double.
float as_float(const json& v) {
  const std::string text = v.dump();
  char* end = nullptr;
  const float f = std::strtof(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(f)) fail("number " + text + " is not a finite float");
  return f;
}

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "validate_result: INVALID: %s\n", why.c_str());
  std::exit(1);
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const std::exception& e) {
    fail(path + ": not JSON: " + e.what());
  }
}

void triple(const json& j, int out[3]) {
  for (std::size_t i = 0; i < 3; ++i) out[i] = j.at(i).get<int>();
}

// Moving AI: "MAP.3dmap:SCEN.3dscen:INDEX" names a map and one scenario row.
World load_movingai(const std::string& spec) {
  const std::size_t a = spec.find(':'), b = spec.rfind(':');
  if (a == std::string::npos || a == b) fail("expected MAP.3dmap:SCEN.3dscen:INDEX, got " + spec);
  const std::string map = spec.substr(0, a), scen = spec.substr(a + 1, b - a - 1);
  const long index = std::stol(spec.substr(b + 1));
  std::ifstream in(map);
  std::string tag;
  World w;
  if (!(in >> tag >> w.extent[0] >> w.extent[1] >> w.extent[2]) || tag != "voxel") fail("bad map header in " + map);
  w.occupied.assign(static_cast<std::size_t>(w.extent[0]) * static_cast<std::size_t>(w.extent[1]) *
                        static_cast<std::size_t>(w.extent[2]),
                    0);
  int x = 0, y = 0, z = 0;
  while (in >> x >> y >> z) {
    w.occupied[(static_cast<std::size_t>(z) * static_cast<std::size_t>(w.extent[1]) + static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(w.extent[0]) +
               static_cast<std::size_t>(x)] = 1;
  }
  std::ifstream sc(scen);
  std::string line;
  std::getline(sc, line);
  std::getline(sc, line);
  for (long row = 0; std::getline(sc, line); ++row) {
    if (row != index) continue;
    std::istringstream ls(line);
    if (!(ls >> w.start[0] >> w.start[1] >> w.start[2] >> w.goal[0] >> w.goal[1] >> w.goal[2])) fail("bad scenario row");
    return w;
  }
  fail("no row " + std::to_string(index) + " in " + scen);
}

World load_world(const std::string& path) {
  if (path.find(".3dmap:") != std::string::npos) return load_movingai(path);
  const json j = read_json(path);
  World w;
  triple(j.at("grid"), w.extent);
  triple(j.at("start"), w.start);
  triple(j.at("goal"), w.goal);
  w.occupied.assign(static_cast<std::size_t>(w.extent[0]) * static_cast<std::size_t>(w.extent[1]) *
                        static_cast<std::size_t>(w.extent[2]),
                    0);
  const auto mark = [&w](int x, int y, int z) {
    w.occupied[(static_cast<std::size_t>(z) * static_cast<std::size_t>(w.extent[1]) + static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(w.extent[0]) +
               static_cast<std::size_t>(x)] = 1;
  };
  for (const json& b : j.at("obstacles")) {
    int lo[3], hi[3];
    triple(b.at("min"), lo);
    triple(b.at("max"), hi);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) mark(x, y, z);
  }
  if (j.contains("cells")) {
    for (const json& c : j.at("cells")) {
      int p[3];
      triple(c, p);
      mark(p[0], p[1], p[2]);
    }
  }
  return w;
}

// The world as a clearance of k cells leaves it: obstacles grown by k
// (brute force over each occupied cell's cube), the ground and faces too.
void apply_clearance(World& w, int k) {
  const World raw = w;
  const int* e = w.extent;
  for (int z = 0; z < e[2]; ++z)
    for (int y = 0; y < e[1]; ++y)
      for (int x = 0; x < e[0]; ++x) {
        const bool border = z < k || x < k || y < k || x >= e[0] - k || y >= e[1] - k || z >= e[2] - k;
        bool near = border;
        for (int dz = -k; dz <= k && !near; ++dz)
          for (int dy = -k; dy <= k && !near; ++dy)
            for (int dx = -k; dx <= k && !near; ++dx) {
              const int qx = x + dx, qy = y + dy, qz = z + dz;
              near = qx >= 0 && qy >= 0 && qz >= 0 && qx < e[0] && qy < e[1] && qz < e[2] && raw.blocked(qx, qy, qz);
            }
        if (near) {
          w.occupied[(static_cast<std::size_t>(z) * static_cast<std::size_t>(e[1]) + static_cast<std::size_t>(y)) *
                         static_cast<std::size_t>(e[0]) +
                     static_cast<std::size_t>(x)] = 1;
        }
      }
}

// Every segment free on w, the reported length the measured one; returns it.
double judge_segments(const World& w, const std::vector<std::array<double, 3>>& pts, const json& wps,
                      const json& reported_length, const std::string& what) {
  const auto blocked = [&w](int x, int y, int z) { return w.blocked(x, y, z); };
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    std::string why;
    if (!mpso_test::brute_force_segment_free(blocked, w.extent, pts[i].data(), pts[i + 1].data(), &why)) {
      fail(what + "segment " + std::to_string(i) + " (" + wps[i].dump() + " -> " + wps[i + 1].dump() + "): " + why);
    }
    const double dx = pts[i + 1][0] - pts[i][0], dy = pts[i + 1][1] - pts[i][1], dz = pts[i + 1][2] - pts[i][2];
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  if (!reported_length.is_number()) fail(what + "length is not a number");
  const double reported = static_cast<double>(as_float(reported_length));
  // The planner sums in float: allow its rounding (a few ulps per segment), nothing more.
  const double tolerance = 1e-6 * length * static_cast<double>(pts.size()) + 1e-5;
  if (std::fabs(reported - length) > tolerance) {
    fail(what + "reported length " + reported_length.dump() + " but the waypoints measure " + std::to_string(length));
  }
  return length;
}

// --events: each event's boxes applied to w in turn, then its replan judged.
void judge_replans(World w, const json& result, const json& doc) {
  const json& events = doc.is_object() ? doc.at("events") : doc;
  if (!result.contains("replans") || !result["replans"].is_array()) fail("no \"replans\" in the result");
  const json& replans = result["replans"];
  if (replans.size() != events.size()) fail("not one replan per event");
  for (std::size_t k = 0; k < events.size(); ++k) {
    const std::string what = "replan " + std::to_string(k) + ": ";
    for (const char* key : {"add_boxes", "remove_boxes"}) {
      if (!events[k].contains(key)) continue;
      for (const json& b : events[k][key]) {
        for (int z = b.at(2).get<int>(); z <= b.at(5).get<int>(); ++z)
          for (int y = b.at(1).get<int>(); y <= b.at(4).get<int>(); ++y)
            for (int x = b.at(0).get<int>(); x <= b.at(3).get<int>(); ++x)
              w.occupied[(static_cast<std::size_t>(z) * static_cast<std::size_t>(w.extent[1]) + static_cast<std::size_t>(y)) *
                             static_cast<std::size_t>(w.extent[0]) +
                         static_cast<std::size_t>(x)] = std::string(key) == "add_boxes" ? 1 : 0;
      }
    }
    const json& rp = replans[k];
    if (rp.at("status") != "ok") fail(what + "status is " + rp.at("status").dump());
    const json& wps = rp.at("waypoints");
    std::vector<std::array<double, 3>> pts;
    for (const json& p : wps) pts.push_back({static_cast<double>(as_float(p.at(0))), static_cast<double>(as_float(p.at(1))),
                                             static_cast<double>(as_float(p.at(2)))});
    if (pts.size() < 2) fail(what + "fewer than 2 waypoints");
    for (std::size_t a = 0; a < 3; ++a) {
      if (pts.front()[a] != rp.at("from").at(a).get<int>()) fail(what + "first waypoint is not the vehicle's cell");
      if (pts.back()[a] != w.goal[a]) fail(what + "last waypoint is not the goal exactly");
    }
    judge_segments(w, pts, wps, rp.at("length"), what);
  }
}

// "x,y,z" as three doubles.
bool parse_offset(const std::string& text, double out[3]) {
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  return static_cast<bool>(in >> out[0] >> comma1 >> out[1] >> comma2 >> out[2]) && comma1 == ',' && comma2 == ',' &&
         in.peek() == std::char_traits<char>::eof();
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "usage: validate_result SCENARIO.json RESULT.json [--seed S] [--metres CELL_SIZE OX,OY,OZ]\n"
      "                       [--limits CLIMB,DESCENT,TURN] [--radius CELLS] [--clearance K]\n";
  if (argc < 3) {
    std::fputs(usage, stderr);
    return 2;
  }
  std::string seed_text;
  std::string events_path;
  bool metres = false;
  double cell_size = 0.0, offset[3] = {0.0, 0.0, 0.0};
  bool limited = false;
  double limits[3] = {0.0, 0.0, 0.0};
  double radius = 0.0;  // --radius: the fixed-wing turn radius, cells (0 = none)
  int clearance = 0;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seed" && i + 1 < argc) {
      seed_text = argv[++i];
    } else if (a == "--radius" && i + 1 < argc) {
      radius = std::atof(argv[++i]);
    } else if (a == "--limits" && i + 1 < argc) {
      limited = true;
      if (!parse_offset(argv[++i], limits)) {
        std::fputs(usage, stderr);
        return 2;
      }
    } else if (a == "--clearance" && i + 1 < argc) {
      clearance = std::atoi(argv[++i]);
    } else if (a == "--events" && i + 1 < argc) {
      events_path = argv[++i];
    } else if (a == "--metres" && i + 2 < argc) {
      metres = true;
      cell_size = std::atof(argv[++i]);
      if (!(cell_size > 0.0) || !parse_offset(argv[++i], offset)) {
        std::fputs(usage, stderr);
        return 2;
      }
    } else {
      std::fputs(usage, stderr);
      return 2;
    }
  }
  try {
    World w = load_world(argv[1]);
    if (clearance > 0) apply_clearance(w, clearance);
    const json r = read_json(argv[2]);
    // Schema mpso-result/1 (port/host/include/mpso_host/result.hpp); this
    // validator reads only what it judges, but refuses any other key.
    const std::set<std::string> keys = {"schema", "status",      "length", "waypoints", "iterations",     "evaluations",
                                        "seed",   "stop_reason", "preset", "particles", "waypoint_count", "grid",
                                        "limits", "tightest_turn_radius", "timings"};
    // Present for a scenario with a frame (metres, latitude/longitude), and with --events.
    const std::set<std::string> optional_keys = {"waypoints_m", "waypoints_geodetic", "replans"};
    if (!r.is_object()) fail("result is not an object");
    for (auto it = r.begin(); it != r.end(); ++it) {
      if (keys.count(it.key()) == 0U && optional_keys.count(it.key()) == 0U) fail("unexpected key \"" + it.key() + "\"");
    }
    for (const std::string& k : keys) {
      if (!r.contains(k)) fail("missing key \"" + k + "\"");
    }
    if (r["schema"] != "mpso-result/1") fail("schema is " + r["schema"].dump() + ", not \"mpso-result/1\"");
    if (r["status"] != "ok") fail("status is " + r["status"].dump() + ", not \"ok\"");
    if (!r["iterations"].is_number_unsigned() || !r["evaluations"].is_number_unsigned() ||
        !r["seed"].is_number_unsigned()) {
      fail("iterations, evaluations and seed must be non-negative integers");
    }
    if (!seed_text.empty() && r["seed"].get<unsigned long long>() != std::stoull(seed_text)) fail("seed does not match");
    const json& wps = r["waypoints"];
    if (!wps.is_array() || wps.size() < 2) fail("fewer than 2 waypoints");
    if (!r["waypoint_count"].is_number_unsigned() || r["waypoint_count"].get<std::size_t>() + 2 != wps.size()) {
      fail("waypoint_count " + r["waypoint_count"].dump() + " is not the number of waypoints between start and goal");
    }
    std::vector<std::array<double, 3>> pts;
    for (const json& p : wps) {
      if (!p.is_array() || p.size() != 3) fail("waypoint is not [x, y, z]");
      std::array<double, 3> q{};
      for (std::size_t a = 0; a < 3; ++a) {
        if (!p[a].is_number()) fail("waypoint coordinate is not a number");
        // The text names one float (result.hpp: the exact lattice value);
        // read it as a float, as a consumer of the file would, then judge
        // that exact value.
        q[a] = static_cast<double>(as_float(p[a]));
      }
      pts.push_back(q);
    }
    if (metres) {
      if (!r.contains("waypoints_m")) fail("--metres given but the result has no \"waypoints_m\"");
      const json& wm = r["waypoints_m"];
      if (!wm.is_array() || wm.size() != wps.size()) fail("waypoints_m does not have one point per waypoint");
      for (std::size_t i = 0; i < wm.size(); ++i) {
        if (!wm[i].is_array() || wm[i].size() != 3) fail("waypoints_m[" + std::to_string(i) + "] is not [x, y, z]");
        for (std::size_t a = 0; a < 3; ++a) {
          if (!wm[i][a].is_number()) fail("waypoints_m coordinate is not a number");
          const double c = (wm[i][a].get<double>() - offset[a]) / cell_size;
          if (std::fabs(c - pts[i][a]) > 1e-6) {
            fail("waypoints_m[" + std::to_string(i) + "] " + wm[i].dump() + " is not waypoint " + wps[i].dump() +
                 " in metres");
          }
          pts[i][a] = c;  // judge the metres, taken back to cells
        }
      }
    }
    for (std::size_t a = 0; a < 3; ++a) {
      if (pts.front()[a] != w.start[a]) fail("first waypoint is not the start exactly");
      if (pts.back()[a] != w.goal[a]) fail("last waypoint is not the goal exactly");
    }
    const double length = judge_segments(w, pts, wps, r["length"], "");
    if (limited) {
      const std::string why = mpso_test::check_flight_limits(
          mpso_test::flight_angles(pts.data(), pts.size()), limits[0], limits[1],
          limits[2]);
      if (!why.empty()) fail("flight limits: " + why);
    }
    if (radius > 0.0) {
      // The core keeps a relative 2^-16 margin: anything at or above the radius passes here.
      const double fit = mpso_test::tightest_turn_radius(pts.data(), pts.size());
      if (fit >= 0.0 && fit < radius * (1.0 - 1e-9)) {
        fail("turn radius: the tightest corner fits " + std::to_string(fit) + " cells, under " + std::to_string(radius));
      }
    }
    const double sx = w.goal[0] - w.start[0], sy = w.goal[1] - w.start[1], sz = w.goal[2] - w.start[2];
    if (length < std::sqrt(sx * sx + sy * sy + sz * sz) - 1e-9) fail("path shorter than the straight line");
    if (!events_path.empty()) judge_replans(w, r, read_json(events_path));
    std::printf("valid: %zu waypoints, length %.6f\n", pts.size(), length);
    return 0;
  } catch (const std::exception& e) {
    fail(std::string("malformed input: ") + e.what());
  }
}
