// Writes the result object by hand: the key order and the float format are
// part of the interface, and a JSON library would print floats its own way.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "mpso_host/result.hpp"

namespace mpso_host {

std::string format_float(float v) {
  char buf[32];
  if (std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v)) < 0) return "nan";  // cannot happen for 32 bytes
  return buf;
}

std::string result_to_json(const PlanResult& r) {
  const bool has_path = r.status == "ok" && !r.waypoints.empty();
  std::string o = "{\"status\": " + nlohmann::json(r.status).dump();
  o += ", \"length\": " + (has_path ? format_float(r.length) : std::string("null"));
  o += ", \"waypoints\": [";
  if (has_path) {
    for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
      const auto& p = r.waypoints[i];
      if (i != 0) o += ", ";
      o += "[" + format_float(p[0]) + ", " + format_float(p[1]) + ", " + format_float(p[2]) + "]";
    }
  }
  o += "], \"iterations\": " + std::to_string(r.iterations);
  o += ", \"evaluations\": " + std::to_string(r.evaluations);
  o += ", \"seed\": " + std::to_string(r.seed) + "}\n";
  return o;
}

}  // namespace mpso_host
