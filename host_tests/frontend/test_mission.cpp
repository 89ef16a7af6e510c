// Mission files (issue 10): the QGroundControl .plan and "QGC WPL 110" layouts,
// round trips through the readers, errors without a geodetic frame, and files
// that are complete or absent.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mpso_host/atomic_file.hpp"
#include "mpso_host/geodesy.hpp"
#include "mpso_host/mission.hpp"
#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"
#include "support/temp_dir.hpp"
#include "support/zurich_frame.hpp"

namespace fs = std::filesystem;
using mpso_host::Vec3;

namespace {

// The paper's environment 2 placed near Zurich (issue 10).
using mpso_test::zurich_frame;

// mpso-plan paper-env2.json --seed 1 (tuned preset), as printed.
mpso_host::PlanResult env2_result() {
  mpso_host::PlanResult r;
  r.status = "ok";
  r.length = 38.2245522F;
  r.waypoints = {{2.0F, 2.0F, 2.0F},
                 {5.25390625F, 4.18359375F, 4.328125F},
                 {8.50390625F, 6.36328125F, 6.65234375F},
                 {11.8164062F, 8.7265625F, 9.46875F},
                 {14.484375F, 9.47265625F, 12.5039062F},
                 {16.1757812F, 12.0351562F, 15.8671875F},
                 {17.8671875F, 14.59375F, 19.2304688F},
                 {19.5390625F, 16.6210938F, 21.6445312F},
                 {21.2695312F, 19.8125F, 22.3242188F},
                 {23.0F, 23.0F, 23.0F}};
  r.iterations = 25;
  r.evaluations = 210;
  r.seed = 1;
  return r;
}

// env2_result() with its metres and geodetic waypoints, in zurich_frame().
mpso_host::PlanResult framed_env2_result() {
  mpso_host::PlanResult r = env2_result();
  REQUIRE(mpso_host::apply_frame(zurich_frame(), r).empty());
  return r;
}

// The mission of framed_env2_result() at these altitudes, with or without take-off and landing.
mpso_host::Mission env2_mission(mpso_host::MissionAltitude altitude, bool takeoff, bool land) {
  mpso_host::MissionOptions opt;
  opt.altitude = altitude;
  opt.takeoff = takeoff;
  opt.land = land;
  mpso_host::Mission m;
  REQUIRE(mpso_host::build_mission(opt, zurich_frame(), framed_env2_result(), m).empty());
  return m;
}

using mpso_test::dist3;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh directory per test case, removed at the end.
struct MissionDir : mpso_test::TempDir {
  MissionDir() : TempDir("mpso-mission") {}
};

// The NAV_WAYPOINT items of a mission in ENU metres, in order.
std::vector<Vec3> nav_waypoints_enu(const mpso_host::Frame& f, const mpso_host::Mission& m) {
  std::vector<Vec3> all;
  REQUIRE(mpso_host::mission_items_to_enu(f, m, all).empty());
  std::vector<Vec3> wps;
  for (std::size_t i = 0; i < m.items.size(); ++i)
    if (m.items[i].command == mpso_host::kMavCmdNavWaypoint) wps.push_back(all[i]);
  return wps;
}

}  // namespace

