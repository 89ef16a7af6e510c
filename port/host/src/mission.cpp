#include "mpso_host/mission.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mpso_host/atomic_file.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string failed(const std::exception& ex) { return std::string("mission: ") + ex.what(); }

bool finite(double v) { return std::isfinite(v); }

// Whole numbers as integers ("0", not "0.0"), as QGroundControl writes them;
// everything else in the shortest text that reads back to the same double.
json jnum(double v) {
  if (finite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0) return json(static_cast<long long>(v));
  return json(v);
}

std::string num(double v) { return jnum(v).dump(); }

int qgc_altitude_mode(int frame) {
  return frame == kMavFrameGlobal ? kQgcAltitudeModeAbsolute : kQgcAltitudeModeRelative;
}

std::string check_item_frame(int frame, std::size_t index) {
  if (frame == kMavFrameGlobal || frame == kMavFrameGlobalRelativeAlt) return "";
  return "item " + std::to_string(index) + ": frame " + std::to_string(frame) +
         " is not 0 (MAV_FRAME_GLOBAL) or 3 (MAV_FRAME_GLOBAL_RELATIVE_ALT)";
}

// Whole-field number parsing for the text format, as strict as the other
// readers (std::from_chars, not strtod: no leading spaces, no '+', no hex, no
// inf/nan, no overflow): "12abc" is an error, not 12. The format has no NaN
// (the writer puts 0), so a number must be finite.
bool parse_double(const std::string& s, double& out) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (r.ec != std::errc{} || r.ptr != end || !finite(v)) return false;
  out = v;
  return true;
}

bool parse_int(const std::string& s, long& out) {
  long v = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc{} || r.ptr != end) return false;
  out = v;
  return true;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', from);
    fields.push_back(line.substr(from, tab == std::string::npos ? std::string::npos : tab - from));
    if (tab == std::string::npos) break;
    from = tab + 1;
  }
  return fields;
}

// Duplicate keys are refused, as by the scenario reader (nlohmann keeps the
// last of two; the parse callback sees them all).
struct DuplicateKeys {
  std::vector<std::set<std::string>> open;
  bool found = false;
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) open.emplace_back();
    if (event == json::parse_event_t::object_end && !open.empty()) open.pop_back();
    if (event == json::parse_event_t::key && !open.empty() && parsed.is_string() &&
        !open.back().insert(parsed.get<std::string>()).second)
      found = true;
    return true;
  }
};

// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> without the bracket tag.
std::string without_tag(const std::string& what) {
  const std::size_t close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

// JSON helpers that report instead of throwing.
const json* member(const json& o, const char* key) {
  if (!o.is_object()) return nullptr;
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

bool get_int(const json& o, const char* key, int& out) {
  const json* v = member(o, key);
  if (v == nullptr || !v->is_number_integer()) return false;
  const auto x = v->get<long long>();
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) return false;
  out = static_cast<int>(x);
  return true;
}

bool get_double(const json& o, const char* key, double& out) {
  const json* v = member(o, key);
  if (v == nullptr || !v->is_number()) return false;
  out = v->get<double>();
  return true;
}

// QGroundControl writes NaN as null (QJsonValue has no NaN).
bool to_param(const json& v, double& out) {
  if (v.is_null()) {
    out = kNaN;
    return true;
  }
  if (!v.is_number()) return false;
  out = v.get<double>();
  return true;
}

}  // namespace

