// The result object (result.hpp has the layout): built as an ordered
// nlohmann::json and printed on one line with ", " and ": " between items, the
// form every reader of mpso-plan --json has seen since issue 2. Strings,
// integers and null are nlohmann's text; floating-point numbers are printed
// here in nlohmann's notation (4.0, 0.25, 1.5e+22) but with truly shortest
// digits: nlohmann's Grisu2 is not always shortest (it prints the double
// nearest to 1.5072352e+22 as 1.5072352000000001e+22), and result.hpp
// promises the shortest text.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "mpso_host/result.hpp"

namespace mpso_host {
namespace {

using ojson = nlohmann::ordered_json;

// v = 0.digits * 10^point, digits without trailing zeros.
struct Decimal {
  bool negative = false;
  std::string digits;
  int point = 0;
};

// The shortest decimal that reads back to v (as_float: to float(v)). printf
// rounds correctly, so the first precision that reads back is the shortest
// correctly rounded one (which is the shortest of all but, rarely, right at a
// power of two, where the rounding interval is lopsided: one digit more then).
// A value with an exact decimal of at most 15 digits (every lattice value) is
// printed as exactly that.
Decimal shortest(double v, bool as_float) {
  char buf[48];
  const int most = as_float ? 9 : 17;
  for (int p = 1; p <= most; ++p) {
    (void)std::snprintf(buf, sizeof buf, "%.*e", p - 1, v);  // 48 bytes hold any %.16e
    const bool back = as_float ? std::strtof(buf, nullptr) == static_cast<float>(v) : std::strtod(buf, nullptr) == v;
    if (back) break;
  }
  Decimal d;
  const char* c = buf;
  if (*c == '-') {
    d.negative = true;
    ++c;
  }
  for (; *c != 'e' && *c != '\0'; ++c) {
    if (*c >= '0' && *c <= '9') d.digits += *c;
  }
  d.point = (*c == 'e' ? static_cast<int>(std::strtol(c + 1, nullptr, 10)) : 0) + 1;
  const std::size_t last = d.digits.find_last_not_of('0');
  d.digits.erase(last == std::string::npos ? 1 : last + 1);
  return d;
}

// nlohmann's notation (printf's %g, fixed point from 1e-4 to below 1e15);
// whole numbers get ".0" only when `fraction` is set.
std::string notation(const Decimal& d, bool fraction) {
  const std::string sign = d.negative ? "-" : "";
  const int k = static_cast<int>(d.digits.size());
  const int n = d.point;
  if (d.digits == "0") return sign + (fraction ? "0.0" : "0");
  if (k <= n && n <= 15) {
    return sign + d.digits + std::string(static_cast<std::size_t>(n - k), '0') + (fraction ? ".0" : "");
  }
  if (0 < n && n <= 15) {
    return sign + d.digits.substr(0, static_cast<std::size_t>(n)) + "." + d.digits.substr(static_cast<std::size_t>(n));
  }
  if (-4 < n && n <= 0) return sign + "0." + std::string(static_cast<std::size_t>(-n), '0') + d.digits;
  const int e = n - 1;
  const std::string exponent = std::to_string(e < 0 ? -e : e);
  return sign + d.digits.substr(0, 1) + (k > 1 ? "." + d.digits.substr(1) : "") + "e" + (e < 0 ? "-" : "+") +
         (exponent.size() < 2 ? "0" : "") + exponent;
}

// Whole numbers as JSON integers ("2", not "2.0"), the rest as doubles.
ojson number(double d) {
  if (d == std::floor(d) && std::fabs(d) < 9007199254740992.0) return ojson(static_cast<std::int64_t>(d));
  return ojson(d);
}

// The double nearest to the shortest decimal that reads back to `v` as a
// float: printed shortest, that double is exactly this decimal (a decimal of
// at most 9 significant digits is the shortest text of its nearest double).
ojson float_value(float v) {
  if (!std::isfinite(v)) return ojson(nullptr);
  const std::string text = notation(shortest(static_cast<double>(v), true), false);
  return number(std::strtod(text.c_str(), nullptr));
}

// A float as the double it is: its shortest round-trip text is its exact
// value whenever that has at most 15 significant digits (every lattice value
// of a grid up to 2^24 / 256 cells does).
ojson lattice_value(float v) { return std::isfinite(v) ? number(static_cast<double>(v)) : ojson(nullptr); }

// To 1 us: timings are measurements, their last digits noise.
ojson milliseconds(double ms) { return ojson(std::round(ms * 1000.0) / 1000.0); }

// Points as arrays of their coordinates, each written by `value`.
template <class Point, class Value>
ojson point_array(const std::vector<Point>& pts, const Value& value) {
  ojson list = ojson::array();
  for (const Point& p : pts) {
    ojson q = ojson::array();
    for (const auto c : p) q.push_back(value(c));
    list.push_back(q);
  }
  return list;
}

ojson lattice_points(const std::vector<std::array<float, 3>>& pts) { return point_array(pts, lattice_value); }

ojson point_list(const std::vector<std::array<double, 3>>& pts) {
  return point_array(pts, [](double c) { return ojson(c); });
}

// Scalars as nlohmann prints them; containers on one line with spaces.
// Recursive over the result's fixed depth of three levels.
void write(const ojson& v, std::string& o) {  // NOLINT(misc-no-recursion): depth fixed by result.hpp's layout
  if (v.is_object()) {
    o += '{';
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) o += ", ";
      first = false;
      o += ojson(it.key()).dump(-1, ' ', false, ojson::error_handler_t::replace);
      o += ": ";
      write(it.value(), o);
    }
    o += '}';
  } else if (v.is_array()) {
    o += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i != 0) o += ", ";
      write(v[i], o);
    }
    o += ']';
  } else if (v.is_number_float() && std::isfinite(v.get<double>())) {
    o += notation(shortest(v.get<double>(), false), true);
  } else {
    o += v.dump(-1, ' ', false, ojson::error_handler_t::replace);
  }
}

}  // namespace