TEST_CASE("mission: a .plan has the fields QGroundControl reads") {
  const mpso_host::PlanResult r = framed_env2_result();
  const mpso_host::Mission m = env2_mission(mpso_host::MissionAltitude::kRelative, true, true);
  std::string text;
  REQUIRE(mpso_host::mission_to_qgc_plan(m, text).empty());
  CHECK(text.find("\"cruiseSpeed\": 15,") != std::string::npos);  // whole numbers as QGroundControl writes them
  const nlohmann::json j = nlohmann::json::parse(text);

  CHECK(j["fileType"] == "Plan");
  CHECK(j["version"] == 1);
  CHECK(j["groundStation"] == "QGroundControl");
  CHECK(j["geoFence"]["version"] == 2);
  CHECK(j["geoFence"]["circles"].empty());
  CHECK(j["geoFence"]["polygons"].empty());
  CHECK(j["rallyPoints"]["version"] == 2);
  CHECK(j["rallyPoints"]["points"].empty());
  const nlohmann::json& mj = j["mission"];
  CHECK(mj["version"] == 2);
  CHECK(mj["firmwareType"] == 12);
  CHECK(mj["vehicleType"] == 2);
  CHECK(mj["cruiseSpeed"].is_number());
  CHECK(mj["hoverSpeed"].is_number());
  CHECK(mj["globalPlanAltitudeMode"] == mpso_host::kQgcAltitudeModeRelative);
  REQUIRE(mj["plannedHomePosition"].size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(mj["plannedHomePosition"][k].is_number());
    CHECK(mj["plannedHomePosition"][k].get<double>() == r.waypoints_geodetic[0][k]);  // home = start, exact
  }

  const nlohmann::json& items = mj["items"];
  REQUIRE(items.size() == r.waypoints.size() - 1 + 2);  // take-off, every waypoint after the start, land
  for (std::size_t i = 0; i < items.size(); ++i) {
    const nlohmann::json& it = items[i];
    CAPTURE(i);
    CHECK(it["type"] == "SimpleItem");
    CHECK(it["autoContinue"] == true);
    CHECK(it["doJumpId"] == i + 1);
    CHECK(it["frame"] == mpso_host::kMavFrameGlobalRelativeAlt);
    CHECK(it["AltitudeMode"] == mpso_host::kQgcAltitudeModeRelative);
    CHECK(it["AMSLAltAboveTerrain"].is_null());
    REQUIRE(it["params"].size() == 7);
    CHECK(it["params"][3].is_null());  // yaw: the autopilot's heading mode
    CHECK(it["Altitude"] == it["params"][6]);
    const std::size_t wp = i == 0 ? 0 : (i == items.size() - 1 ? r.waypoints.size() - 1 : i);
    CHECK(it["params"][4].get<double>() == r.waypoints_geodetic[wp][0]);
    CHECK(it["params"][5].get<double>() == r.waypoints_geodetic[wp][1]);
    CHECK(std::fabs(it["params"][6].get<double>() - (r.waypoints_geodetic[wp][2] - r.waypoints_geodetic[0][2])) <
          1e-9);
  }
  CHECK(items.front()["command"] == mpso_host::kMavCmdNavTakeoff);
  CHECK(items.back()["command"] == mpso_host::kMavCmdNavLand);
  for (std::size_t i = 1; i + 1 < items.size(); ++i) CHECK(items[i]["command"] == mpso_host::kMavCmdNavWaypoint);
  CHECK(text.compare(0, 6, "{\n    ") == 0);  // QGroundControl's 4-space layout
}

TEST_CASE("mission: AMSL altitudes use frame 0 and QGroundControl's absolute mode") {
  const mpso_host::PlanResult r = framed_env2_result();
  const mpso_host::Mission m = env2_mission(mpso_host::MissionAltitude::kAmsl, false, false);
  REQUIRE(m.items.size() == r.waypoints.size() - 1);  // no take-off, no land unless asked
  std::string text;
  REQUIRE(mpso_host::mission_to_qgc_plan(m, text).empty());
  const nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["mission"]["globalPlanAltitudeMode"] == mpso_host::kQgcAltitudeModeAbsolute);
  for (std::size_t i = 0; i < m.items.size(); ++i) {
    const nlohmann::json& it = j["mission"]["items"][i];
    CHECK(it["command"] == mpso_host::kMavCmdNavWaypoint);
    CHECK(it["frame"] == mpso_host::kMavFrameGlobal);
    CHECK(it["AltitudeMode"] == mpso_host::kQgcAltitudeModeAbsolute);
    CHECK(it["params"][6].get<double>() == r.waypoints_geodetic[i + 1][2]);
  }
}

