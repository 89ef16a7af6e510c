#include "mpso_host/geodesy.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <GeographicLib/LocalCartesian.hpp>

namespace mpso_host {
namespace {

bool finite3(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

std::string fmt(double v) {
  char buf[32];
  (void)std::snprintf(buf, sizeof buf, "%.17g", v);  // 32 bytes hold any %.17g
  return buf;
}

std::string need_metres(const Frame& f) {
  std::string e = validate_frame(f);
  if (!e.empty()) return e;
  if (!f.has_metres()) return "the scenario has no frame (no cell_size): there are no metres";
  return "";
}

std::string need_geodetic(const Frame& f) {
  std::string e = need_metres(f);
  if (!e.empty()) return e;
  if (!f.has_geodetic) return "the scenario frame has no geodetic_origin";
  return "";
}

std::string check_lla(const Vec3& lla) {
  if (!finite3(lla)) return "a geodetic point is not finite";
  if (!(lla[0] >= -90.0 && lla[0] <= 90.0)) return "latitude " + fmt(lla[0]) + " is outside [-90, 90]";
  if (!(lla[1] >= -180.0 && lla[1] <= 180.0)) return "longitude " + fmt(lla[1]) + " is outside [-180, 180]";
  return "";
}

// The origin's AMSL altitude goes in as an ellipsoidal height: see the header.
GeographicLib::LocalCartesian make_local(const Frame& f) {
  return GeographicLib::LocalCartesian(f.origin_lat_deg, f.origin_lon_deg, f.origin_alt_m);
}

std::string failed(const std::exception& ex) { return std::string("geodesy failed: ") + ex.what(); }

// Every point of `from` through `convert(point, result)`, which returns ""
// or what is wrong with the point. All or nothing into `to`.
template <class Point, class Convert>
std::string each_point(const std::vector<Point>& from, std::vector<Vec3>& to, const Convert& convert) {
  try {
    std::vector<Vec3> out;
    out.reserve(from.size());
    for (const Point& p : from) {
      Vec3 q{};
      std::string e = convert(p, q);
      if (!e.empty()) return e;
      out.push_back(q);
    }
    to = std::move(out);
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

// Every point of `from` through `convert(lc, point, result)` on the frame's
// local Cartesian system; `convert` returns "" or what is wrong with the
// point. All or nothing into `to`.
template <class Convert>
std::string through_local(const Frame& f, const std::vector<Vec3>& from, std::vector<Vec3>& to,
                          const Convert& convert) {
  try {
    std::string e = need_geodetic(f);
    if (!e.empty()) return e;
    const GeographicLib::LocalCartesian lc = make_local(f);
    return each_point(from, to, [&lc, &convert](const Vec3& p, Vec3& q) { return convert(lc, p, q); });
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

// One point through the list form `convert(list, results)`.
template <class Convert>
std::string one_point(const Vec3& p, Vec3& result, const Convert& convert) {
  try {
    std::vector<Vec3> out;
    std::string e = convert(std::vector<Vec3>{p}, out);
    if (e.empty()) result = out[0];
    return e;
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

}  // namespace

std::string validate_frame(const Frame& f) {
  // has_metres() is cell_size > 0, so a NaN or negative size would silently
  // mean "no frame"; only an exact 0 is allowed to.
  if (f.cell_size != 0.0 && !(std::isfinite(f.cell_size) && f.cell_size > 0.0))
    return "frame cell_size " + fmt(f.cell_size) + " must be a finite number > 0";
  for (double o : f.map_offset_m)
    if (!std::isfinite(o)) return "frame map_offset_m is not finite";
  if (f.has_geodetic) {
    if (!f.has_metres()) return "the frame has a geodetic_origin but no cell_size";
    if (!(std::isfinite(f.origin_lat_deg) && f.origin_lat_deg >= -90.0 && f.origin_lat_deg <= 90.0))
      return "geodetic_origin latitude " + fmt(f.origin_lat_deg) + " is outside [-90, 90]";
    if (!(std::isfinite(f.origin_lon_deg) && f.origin_lon_deg >= -180.0 && f.origin_lon_deg <= 180.0))
      return "geodetic_origin longitude " + fmt(f.origin_lon_deg) + " is outside [-180, 180]";
    if (!std::isfinite(f.origin_alt_m)) return "geodetic_origin altitude is not finite";
  }
  return "";
}

namespace {

// The affine map between cells and metres, one axis at a time through
// `axis(k, value)`, with the checks both directions make: metres in the
// frame, a finite input (else `bad_input`), a finite result (else
// `overflow`).
template <class Axis>
std::string cells_and_metres(const Frame& f, const Vec3& in, Vec3& result, const char* bad_input, const char* overflow,
                             const Axis& axis) {
  std::string e = need_metres(f);
  if (!e.empty()) return e;
  if (!finite3(in)) return bad_input;
  Vec3 out{};
  for (std::size_t k = 0; k < 3; ++k) out[k] = axis(k, in[k]);
  if (!finite3(out)) return overflow;
  result = out;
  return "";
}

}  // namespace

std::string cells_to_enu(const Frame& f, const Vec3& cells, Vec3& enu_m) {
  return cells_and_metres(f, cells, enu_m, "a cell coordinate is not finite", "a point in metres overflows",
                          [&f](std::size_t k, double v) { return f.map_offset_m[k] + v * f.cell_size; });
}

std::string enu_to_cells(const Frame& f, const Vec3& enu_m, Vec3& cells) {
  return cells_and_metres(f, enu_m, cells, "a point in metres is not finite", "a point in cells overflows",
                          [&f](std::size_t k, double v) { return (v - f.map_offset_m[k]) / f.cell_size; });
}

std::string cells_to_enu(const Frame& f, const std::vector<std::array<float, 3>>& cells, std::vector<Vec3>& enu_m) {
  return each_point(cells, enu_m, [&f](const std::array<float, 3>& c, Vec3& m) {
    return cells_to_enu(f, Vec3{static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])}, m);
  });
}

std::string enu_to_geodetic(const Frame& f, const std::vector<Vec3>& enu_m, std::vector<Vec3>& lla) {
  return through_local(f, enu_m, lla, [](const GeographicLib::LocalCartesian& lc, const Vec3& p, Vec3& g) {
    if (!finite3(p)) return std::string("a point in metres is not finite");
    lc.Reverse(p[0], p[1], p[2], g[0], g[1], g[2]);
    if (!finite3(g)) return std::string("a point in metres has no geodetic position");
    return std::string();
  });
}

std::string geodetic_to_enu(const Frame& f, const std::vector<Vec3>& lla, std::vector<Vec3>& enu_m) {
  return through_local(f, lla, enu_m, [](const GeographicLib::LocalCartesian& lc, const Vec3& g, Vec3& p) {
    std::string e = check_lla(g);
    if (!e.empty()) return e;
    lc.Forward(g[0], g[1], g[2], p[0], p[1], p[2]);
    if (!finite3(p)) return std::string("a geodetic point has no position in metres");
    return std::string();
  });
}

std::string enu_to_geodetic(const Frame& f, const Vec3& enu_m, Vec3& lla) {
  return one_point(enu_m, lla, [&f](const std::vector<Vec3>& in, std::vector<Vec3>& out) {
    return enu_to_geodetic(f, in, out);
  });
}

std::string geodetic_to_enu(const Frame& f, const Vec3& lla, Vec3& enu_m) {
  return one_point(lla, enu_m, [&f](const std::vector<Vec3>& in, std::vector<Vec3>& out) {
    return geodetic_to_enu(f, in, out);
  });
}

std::string apply_frame(const Frame& f, PlanResult& r) {
  r.waypoints_m.clear();
  r.waypoints_geodetic.clear();
  r.has_waypoints_m = false;
  r.has_waypoints_geodetic = false;
  try {
    std::string e = validate_frame(f);
    if (!e.empty()) return e;
    if (!f.has_metres()) return "";
    std::vector<Vec3> m;
    std::vector<Vec3> g;
    e = cells_to_enu(f, r.waypoints, m);
    if (e.empty() && f.has_geodetic) e = enu_to_geodetic(f, m, g);
    if (!e.empty()) return e;
    r.waypoints_m = std::move(m);
    r.waypoints_geodetic = std::move(g);
    r.has_waypoints_m = true;
    r.has_waypoints_geodetic = f.has_geodetic;
    return "";
  } catch (const std::exception& ex) {
    return failed(ex);
  }
}

}  // namespace mpso_host