std::string format_float(float v) {
  std::string o;
  write(float_value(v), o);
  return o;
}

std::string format_lattice(float v) {
  std::string o;
  write(lattice_value(v), o);
  return o;
}

std::string format_double(double v) {
  std::string o;
  write(ojson(v), o);  // null for NaN or infinities, which apply_frame never produces
  return o;
}

std::string result_to_json(const PlanResult& r) {
  const bool has_path = r.status == "ok" && !r.waypoints.empty();
  ojson j;
  j["schema"] = kResultSchema;
  j["status"] = r.status;
  j["length"] = has_path ? float_value(r.length) : ojson(nullptr);
  j["waypoints"] = has_path ? lattice_points(r.waypoints) : ojson::array();
  const std::vector<std::array<double, 3>> none;
  if (r.has_waypoints_m) j["waypoints_m"] = point_list(has_path ? r.waypoints_m : none);
  if (r.has_waypoints_geodetic) j["waypoints_geodetic"] = point_list(has_path ? r.waypoints_geodetic : none);
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["seed"] = r.seed;
  j["stop_reason"] = r.stop_reason;
  j["preset"] = r.preset;
  j["particles"] = r.particles;
  j["waypoint_count"] = r.waypoint_count;
  j["grid"] = ojson::array({r.grid[0], r.grid[1], r.grid[2]});
  ojson limits = ojson::object();
  const char* const names[3] = {"max_climb_deg", "max_descent_deg", "max_turn_deg"};
  for (int k = 0; k < 3; ++k) limits[names[k]] = r.limits_deg[k] > 0.0F ? float_value(r.limits_deg[k]) : ojson(nullptr);
  limits["min_turn_radius"] = r.min_turn_radius > 0.0F ? float_value(r.min_turn_radius) : ojson(nullptr);
  j["limits"] = limits;
  j["tightest_turn_radius"] =
      r.tightest_radius >= 0.0 ? float_value(static_cast<float>(r.tightest_radius)) : ojson(nullptr);
  if (r.has_replans) {
    ojson replans = ojson::array();
    for (const ReplanRecord& rp : r.replans) {
      const bool ok = rp.status == "ok" && !rp.waypoints.empty();
      ojson o = ojson::object();
      o["at"] = number(rp.at);
      o["from"] = ojson::array({rp.from[0], rp.from[1], rp.from[2]});
      o["status"] = rp.status;
      o["stop_reason"] = rp.stop_reason;
      o["kind"] = rp.kind;
      o["length"] = ok ? float_value(rp.length) : ojson(nullptr);
      o["waypoints"] = ok ? lattice_points(rp.waypoints) : ojson::array();
      o["evaluations"] = rp.evaluations;
      o["time_ms"] = milliseconds(rp.time_ms);
      replans.push_back(o);
    }
    j["replans"] = replans;
  }
  ojson timings = ojson::object();
  timings["plan_ms"] = milliseconds(r.plan_ms);
  timings["reach_ms"] = milliseconds(r.reach_ms);
  j["timings"] = timings;
  std::string o;
  write(j, o);
  return o + "\n";
}

}  // namespace mpso_host