TEST_CASE("mission: the WPL file has the header, the home row and one row per item") {
  const mpso_host::PlanResult r = framed_env2_result();
  const mpso_host::Mission m = env2_mission(mpso_host::MissionAltitude::kRelative, true, false);
  std::string text;
  REQUIRE(mpso_host::mission_to_wpl(m, text).empty());
  std::istringstream in(text);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream ls(line);
    std::string field;
    while (std::getline(ls, field, '\t')) fields.push_back(field);
    REQUIRE(fields.size() == 12);
    rows.push_back(fields);
  }
  REQUIRE(rows.size() == 1 + m.items.size());
  // Row 0: home, current, MAV_FRAME_GLOBAL, the start in AMSL.
  CHECK(rows[0][0] == "0");
  CHECK(rows[0][1] == "1");
  CHECK(rows[0][2] == "0");
  CHECK(rows[0][3] == "16");
  for (std::size_t k = 4; k < 8; ++k) CHECK(rows[0][k] == "0");
  CHECK(std::stod(rows[0][8]) == r.waypoints_geodetic[0][0]);
  CHECK(std::stod(rows[0][9]) == r.waypoints_geodetic[0][1]);
  CHECK(std::stod(rows[0][10]) == r.waypoints_geodetic[0][2]);
  CHECK(rows[0][11] == "1");
  CHECK(rows[1][3] == "22");  // take-off first
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(rows[i][0] == std::to_string(i));
    CHECK(rows[i][1] == "0");
    CHECK(rows[i][2] == "3");
    CHECK(rows[i][7] == "0");  // no NaN in the text format
    CHECK(rows[i][11] == "1");
    if (i > 1) CHECK(rows[i][3] == "16");
  }
}

TEST_CASE("mission: both formats read back to the waypoints within 1 mm") {
  const mpso_host::Frame f = zurich_frame();
  const mpso_host::PlanResult r = framed_env2_result();
  for (auto alt : {mpso_host::MissionAltitude::kRelative, mpso_host::MissionAltitude::kAmsl}) {
    for (bool extras : {false, true}) {
      mpso_host::MissionOptions opt;
      opt.altitude = alt;
      opt.takeoff = extras;
      opt.land = extras;
      opt.cruise_speed_mps = 7.5;
      opt.firmware_type = 3;
      mpso_host::Mission m;
      REQUIRE(mpso_host::build_mission(opt, f, r, m).empty());
      std::string plan;
      std::string wpl;
      REQUIRE(mpso_host::mission_to_qgc_plan(m, plan).empty());
      REQUIRE(mpso_host::mission_to_wpl(m, wpl).empty());
      mpso_host::Mission from_plan;
      mpso_host::Mission from_wpl;
      REQUIRE(mpso_host::parse_qgc_plan(plan, from_plan).empty());
      REQUIRE(mpso_host::parse_wpl(wpl, from_wpl).empty());
      CHECK(from_plan.cruise_speed_mps == 7.5);
      CHECK(from_plan.firmware_type == 3);
      for (const mpso_host::Mission* back : {&from_plan, &from_wpl}) {
        REQUIRE(back->items.size() == m.items.size());
        CHECK(back->home == m.home);
        for (std::size_t i = 0; i < m.items.size(); ++i) {
          CHECK(back->items[i].command == m.items[i].command);
          CHECK(back->items[i].frame == m.items[i].frame);
        }
        std::vector<Vec3> all;
        REQUIRE(mpso_host::mission_items_to_enu(f, *back, all).empty());
        const std::size_t first = extras ? 1 : 0;
        for (std::size_t w = 1; w < r.waypoints_m.size(); ++w) CHECK(dist3(all[first + w - 1], r.waypoints_m[w]) < 1e-3);
        if (extras) {
          CHECK(dist3(all.front(), r.waypoints_m.front()) < 1e-3);  // take-off at the start
          CHECK(dist3(all.back(), r.waypoints_m.back()) < 1e-3);    // land at the goal
        }
      }
    }
  }
}

