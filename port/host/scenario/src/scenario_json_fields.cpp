#include "scenario_json_fields.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace mpso_host::scenario_json {
namespace {

using nlohmann::json;

// nlohmann's type_name() for the same value, so that messages stay as they were.
const char* type_name(Kind k) {
  switch (k) {
    case Kind::kNull: return "null";
    case Kind::kBoolean: return "boolean";
    case Kind::kInteger:
    case Kind::kUnsigned:
    case Kind::kFloat: return "number";
    case Kind::kString: return "string";
    case Kind::kArray: return "array";
    case Kind::kObject: return "object";
    case Kind::kNone: break;
  }
  return "discarded";
}

bool is_number(const Scalar& v) { return v.kind == Kind::kInteger || v.kind == Kind::kUnsigned || v.kind == Kind::kFloat; }

double as_double(const Scalar& v) {
  if (v.kind == Kind::kInteger) return static_cast<double>(v.i);
  if (v.kind == Kind::kUnsigned) return static_cast<double>(v.u);
  return v.d;
}

std::string where(const std::string& path) { return path.empty() ? "scenario" : path; }

std::string fmt(const int v[3]) {
  return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + "]";
}

std::string box_path(std::size_t i) { return "obstacles[" + std::to_string(i) + "]"; }

// Any finite JSON number, integer or not (metres and degrees may be written as 2 or 2.0).
std::string read_number(const Scalar& v, const std::string& path, double& out) {
  if (!is_number(v)) return path + ": expected a number, got " + std::string(type_name(v.kind));
  const double x = as_double(v);
  if (!std::isfinite(x)) return path + ": expected a finite number";
  out = x;
  return {};
}

}  // namespace

std::string number_text(double v) { return json(v).dump(); }

std::string read_int(const Scalar& v, const std::string& path, long long lo, long long hi, int& out) {
  if (v.kind != Kind::kInteger && v.kind != Kind::kUnsigned) {
    return where(path) + ": expected an integer, got " + type_name(v.kind);
  }
  long long x = 0;
  if (v.kind == Kind::kUnsigned) {
    if (v.u > static_cast<std::uint64_t>(hi)) return where(path) + ": " + std::to_string(v.u) + " is out of range";
    x = static_cast<long long>(v.u);
  } else {
    x = v.i;
  }
  if (x < lo || x > hi) {
    return where(path) + ": " + std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]";
  }
  out = static_cast<int>(x);
  return {};
}

std::string read_triple(const Triple& v, const std::string& path, int out[3]) {
  if (v.kind != Kind::kArray || v.size != 3) return where(path) + ": expected an array of 3 integers";
  for (std::size_t i = 0; i < 3; ++i) {
    std::string e = read_int(v.e[i], path + "[" + std::to_string(i) + "]", INT32_MIN, INT32_MAX, out[i]);
    if (!e.empty()) return e;
  }
  return {};
}

bool quick_triple(const Triple& v, int out[3]) {
  if (v.kind != Kind::kArray || v.size != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const Scalar& c = v.e[i];
    if (c.kind == Kind::kUnsigned && c.u <= static_cast<std::uint64_t>(INT32_MAX)) {
      out[i] = static_cast<int>(c.u);
    } else if (c.kind == Kind::kInteger && c.i >= INT32_MIN && c.i <= INT32_MAX) {
      out[i] = static_cast<int>(c.i);
    } else {
      return false;
    }
  }
  return true;
}

std::string cell_outside(const mpso::Cell& c, const std::string& path, const int extent[3]) {
  const int v[3] = {c.x, c.y, c.z};
  for (int a = 0; a < 3; ++a) {
    if (v[a] < 0 || v[a] >= extent[a]) return path + " " + fmt(v) + " is outside the grid " + fmt(extent);
  }
  return {};
}