std::string build_mission(const MissionOptions& opt, const Frame& f, const PlanResult& r, Mission& out,
                          const std::string& what) {
  try {
    std::string e = validate_frame(f);
    if (!e.empty()) return what + ": " + e;
    if (!f.has_metres() || !f.has_geodetic)
      return what + " needs a scenario frame with a geodetic_origin (see README: Frames)";
    if (r.status != "ok" || r.waypoints.size() < 2)
      return what + ": the result has no path to export (status " + r.status + ")";
    if (!(finite(opt.cruise_speed_mps) && opt.cruise_speed_mps > 0.0 && finite(opt.hover_speed_mps) &&
          opt.hover_speed_mps > 0.0))
      return what + ": cruise and hover speeds must be finite numbers > 0";

    // From the cell waypoints, exactly as apply_frame() computes waypoints_m
    // and waypoints_geodetic, so the files and the result JSON agree.
    std::vector<Vec3> enu;
    std::vector<Vec3> lla;
    e = cells_to_enu(f, r.waypoints, enu);
    if (e.empty()) e = enu_to_geodetic(f, enu, lla);
    if (!e.empty()) return what + ": " + e;

    Mission m;
    m.home = lla.front();
    m.firmware_type = opt.firmware_type;
    m.vehicle_type = opt.vehicle_type;
    m.cruise_speed_mps = opt.cruise_speed_mps;
    m.hover_speed_mps = opt.hover_speed_mps;
    const bool amsl = opt.altitude == MissionAltitude::kAmsl;
    const int frame = amsl ? kMavFrameGlobal : kMavFrameGlobalRelativeAlt;
    auto item = [&](int command, const Vec3& p) {
      MissionItem it;
      it.command = command;
      it.frame = frame;
      it.params = {0.0, 0.0, 0.0, kNaN, p[0], p[1], amsl ? p[2] : p[2] - m.home[2]};
      return it;
    };
    if (opt.takeoff) m.items.push_back(item(kMavCmdNavTakeoff, lla.front()));
    for (std::size_t i = 1; i < lla.size(); ++i) m.items.push_back(item(kMavCmdNavWaypoint, lla[i]));
    if (opt.land) m.items.push_back(item(kMavCmdNavLand, lla.back()));
    out = std::move(m);
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string mission_to_qgc_plan(const Mission& m, std::string& out) {
  try {
    json items = json::array();
    int mode = kQgcAltitudeModeRelative;
    for (std::size_t i = 0; i < m.items.size(); ++i) {
      const MissionItem& it = m.items[i];
      std::string e = check_item_frame(it.frame, i + 1);
      if (!e.empty()) return e;
      mode = qgc_altitude_mode(it.frame);
      json params = json::array();
      for (double p : it.params) params.push_back(finite(p) ? jnum(p) : json(nullptr));
      // Keys as QGroundControl's SimpleMissionItem::save() writes them; the
      // "Altitude*" keys are what its editor shows and reloads.
      items.push_back(json{{"AMSLAltAboveTerrain", nullptr},
                           {"Altitude", jnum(it.params[6])},
                           {"AltitudeMode", qgc_altitude_mode(it.frame)},
                           {"autoContinue", it.autocontinue},
                           {"command", it.command},
                           {"doJumpId", static_cast<int>(i + 1)},
                           {"frame", it.frame},
                           {"params", std::move(params)},
                           {"type", "SimpleItem"}});
    }
    json plan = {
        {"fileType", "Plan"},
        {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
        {"groundStation", "QGroundControl"},
        {"mission",
         {{"cruiseSpeed", jnum(m.cruise_speed_mps)},
          {"firmwareType", m.firmware_type},
          {"globalPlanAltitudeMode", mode},
          {"hoverSpeed", jnum(m.hover_speed_mps)},
          {"items", std::move(items)},
          {"plannedHomePosition", {jnum(m.home[0]), jnum(m.home[1]), jnum(m.home[2])}},
          {"vehicleType", m.vehicle_type},
          {"version", 2}}},
        {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
        {"version", 1}};
    out = plan.dump(4) + "\n";
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string mission_to_wpl(const Mission& m, std::string& out) {
  try {
    std::string o = "QGC WPL 110\n";
    auto row = [&o](std::size_t index, int current, int frame, int command, const std::array<double, 7>& p,
                    bool autocontinue) {
      o += std::to_string(index) + "\t" + std::to_string(current) + "\t" + std::to_string(frame) + "\t" +
           std::to_string(command);
      for (double v : p) o += "\t" + (finite(v) ? num(v) : std::string("0"));
      o += std::string("\t") + (autocontinue ? "1" : "0") + "\n";
    };
    row(0, 1, kMavFrameGlobal, kMavCmdNavWaypoint, {0.0, 0.0, 0.0, 0.0, m.home[0], m.home[1], m.home[2]}, true);
    for (std::size_t i = 0; i < m.items.size(); ++i) {
      const MissionItem& it = m.items[i];
      std::string e = check_item_frame(it.frame, i + 1);
      if (!e.empty()) return e;
      row(i + 1, 0, it.frame, it.command, it.params, it.autocontinue);
    }
    out = std::move(o);
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string parse_qgc_plan(const std::string& text, Mission& out) {
  try {
    DuplicateKeys dup;
    json plan;
    try {
      plan = json::parse(text, [&dup](int d, json::parse_event_t ev, json& p) { return dup(d, ev, p); });
    } catch (const json::exception& ex) {  // parse_error (with line and column) or a number overflow
      return "plan: malformed JSON: " + without_tag(ex.what());
    }
    if (dup.found) return "plan: malformed JSON: a duplicate key";
    const json* ft = member(plan, "fileType");
    if (ft == nullptr || *ft != "Plan") return "plan: \"fileType\" is not \"Plan\"";
    int version = 0;
    if (!get_int(plan, "version", version) || version != 1) return "plan: \"version\" is not 1";
    const json* mj = member(plan, "mission");
    if (mj == nullptr || !mj->is_object()) return "plan: no \"mission\" object";
    const json& mo = *mj;
    Mission m;
    if (!get_int(mo, "version", version) || version != 2) return "plan: mission \"version\" is not 2";
    if (!get_int(mo, "firmwareType", m.firmware_type)) return "plan: mission \"firmwareType\" missing";
    if (!get_int(mo, "vehicleType", m.vehicle_type)) return "plan: mission \"vehicleType\" missing";
    if (!get_double(mo, "cruiseSpeed", m.cruise_speed_mps)) return "plan: mission \"cruiseSpeed\" missing";
    if (!get_double(mo, "hoverSpeed", m.hover_speed_mps)) return "plan: mission \"hoverSpeed\" missing";
    const json* home = member(mo, "plannedHomePosition");
    if (home == nullptr || !home->is_array() || home->size() != 3)
      return "plan: mission \"plannedHomePosition\" is not 3 numbers";
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(*home)[k].is_number()) return "plan: mission \"plannedHomePosition\" is not 3 numbers";
      m.home[k] = (*home)[k].get<double>();
    }
    const json* items = member(mo, "items");
    if (items == nullptr || !items->is_array()) return "plan: mission \"items\" is not an array";
    for (std::size_t i = 0; i < items->size(); ++i) {
      const json& j = (*items)[i];
      const std::string where = "plan: item " + std::to_string(i + 1) + ": ";
      const json* type = member(j, "type");
      if (type == nullptr || *type != "SimpleItem") return where + "\"type\" is not \"SimpleItem\"";
      MissionItem it;
      if (!get_int(j, "command", it.command)) return where + "\"command\" missing";
      if (!get_int(j, "frame", it.frame)) return where + "\"frame\" missing";
      const json* ac = member(j, "autoContinue");
      if (ac == nullptr || !ac->is_boolean()) return where + "\"autoContinue\" is not true or false";
      it.autocontinue = ac->get<bool>();
      int jump = 0;
      if (!get_int(j, "doJumpId", jump)) return where + "\"doJumpId\" missing";
      const json* params = member(j, "params");
      if (params == nullptr || !params->is_array() || params->size() != 7) return where + "\"params\" is not 7 values";
      for (std::size_t k = 0; k < 7; ++k)
        if (!to_param((*params)[k], it.params[k])) return where + "params[" + std::to_string(k) + "] is not a number";
      m.items.push_back(it);
    }
    out = std::move(m);
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string parse_wpl(const std::string& text, Mission& out) {
  try {
    std::vector<std::string> lines;
    {
      std::size_t from = 0;
      while (from < text.size()) {
        std::size_t nl = text.find('\n', from);
        if (nl == std::string::npos) nl = text.size();
        std::string line = text.substr(from, nl - from);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        from = nl + 1;
      }
    }
    if (lines.empty() || lines[0] != "QGC WPL 110") return "wpl: the first line is not \"QGC WPL 110\"";
    Mission m;
    bool have_home = false;
    std::size_t expected = 0;
    for (std::size_t n = 1; n < lines.size(); ++n) {
      if (lines[n].empty()) continue;
      const std::string where = "wpl: line " + std::to_string(n + 1) + ": ";
      const std::vector<std::string> fields = split_tabs(lines[n]);
      if (fields.size() != 12) return where + "has " + std::to_string(fields.size()) + " tab-separated fields, not 12";
      long ints[4] = {0, 0, 0, 0};
      for (std::size_t k = 0; k < 4; ++k)
        if (!parse_int(fields[k], ints[k])) return where + "field " + std::to_string(k + 1) + " is not an integer";
      long ac = 0;
      if (!parse_int(fields[11], ac) || (ac != 0 && ac != 1)) return where + "AUTOCONTINUE is not 0 or 1";
      if (ints[1] != 0 && ints[1] != 1) return where + "CURRENT WP is not 0 or 1";
      std::array<double, 7> p{};
      for (std::size_t k = 0; k < 7; ++k)
        if (!parse_double(fields[4 + k], p[k]))
          return where + "field " + std::to_string(5 + k) + " is not a finite number";
      if (ints[0] < 0 || static_cast<std::size_t>(ints[0]) != expected)
        return where + "INDEX " + fields[0] + " is not " + std::to_string(expected);
      ++expected;
      if (ints[2] < std::numeric_limits<int>::min() || ints[2] > std::numeric_limits<int>::max() ||
          ints[3] < std::numeric_limits<int>::min() || ints[3] > std::numeric_limits<int>::max())
        return where + "frame or command out of range";
      if (!have_home) {
        if (ints[2] != kMavFrameGlobal) return where + "the home row's frame is not 0 (MAV_FRAME_GLOBAL)";
        m.home = {p[4], p[5], p[6]};
        have_home = true;
        continue;
      }
      MissionItem it;
      it.frame = static_cast<int>(ints[2]);
      it.command = static_cast<int>(ints[3]);
      it.params = p;
      it.autocontinue = ac == 1;
      m.items.push_back(it);
    }
    if (!have_home) return "wpl: no home row (INDEX 0)";
    out = std::move(m);
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string mission_items_to_enu(const Frame& f, const Mission& m, std::vector<Vec3>& enu_m) {
  try {
    std::vector<Vec3> lla;
    lla.reserve(m.items.size());
    for (std::size_t i = 0; i < m.items.size(); ++i) {
      const MissionItem& it = m.items[i];
      std::string e = check_item_frame(it.frame, i + 1);
      if (!e.empty()) return e;
      const double alt = it.frame == kMavFrameGlobal ? it.params[6] : m.home[2] + it.params[6];
      lla.push_back({it.params[4], it.params[5], alt});
    }
    return geodetic_to_enu(f, lla, enu_m);
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string mission_files(const MissionOptions& opt, const Frame& f, const PlanResult& r,
                          std::vector<std::pair<std::string, std::string>>& files) {
  try {
    const bool plan = !opt.qgc_plan_path.empty();
    const bool wpl = !opt.wpl_path.empty();
    if (!plan && !wpl) return "";
    if (plan && wpl && opt.qgc_plan_path == opt.wpl_path) return "--qgc-plan and --wpl name the same file";
    Mission m;
    std::string e = build_mission(opt, f, r, m, plan ? "--qgc-plan" : "--wpl");
    if (!e.empty()) return e;
    std::string plan_text;
    std::string wpl_text;
    if (plan) e = mission_to_qgc_plan(m, plan_text);
    if (e.empty() && wpl) e = mission_to_wpl(m, wpl_text);
    if (!e.empty()) return e;
    if (plan) files.emplace_back(opt.qgc_plan_path, std::move(plan_text));
    if (wpl) files.emplace_back(opt.wpl_path, std::move(wpl_text));
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

std::string export_missions(const MissionOptions& opt, const Frame& f, const PlanResult& r) {
  std::vector<std::pair<std::string, std::string>> files;
  const std::string e = mission_files(opt, f, r, files);
  return e.empty() ? write_files_atomic(files) : e;
}

std::string load_mission_file(const std::string& path, Mission& out) {
  try {
    std::string text;
    std::string e = read_text_file(path, text);
    if (!e.empty()) return e;
    // Sniffed, not by extension: WPL files are named .txt, .waypoints, .mission ...
    e = text.compare(0, 7, "QGC WPL") == 0 ? parse_wpl(text, out) : parse_qgc_plan(text, out);
    return e.empty() ? e : path + ": " + e;
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

}  // namespace mpso_host