TEST_CASE("mission: without a geodetic frame or a path nothing is exported") {
  MissionDir dir;
  mpso_host::MissionOptions opt;
  opt.qgc_plan_path = (dir.path / "m.plan").string();
  opt.wpl_path = (dir.path / "m.waypoints").string();
  mpso_host::PlanResult r = env2_result();

  mpso_host::Frame none;
  std::string e = mpso_host::export_missions(opt, none, r);
  CHECK(e == "--qgc-plan needs a scenario frame with a geodetic_origin (see README: Frames)");
  mpso_host::Frame metres;
  metres.cell_size = 2.0;
  CHECK(mpso_host::export_missions(opt, metres, r).find("geodetic_origin") != std::string::npos);
  mpso_host::MissionOptions wpl_only = opt;
  wpl_only.qgc_plan_path.clear();
  CHECK(mpso_host::export_missions(wpl_only, none, r).rfind("--wpl needs", 0) == 0);
  mpso_host::Frame bad = zurich_frame();
  bad.origin_lon_deg = 181.0;
  CHECK(mpso_host::export_missions(opt, bad, r).find("longitude") != std::string::npos);
  mpso_host::PlanResult no_path = r;
  no_path.status = "no_path";
  no_path.waypoints.clear();
  CHECK(mpso_host::export_missions(opt, zurich_frame(), no_path).find("no path") != std::string::npos);
  mpso_host::MissionOptions same = opt;
  same.wpl_path = same.qgc_plan_path;
  CHECK_FALSE(mpso_host::export_missions(same, zurich_frame(), r).empty());
  CHECK(dir.entries() == 0);

  // Nothing asked, nothing done, no error.
  CHECK(mpso_host::export_missions(mpso_host::MissionOptions{}, none, r).empty());
}

TEST_CASE("mission: the readers reject what they cannot use") {
  mpso_host::Mission m;
  CHECK_FALSE(mpso_host::parse_qgc_plan("{", m).empty());
  CHECK_FALSE(mpso_host::parse_qgc_plan("{\"fileType\": \"Plan\", \"version\": 1}", m).empty());
  CHECK_FALSE(mpso_host::parse_wpl("QGC WPL 100\n", m).empty());
  CHECK_FALSE(mpso_host::parse_wpl("QGC WPL 110\n", m).empty());  // no home row
  CHECK_FALSE(mpso_host::parse_wpl("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47\t8\n", m).empty());
  CHECK_FALSE(mpso_host::parse_wpl("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47\t8\t400x\t1\n", m).empty());
  CHECK_FALSE(mpso_host::parse_wpl("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t47\t8\t400\t1\n"
                                   "2\t0\t3\t16\t0\t0\t0\t0\t47\t8\t10\t1\n",
                                   m)
                   .empty());  // index gap
  // CRLF line ends (Windows tools) read the same.
  REQUIRE(mpso_host::parse_wpl("QGC WPL 110\r\n0\t1\t0\t16\t0\t0\t0\t0\t47\t8\t400\t1\r\n"
                               "1\t0\t3\t16\t0\t0\t0\t0\t47.001\t8\t10\t1\r\n",
                               m)
              .empty());
  CHECK(m.home == Vec3{47.0, 8.0, 400.0});
  REQUIRE(m.items.size() == 1);
  CHECK(m.items[0].params[4] == 47.001);
  // An item in a frame the converter does not know is an error, not a guess.
  m.items[0].frame = 10;  // MAV_FRAME_GLOBAL_TERRAIN_ALT
  std::vector<Vec3> enu;
  CHECK_FALSE(mpso_host::mission_items_to_enu(zurich_frame(), m, enu).empty());
  std::string text;
  CHECK_FALSE(mpso_host::mission_to_qgc_plan(m, text).empty());
}