std::string read_cell(const Triple& v, const std::string& path, const int extent[3], mpso::Cell& out) {
  int c[3] = {0, 0, 0};
  std::string e = read_triple(v, path, c);
  if (!e.empty()) return e;
  const mpso::Cell cell{c[0], c[1], c[2]};
  if (!(e = cell_outside(cell, path, extent)).empty()) return e;
  out = cell;
  return {};
}

std::string quoted(const std::string& key) { return json(key).dump(-1, ' ', false, json::error_handler_t::replace); }

std::string check_keys(const Keys& k, const std::string& path, const char* const* names,
                       const std::vector<int>& required_sorted) {
  if (k.unknown) return where(path) + ": unknown key " + quoted(k.first_unknown);
  const auto missing = std::find_if(required_sorted.begin(), required_sorted.end(), [&k](int i) {
    return (k.present & (1U << static_cast<unsigned>(i))) == 0U;
  });
  if (missing != required_sorted.end()) return where(path) + ": missing key \"" + names[*missing] + "\"";
  return {};
}

std::string box_shape(const Box& v, std::size_t index, mpso::CellBox& out) {
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (v.kind == Kind::kObject && !v.keys.unknown && v.keys.present == 3U && quick_triple(v.min, lo) &&
      quick_triple(v.max, hi)) {
    out = mpso::CellBox{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
    return {};
  }
  const std::string path = box_path(index);
  if (v.kind != Kind::kObject) return path + ": expected an object {\"min\": [x,y,z], \"max\": [x,y,z]}";
  std::string e = check_keys(v.keys, path, kBoxKeys, {1, 0});
  if (!e.empty()) return e;
  if (!(e = read_triple(v.min, path + ".min", lo)).empty()) return e;
  if (!(e = read_triple(v.max, path + ".max", hi)).empty()) return e;
  out = mpso::CellBox{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  return {};
}

// What does: per axis, inverted first, then outside the grid.
std::string box_range(const mpso::CellBox& b, std::size_t index, const int extent[3]) {
  const int lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
  for (int a = 0; a < 3; ++a) {
    if (lo[a] > hi[a]) {
      return box_path(index) + ": min " + fmt(lo) + " is above max " + fmt(hi) + " (boxes are inclusive)";
    }
    if (lo[a] < 0 || hi[a] >= extent[a]) {
      return box_path(index) + ": box " + fmt(lo) + ".." + fmt(hi) + " is outside the grid " + fmt(extent);
    }
  }
  return {};
}

std::string read_frame(const FrameValue& v, Frame& out) {
  if (v.kind != Kind::kObject) {
    return "frame: expected an object {\"cell_size\": metres, \"geodetic_origin\": [latitude, longitude, altitude]}";
  }
  std::string e = check_keys(v.keys, "frame", kFrameKeys, {0});
  if (!e.empty()) return e;
  Frame f;
  if (!(e = read_number(v.cell_size, "frame.cell_size", f.cell_size)).empty()) return e;
  if (!(f.cell_size > 0.0)) {
    return "frame.cell_size: expected a positive number of metres, got " + number_text(f.cell_size);
  }
  if ((v.keys.present & 2U) != 0U) {
    const Triple& g = v.origin;
    if (g.kind != Kind::kArray || g.size != 3) {
      return "frame.geodetic_origin: expected [latitude, longitude, altitude] (degrees, degrees, metres)";
    }
    double lla[3] = {0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(e = read_number(g.e[i], "frame.geodetic_origin[" + std::to_string(i) + "]", lla[i])).empty()) return e;
    }
    if (lla[0] < -90.0 || lla[0] > 90.0) {
      return "frame.geodetic_origin[0]: latitude " + number_text(lla[0]) + " is outside [-90, 90]";
    }
    if (lla[1] < -180.0 || lla[1] > 180.0) {
      return "frame.geodetic_origin[1]: longitude " + number_text(lla[1]) + " is outside [-180, 180]";
    }
    f.has_geodetic = true;
    f.origin_lat_deg = lla[0];
    f.origin_lon_deg = lla[1];
    f.origin_alt_m = lla[2];
  }
  out = f;
  return {};
}

}  // namespace mpso_host::scenario_json