TEST_CASE("atomic write: complete file or none") {
  MissionDir dir;
  const fs::path target = dir.path / "out.plan";
  REQUIRE(mpso_host::write_file_atomic(target.string(), "first\n").empty());
  CHECK(slurp(target) == "first\n");
  REQUIRE(mpso_host::write_file_atomic(target.string(), "second\n").empty());
  CHECK(slurp(target) == "second\n");
  CHECK(dir.entries() == 1);  // no temporary left behind

  // A directory that does not exist.
  const std::string e = mpso_host::write_file_atomic((dir.path / "no" / "such" / "x.plan").string(), "x");
  CHECK(e.find("no/such/x.plan") != std::string::npos);
  CHECK(e.find('\n') == std::string::npos);

  // The target is a directory: the rename fails after the temporary was
  // written, and the temporary must go.
  fs::create_directory(dir.path / "sub");
  CHECK_FALSE(mpso_host::write_file_atomic((dir.path / "sub").string(), "x").empty());
  CHECK(dir.entries() == 2);

  // A directory without write permission (root may write anyway: skip then).
  const fs::path ro = dir.path / "ro";
  fs::create_directory(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  if (geteuid() != 0) {
    CHECK(mpso_host::write_file_atomic((ro / "x.plan").string(), "x").find("Permission denied") != std::string::npos);
    CHECK_FALSE(fs::exists(ro / "x.plan"));
  }
  fs::permissions(ro, fs::perms::owner_all);
  std::size_t in_ro = 0;
  for (const auto& entry : fs::directory_iterator(ro)) {
    (void)entry;
    ++in_ro;
  }
  CHECK(in_ro == 0);
}

TEST_CASE("export: a second file that cannot be written leaves neither file, nor a temporary") {
  MissionDir dir;
  mpso_host::PlanResult r = env2_result();
  mpso_host::MissionOptions opt;
  opt.qgc_plan_path = (dir.path / "m.plan").string();
  opt.wpl_path = (dir.path / "missing" / "m.waypoints").string();
  const std::string e = mpso_host::export_missions(opt, zurich_frame(), r);
  CHECK(e.rfind("cannot write " + opt.wpl_path, 0) == 0);
  CHECK_FALSE(fs::exists(opt.qgc_plan_path));
  CHECK(dir.entries() == 0);
}

// The bar of issue 10: paper environment 2 (cell 2 m, origin near Zurich):
// the NAV_WAYPOINT items of both files, back in ENU, are the result's
// waypoints_m after the start, within 2 cm.
TEST_CASE("bar: paper-env2 missions give back waypoints_m within 2 cm") {
  mpso_host::Scenario s;
  REQUIRE(mpso_host::load_scenario_file(std::string(MPSO_SCENARIO_DIR) + "/paper-env2.json", s).empty());
  mpso_host::PlanResult r = env2_result();
  CHECK(s.start.x == 2);
  CHECK(s.goal.x == 23);
  CHECK(r.waypoints.front() == std::array<float, 3>{static_cast<float>(s.start.x), static_cast<float>(s.start.y),
                                                    static_cast<float>(s.start.z)});
  CHECK(r.waypoints.back() == std::array<float, 3>{static_cast<float>(s.goal.x), static_cast<float>(s.goal.y),
                                                   static_cast<float>(s.goal.z)});
  const mpso_host::Frame f = zurich_frame();
  REQUIRE(mpso_host::apply_frame(f, r).empty());
  CHECK(r.waypoints_m.front() == Vec3{4.0, 4.0, 4.0});
  CHECK(r.waypoints_m.back() == Vec3{46.0, 46.0, 46.0});

  for (auto alt : {mpso_host::MissionAltitude::kRelative, mpso_host::MissionAltitude::kAmsl}) {
    for (bool extras : {false, true}) {
      MissionDir dir;
      mpso_host::MissionOptions opt;
      opt.qgc_plan_path = (dir.path / "env2.plan").string();
      opt.wpl_path = (dir.path / "env2.waypoints").string();
      opt.altitude = alt;
      opt.takeoff = extras;
      opt.land = extras;
      REQUIRE(mpso_host::export_missions(opt, f, r).empty());
      for (const std::string& path : {opt.qgc_plan_path, opt.wpl_path}) {
        CAPTURE(path);
        mpso_host::Mission m;
        REQUIRE(mpso_host::load_mission_file(path, m).empty());
        Vec3 home_enu{};
        REQUIRE(mpso_host::geodetic_to_enu(f, m.home, home_enu).empty());
        CHECK(dist3(home_enu, r.waypoints_m.front()) < 0.02);
        const std::vector<Vec3> wps = nav_waypoints_enu(f, m);
        REQUIRE(wps.size() == r.waypoints_m.size() - 1);
        for (std::size_t i = 0; i < wps.size(); ++i) CHECK(dist3(wps[i], r.waypoints_m[i + 1]) < 0.02);
      }
    }
  }
}
