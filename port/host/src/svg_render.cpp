// SVG picture of a planning run.
//
// The 3D view draws only exposed voxel faces, which makes the painter's order
// exact instead of heuristic: with an orthographic camera whose direction has
// sign s_a on each axis, a closed cube A can hide cube B only if s_a (A_a - B_a)
// >= 0 on every axis, so drawing cells by increasing sum of s_a * c_a never
// paints a hidden face over a visible one. The path is cut at every cell
// boundary and each piece is sorted with the cell it lies in (a free cell, so
// the same argument holds). Coplanar faces are drawn without outlines and the
// outline is drawn only on the boundary of each planar region, so merged boxes
// look like boxes, not like stacks of cubes.
//
// On a map much larger than the path the views draw a window: the path's
// bounding box grown by a margin. Only cells inside it are rasterised, so
// nothing outside is drawn and the argument above holds on the subset as it
// is; an obstacle cut by the window shows its cut face, as a cutaway should.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mpso_host/flight_profile.hpp"
#include "mpso_host/svg.hpp"
#include "visible_text.hpp"

namespace mpso_host {
namespace {

using P3 = std::array<double, 3>;

constexpr double kWidth = 1500.0;
constexpr double kHeight = 1276.0;
constexpr double kPi = 3.14159265358979323846;
// Worlds above this many cells, or with more exposed faces, get a height map.
constexpr std::size_t kMaxVoxelCells = std::size_t{256} * 256U * 256U;
constexpr std::size_t kMaxFaces = 120000U;
// Zoom when the path's neighbourhood is at most this share of the map's volume.
constexpr double kZoomShare = 0.25;

std::string num(double v, int decimals = 1) {
  char buf[48];
  if (std::snprintf(buf, sizeof buf, "%.*f", decimals, v) < 0) return "0";
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// Every text of the picture: visible() first, since XML 1.0 forbids most
// control characters even as references (a scenario name may hold any).
std::string esc(const std::string& raw) {
  const std::string t = visible(raw);
  std::string o;
  for (const char c : t) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// Tick step of the form {1, 2, 5} * 10^k giving about `target` ticks over `span`.
double nice_step(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

// Decimals that show a tick step exactly (0.25 needs 2, 5 needs 0).
int step_decimals(double step) {
  int d = 0;
  while (d < 4 && std::fabs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

// Multiples of `step` in [from, to] (an integer counter: no drifting float loop).
std::vector<double> ticks(double from, double to, double step) {
  std::vector<double> out;
  const double first = std::ceil(from / step - 1e-9);
  for (long i = 0; i < 1000; ++i) {
    const double g = (first + static_cast<double>(i)) * step;
    if (g > to + 1e-9 * std::max(1.0, std::fabs(to))) break;
    out.push_back(g);
  }
  return out;
}

std::string text(double x, double y, const std::string& t, const std::string& cls, const char* anchor = "start") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" class=\"" + cls + "\" text-anchor=\"" + anchor + "\">" +
         esc(t) + "</text>\n";
}

std::string line(double x0, double y0, double x1, double y1, const std::string& cls) {
  return "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
         "\" class=\"" + cls + "\"/>\n";
}

struct Rect {
  double x, y, w, h;
};

std::string rect(const Rect& r, const std::string& attrs) {
  return "<rect x=\"" + num(r.x) + "\" y=\"" + num(r.y) + "\" width=\"" + num(r.w) + "\" height=\"" + num(r.h) +
         "\" " + attrs + "/>\n";
}

// --- what is drawn ------------------------------------------------------------

// Inclusive cell ranges per axis: the part of the world the 3D and top views draw.
struct Window {
  int lo[3] = {0, 0, 0};
  int hi[3] = {0, 0, 0};
  int n(int a) const { return hi[a] - lo[a] + 1; }
  bool contains(int x, int y, int z) const {
    return x >= lo[0] && y >= lo[1] && z >= lo[2] && x <= hi[0] && y <= hi[1] && z <= hi[2];
  }
  std::size_t cells() const {
    return static_cast<std::size_t>(n(0)) * static_cast<std::size_t>(n(1)) * static_cast<std::size_t>(n(2));
  }
};

Window whole_map(const Scenario& s) {
  Window w;
  for (int a = 0; a < 3; ++a) w.hi[a] = s.extent[a] - 1;
  return w;
}

// The path's neighbourhood: the bounding box of the waypoints, start and goal,
// grown on every axis by max(8 cells, half the box's largest side) so the
// obstacles the path avoids stay in view, clipped to the map. The whole map
// when that is not much smaller than the map: zooming a path that crosses the
// world would only cut its context away.
Window path_window(const Scenario& s, const PlanResult& r, bool& zoomed) {
  const Window all = whole_map(s);
  zoomed = false;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const auto take = [&lo, &hi](double x, double y, double z) {
    const double p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  };
  for (const auto& w : r.waypoints) {
    take(static_cast<double>(w[0]), static_cast<double>(w[1]), static_cast<double>(w[2]));
  }
  for (const mpso::Cell& c : {s.start, s.goal}) {
    if (c != kNoCell) take(c.x, c.y, c.z);
  }
  if (lo[0] > hi[0]) return all;
  const double side = std::max(hi[0] - lo[0], std::max(hi[1] - lo[1], hi[2] - lo[2]));
  const double margin = std::max(8.0, 0.5 * side);
  Window w;
  for (int a = 0; a < 3; ++a) {
    // Cell c covers [c - 0.5, c + 0.5].
    w.lo[a] = std::max(all.lo[a], static_cast<int>(std::floor(lo[a] - margin + 0.5)));
    w.hi[a] = std::min(all.hi[a], static_cast<int>(std::ceil(hi[a] + margin - 0.5)));
    if (w.lo[a] > w.hi[a]) return all;
  }
  if (static_cast<double>(w.cells()) > kZoomShare * static_cast<double>(all.cells())) return all;
  zoomed = true;
  return w;
}

// Occupancy of the window, independent of any compiled grid capacity;
// coordinates are the map's.
struct Voxels {
  Window win;
  std::vector<std::uint8_t> occ;
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z - win.lo[2]) * static_cast<std::size_t>(win.n(1)) +
            static_cast<std::size_t>(y - win.lo[1])) *
               static_cast<std::size_t>(win.n(0)) +
           static_cast<std::size_t>(x - win.lo[0]);
  }
  bool at(int x, int y, int z) const { return win.contains(x, y, z) && occ[index(x, y, z)] != 0U; }
};

Voxels rasterize(const Scenario& s, const Window& w) {
  Voxels v;
  v.win = w;
  v.occ.assign(w.cells(), 0U);
  for (const auto& b : s.boxes) {
    const int x0 = std::max(b.min.x, w.lo[0]), x1 = std::min(b.max.x, w.hi[0]);
    const int y0 = std::max(b.min.y, w.lo[1]), y1 = std::min(b.max.y, w.hi[1]);
    const int z0 = std::max(b.min.z, w.lo[2]), z1 = std::min(b.max.z, w.hi[2]);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) v.occ[v.index(x, y, z)] = 1U;
  }
  for (const auto& c : s.cells) {
    if (w.contains(c.x, c.y, c.z)) v.occ[v.index(c.x, c.y, c.z)] = 1U;
  }
  return v;
}

// Column heights inside a window (top occupied z + 1 - window bottom, 0 when
// free), downsampled by `block` cells per side taking the maximum, so a huge
// map stays a readable file. Columns are counted from the window's corner.
struct HeightMap {
  int nx = 0, ny = 0, block = 1;
  std::vector<int> h;
  int at(int x, int y) const { return h[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x)]; }
};

HeightMap height_map(const Scenario& s, const Window& w, int block) {
  HeightMap m;
  m.block = block;
  m.nx = (w.n(0) + block - 1) / block;
  m.ny = (w.n(1) + block - 1) / block;
  m.h.assign(static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny), 0);
  const auto raise = [&m, &w](int x, int y, int top) {
    const std::size_t i = static_cast<std::size_t>((y - w.lo[1]) / m.block) * static_cast<std::size_t>(m.nx) +
                          static_cast<std::size_t>((x - w.lo[0]) / m.block);
    if (m.h[i] < top) m.h[i] = top;
  };
  for (const auto& b : s.boxes) {
    if (b.max.z < w.lo[2] || b.min.z > w.hi[2]) continue;
    const int top = std::min(b.max.z, w.hi[2]) + 1 - w.lo[2];
    for (int y = std::max(b.min.y, w.lo[1]); y <= std::min(b.max.y, w.hi[1]); ++y)
      for (int x = std::max(b.min.x, w.lo[0]); x <= std::min(b.max.x, w.hi[0]); ++x) raise(x, y, top);
  }
  for (const auto& c : s.cells) {
    if (w.contains(c.x, c.y, c.z)) raise(c.x, c.y, c.z + 1 - w.lo[2]);
  }
  return m;
}

// Height ramp: pale blue-grey for low obstacles to dark slate for the highest.
std::string ramp(double f) {
  f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
  const double lo[3] = {200.0, 212.0, 226.0}, hi[3] = {47.0, 64.0, 90.0};
  char buf[16];
  if (std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(lo[0] + (hi[0] - lo[0]) * f),
                    static_cast<int>(lo[1] + (hi[1] - lo[1]) * f), static_cast<int>(lo[2] + (hi[2] - lo[2]) * f)) < 0) {
    return "#888888";
  }
  return buf;
}

// Panel frame with a caption above it.
std::string panel(const Rect& r, const std::string& caption) {
  return rect(r, "class=\"panel\"") + text(r.x + 12.0, r.y + 24.0, caption, "cap");
}

std::string range_text(const Window& w) {
  std::string o;
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    o += std::string(a == 0 ? "" : ", ") + axis[a] + " " + std::to_string(w.lo[a]) + "\u2013" + std::to_string(w.hi[a]);
  }
  return o;
}

// --- the 3D view ------------------------------------------------------------

struct Camera {
  P3 dir{};    // towards the viewer
  P3 right{};  // screen x
  P3 up{};     // screen -y
  int sign[3] = {1, 1, 1};
  double scale = 1.0, ox = 0.0, oy = 0.0;

  Camera(double azimuth_deg, double elevation_deg) {
    const double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
    dir = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const double rn = std::hypot(dir[0], dir[1]);
    right = {-dir[1] / rn, dir[0] / rn, 0.0};
    up = {dir[1] * right[2] - dir[2] * right[1], dir[2] * right[0] - dir[0] * right[2],
          dir[0] * right[1] - dir[1] * right[0]};
    for (int a = 0; a < 3; ++a) sign[a] = dir[static_cast<std::size_t>(a)] > 0.0 ? 1 : -1;
  }
  double raw_x(const P3& p) const { return p[0] * right[0] + p[1] * right[1] + p[2] * right[2]; }
  double raw_y(const P3& p) const { return -(p[0] * up[0] + p[1] * up[1] + p[2] * up[2]); }
  double sx(const P3& p) const { return ox + scale * raw_x(p); }
  double sy(const P3& p) const { return oy + scale * raw_y(p); }
  std::string pt(const P3& p) const { return num(sx(p)) + " " + num(sy(p)); }

  // Scale and offset so that the whole window volume fits the rectangle.
  void fit(const Window& w, const Rect& r) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int k = 0; k < 8; ++k) {
      const P3 c = {(k & 1) ? w.hi[0] + 0.5 : w.lo[0] - 0.5, (k & 2) ? w.hi[1] + 0.5 : w.lo[1] - 0.5,
                    (k & 4) ? w.hi[2] + 0.5 : w.lo[2] - 0.5};
      x0 = std::min(x0, raw_x(c));
      x1 = std::max(x1, raw_x(c));
      y0 = std::min(y0, raw_y(c));
      y1 = std::max(y1, raw_y(c));
    }
    scale = std::min(r.w / (x1 - x0), r.h / (y1 - y0));
    ox = r.x + (r.w - scale * (x1 - x0)) / 2.0 - scale * x0;
    oy = r.y + (r.h - scale * (y1 - y0)) / 2.0 - scale * y0;
  }
};

// One drawable, sorted by the depth key of the cell it belongs to. Faces and
// edges hold path data only: cells of equal key can never hide one another
// (the condition above forces them to be the same cell), so within one key
// all faces of a class, then all edges, go into one path element each.
enum class Kind { kFaceX, kFaceY, kFaceZ, kEdge, kOther };

struct Item {
  long key;
  Kind kind;
  std::string svg;
};

// Exposed faces of the window's cells (at most three per cell face the camera).
std::size_t count_faces(const Voxels& v, const Camera& cam, std::size_t stop_above) {
  std::size_t faces = 0;
  const Window& w = v.win;
  for (int z = w.lo[2]; z <= w.hi[2] && faces <= stop_above; ++z)
    for (int y = w.lo[1]; y <= w.hi[1]; ++y)
      for (int x = w.lo[0]; x <= w.hi[0]; ++x) {
        if (!v.at(x, y, z)) continue;
        faces += v.at(x + cam.sign[0], y, z) ? 0U : 1U;
        faces += v.at(x, y + cam.sign[1], z) ? 0U : 1U;
        faces += v.at(x, y, z + cam.sign[2]) ? 0U : 1U;
      }
  return faces;
}

// A face on screen, in tenths of a pixel: the file's resolution, so that
// relative moves add up to exactly the corners an absolute path would have.
struct Face {
  long key;
  int axis;
  long x[4], y[4];
  unsigned outline;  // bit k: draw edge k, from corner k to corner k + 1
};

std::vector<Face> exposed_faces(const Voxels& v, const Camera& cam) {
  std::vector<Face> out;
  const Window& w = v.win;
  for (int z = w.lo[2]; z <= w.hi[2]; ++z)
    for (int y = w.lo[1]; y <= w.hi[1]; ++y)
      for (int x = w.lo[0]; x <= w.hi[0]; ++x) {
        if (!v.at(x, y, z)) continue;
        const int c[3] = {x, y, z};
        const long key = static_cast<long>(cam.sign[0]) * x + static_cast<long>(cam.sign[1]) * y +
                         static_cast<long>(cam.sign[2]) * z;
        for (int a = 0; a < 3; ++a) {
          int n[3] = {x, y, z};
          n[a] += cam.sign[a];
          if (v.at(n[0], n[1], n[2])) continue;  // hidden behind its neighbour
          const int b = (a + 1) % 3, d = (a + 2) % 3;
          // Corners of the face, going round: (b,d) = (-,-), (+,-), (+,+), (-,+).
          Face f{key, a, {}, {}, 0U};
          const double sb[4] = {-0.5, 0.5, 0.5, -0.5}, sd[4] = {-0.5, -0.5, 0.5, 0.5};
          for (int k = 0; k < 4; ++k) {
            P3 p = {static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
            p[static_cast<std::size_t>(a)] += 0.5 * cam.sign[a];
            p[static_cast<std::size_t>(b)] += sb[k];
            p[static_cast<std::size_t>(d)] += sd[k];
            f.x[k] = std::lround(cam.sx(p) * 10.0);
            f.y[k] = std::lround(cam.sy(p) * 10.0);
          }
          // Edge k joins corners k and k+1; its coplanar neighbour lies across it.
          const int across_axis[4] = {d, b, d, b};
          const int across_dir[4] = {-1, 1, 1, -1};
          for (int k = 0; k < 4; ++k) {
            int m[3] = {c[0], c[1], c[2]};
            m[across_axis[k]] += across_dir[k];
            int mf[3] = {m[0], m[1], m[2]};
            mf[a] += cam.sign[a];
            const bool continues = v.at(m[0], m[1], m[2]) && !v.at(mf[0], mf[1], mf[2]);
            if (!continues) f.outline |= 1U << k;
          }
          out.push_back(f);
        }
      }
  return out;
}

// Drops what later faces cover completely: the faces are painted in order
// into a buffer of half-pixel samples, a face that keeps no sample is left
// out, and so is an edge whose face owns no sample just inside it. Dense maps
// hide much of their surface behind itself, and the file shrinks by that much
// while the picture stays the same (to the half pixel).
void cull_hidden(std::vector<Face>& faces) {
  if (faces.empty()) return;
  constexpr long kSample = 5;  // tenths of a pixel per sample
  long x0 = faces[0].x[0], x1 = x0, y0 = faces[0].y[0], y1 = y0;
  for (const Face& f : faces)
    for (int k = 0; k < 4; ++k) {
      x0 = std::min(x0, f.x[k]);
      x1 = std::max(x1, f.x[k]);
      y0 = std::min(y0, f.y[k]);
      y1 = std::max(y1, f.y[k]);
    }
  const long nx = (x1 - x0) / kSample + 2, ny = (y1 - y0) / kSample + 2;
  std::vector<std::int32_t> owner(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -1);
  const auto cell = [&](double px, double py) -> std::int32_t* {
    const auto i = static_cast<long>(std::floor((px - static_cast<double>(x0)) / kSample));
    const auto j = static_cast<long>(std::floor((py - static_cast<double>(y0)) / kSample));
    if (i < 0 || j < 0 || i >= nx || j >= ny) return nullptr;
    return &owner[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
  };
  // A point is inside a convex quad when it is on the same side of all four edges.
  const auto inside = [](const Face& f, double px, double py) {
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      const double cr = static_cast<double>(f.x[k1] - f.x[k]) * (py - static_cast<double>(f.y[k])) -
                        static_cast<double>(f.y[k1] - f.y[k]) * (px - static_cast<double>(f.x[k]));
      pos += cr > 0.0 ? 1 : 0;
      neg += cr < 0.0 ? 1 : 0;
    }
    return pos == 0 || neg == 0;
  };
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face& f = faces[fi];
    const long fx0 = std::min(std::min(f.x[0], f.x[1]), std::min(f.x[2], f.x[3]));
    const long fx1 = std::max(std::max(f.x[0], f.x[1]), std::max(f.x[2], f.x[3]));
    const long fy0 = std::min(std::min(f.y[0], f.y[1]), std::min(f.y[2], f.y[3]));
    const long fy1 = std::max(std::max(f.y[0], f.y[1]), std::max(f.y[2], f.y[3]));
    for (long j = (fy0 - y0) / kSample; j <= (fy1 - y0) / kSample && j < ny; ++j)
      for (long i = (fx0 - x0) / kSample; i <= (fx1 - x0) / kSample && i < nx; ++i) {
        const double px = static_cast<double>(x0 + i * kSample) + kSample / 2.0;
        const double py = static_cast<double>(y0 + j * kSample) + kSample / 2.0;
        if (inside(f, px, py)) {
          owner[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)] =
              static_cast<std::int32_t>(fi);
        }
      }
  }
  std::vector<bool> seen(faces.size(), false);
  for (const std::int32_t o : owner) {
    if (o >= 0) seen[static_cast<std::size_t>(o)] = true;
  }
  std::vector<Face> kept;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    if (!seen[fi]) continue;
    Face f = faces[fi];
    double cx = 0.0, cy = 0.0;
    for (int k = 0; k < 4; ++k) {
      cx += static_cast<double>(f.x[k]) / 4.0;
      cy += static_cast<double>(f.y[k]) / 4.0;
    }
    for (int k = 0; k < 4; ++k) {
      if ((f.outline & (1U << k)) == 0U) continue;
      const int k1 = (k + 1) % 4;
      const double ex = static_cast<double>(f.x[k1] - f.x[k]), ey = static_cast<double>(f.y[k1] - f.y[k]);
      const int steps = std::max(2, static_cast<int>(std::hypot(ex, ey) / kSample) + 1);
      bool edge_shown = false;
      for (int t = 0; t <= steps && !edge_shown; ++t) {
        const double px = static_cast<double>(f.x[k]) + ex * t / steps;
        const double py = static_cast<double>(f.y[k]) + ey * t / steps;
        const double dx = cx - px, dy = cy - py, dl = std::hypot(dx, dy);
        if (dl < 1e-9) continue;
        const double in = std::min(0.45, 6.0 / dl);  // 0.6 px towards the face's centre
        const std::int32_t* o = cell(px + dx * in, py + dy * in);
        edge_shown = o != nullptr && *o == static_cast<std::int32_t>(fi);
      }
      if (!edge_shown) f.outline &= ~(1U << k);
    }
    kept.push_back(f);
  }
  faces.swap(kept);
}

// Coordinates in tenths of a pixel as SVG numbers, separators only where needed.
void put_tenths(std::string& d, long v) {
  const std::string t = num(static_cast<double>(v) / 10.0, 1);
  if (!d.empty() && t[0] != '-' && (std::isdigit(static_cast<unsigned char>(d.back())) != 0 || d.back() == '.')) d += ' ';
  d += t;
}

void add_faces(const Voxels& v, const Camera& cam, std::vector<Item>& items) {
  std::vector<Face> faces = exposed_faces(v, cam);
  std::stable_sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  cull_hidden(faces);
  for (const Face& f : faces) {
    std::string d = "M";
    put_tenths(d, f.x[0]);
    put_tenths(d, f.y[0]);
    d += 'l';
    for (int k = 1; k < 4; ++k) {
      put_tenths(d, f.x[k] - f.x[k - 1]);
      put_tenths(d, f.y[k] - f.y[k - 1]);
    }
    d += 'z';
    items.push_back({f.key, static_cast<Kind>(f.axis), std::move(d)});
    for (int k = 0; k < 4; ++k) {
      if ((f.outline & (1U << k)) == 0U) continue;
      const int k1 = (k + 1) % 4;
      std::string e = "M";
      put_tenths(e, f.x[k]);
      put_tenths(e, f.y[k]);
      e += 'l';
      put_tenths(e, f.x[k1] - f.x[k]);
      put_tenths(e, f.y[k1] - f.y[k]);
      items.push_back({f.key, Kind::kEdge, std::move(e)});
    }
  }
}

// Items sorted by key; per key the faces by class, the edges, then the rest.
std::string draw_items(std::vector<Item>& items) {
  static const char* kClass[4] = {"fx", "fy", "fz", "ed"};
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
  std::string o;
  for (std::size_t i = 0; i < items.size();) {
    std::size_t j = i;
    while (j < items.size() && items[j].key == items[i].key) ++j;
    for (int kind = 0; kind < 4; ++kind) {
      std::string d;
      for (std::size_t k = i; k < j; ++k) {
        if (static_cast<int>(items[k].kind) == kind) d += items[k].svg;
      }
      if (!d.empty()) o += "<path class=\"" + std::string(kClass[kind]) + "\" d=\"" + d + "\"/>\n";
    }
    for (std::size_t k = i; k < j; ++k) {
      if (items[k].kind == Kind::kOther) o += items[k].svg;
    }
    i = j;
  }
  return o;
}

std::vector<P3> path_points(const PlanResult& r) {
  std::vector<P3> pts;
  for (const auto& w : r.waypoints) pts.push_back({static_cast<double>(w[0]), static_cast<double>(w[1]), static_cast<double>(w[2])});
  return pts;
}

// Pieces of the path, cut where it crosses a cell boundary, each keyed by its cell.
void add_path(const std::vector<P3>& pts, const Camera& cam, std::vector<Item>& items) {
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const P3 a = pts[i], b = pts[i + 1];
    std::vector<double> cuts = {0.0, 1.0};
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double lo = std::min(a[ax], b[ax]), hi = std::max(a[ax], b[ax]);
      if (hi - lo < 1e-12) continue;
      // Cell boundaries are the planes c + 0.5 for integer c.
      for (auto c = static_cast<long>(std::ceil(lo - 0.5)); static_cast<double>(c) + 0.5 < hi; ++c) {
        const double t = (static_cast<double>(c) + 0.5 - a[ax]) / (b[ax] - a[ax]);
        if (t > 0.0 && t < 1.0) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double t0 = cuts[k], t1 = cuts[k + 1];
      if (t1 - t0 < 1e-12) continue;
      P3 p0, p1, m;
      for (std::size_t ax = 0; ax < 3; ++ax) {
        p0[ax] = a[ax] + (b[ax] - a[ax]) * t0;
        p1[ax] = a[ax] + (b[ax] - a[ax]) * t1;
        m[ax] = 0.5 * (p0[ax] + p1[ax]);
      }
      long key = 0;
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const double cell = cam.sign[ax] > 0 ? std::ceil(m[ax] - 0.5) : std::floor(m[ax] + 0.5);
        key += cam.sign[ax] * static_cast<long>(cell);
      }
      std::string d = "M";
      d += cam.pt(p0);
      d += "L";
      d += cam.pt(p1);
      std::string svg = "<path class=\"halo\" d=\"";
      svg += d;
      svg += "\"/><path class=\"path\" d=\"";
      svg += d;
      svg += "\"/>\n";
      items.push_back({key, Kind::kOther, std::move(svg)});
    }
  }
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    long key = 0;
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double cell = cam.sign[ax] > 0 ? std::ceil(pts[i][ax] - 0.5) : std::floor(pts[i][ax] + 0.5);
      key += cam.sign[ax] * static_cast<long>(cell);
    }
    items.push_back({key, Kind::kOther, "<circle cx=\"" + num(cam.sx(pts[i])) + "\" cy=\"" + num(cam.sy(pts[i])) +
                              "\" r=\"3.6\" class=\"wp\"/>\n"});
  }
}

std::string endpoint_marks(double sx, double sy, double gx, double gy, double r) {
  std::string o;
  o += "<circle cx=\"" + num(sx) + "\" cy=\"" + num(sy) + "\" r=\"" + num(r) + "\" class=\"start\"/>\n";
  o += text(sx, sy + r * 0.45, "S", "mark", "middle");
  o += "<circle cx=\"" + num(gx) + "\" cy=\"" + num(gy) + "\" r=\"" + num(r) + "\" class=\"goal\"/>\n";
  o += text(gx, gy + r * 0.45, "D", "mark", "middle");
  return o;
}

// What the marks of the 3D view mean.
std::string legend_3d(double x, double y) {
  std::string o = "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"196\" height=\"124\" class=\"legend\"/>\n";
  const double lx = x + 12.0, tx = x + 46.0;
  double ly = y + 20.0;
  o += endpoint_marks(lx + 10.0, ly - 4.0, lx + 10.0, ly + 16.0, 7.0);
  o += text(tx, ly, "start S", "tick");
  ly += 20.0;
  o += text(tx, ly, "destination D", "tick");
  ly += 20.0;
  o += "<circle cx=\"" + num(lx + 10.0) + "\" cy=\"" + num(ly - 4.0) + "\" r=\"3.6\" class=\"wp\"/>\n";
  o += text(tx, ly, "waypoint (gbest)", "tick");
  ly += 20.0;
  o += "<path class=\"path\" d=\"M" + num(lx) + " " + num(ly - 4.0) + "h22\"/>\n";
  o += text(tx, ly, "path, visible", "tick");
  ly += 20.0;
  o += "<path class=\"ghost\" d=\"M" + num(lx) + " " + num(ly - 4.0) + "h22\"/>\n";
  o += text(tx, ly, "path behind obstacles", "tick");
  ly += 20.0;
  o += "<path class=\"shadow\" d=\"M" + num(lx) + " " + num(ly - 4.0) + "h22\"/>\n";
  o += text(tx, ly, "shadow on the floor", "tick");
  return o;
}

std::string view_3d(const Scenario& s, const Voxels& v, const PlanResult& r, const Rect& area) {
  Camera cam(-58.0, 26.0);
  const Window& w = v.win;
  // More room on the left: the z axis and its labels stand left of the volume.
  const Rect inner{area.x + 60.0, area.y + 50.0, area.w - 90.0, area.h - 80.0};
  cam.fit(w, inner);
  std::string o;
  const double x0 = w.lo[0] - 0.5, y0 = w.lo[1] - 0.5, z0 = w.lo[2] - 0.5;
  const double ex = w.hi[0] + 0.5, ey = w.hi[1] + 0.5, ez = w.hi[2] + 0.5;
  // Floor at the bottom of the volume, with a grid and the path's shadow.
  const P3 f00 = {x0, y0, z0}, f10 = {ex, y0, z0}, f11 = {ex, ey, z0}, f01 = {x0, ey, z0};
  o += "<path class=\"floor\" d=\"M" + cam.pt(f00) + "L" + cam.pt(f10) + "L" + cam.pt(f11) + "L" + cam.pt(f01) + "Z\"/>\n";
  const int big = std::max(w.n(0), std::max(w.n(1), w.n(2)));
  const double step = nice_step(big, 5);
  for (const double g : ticks(w.lo[0], w.hi[0], step)) {
    o += "<path class=\"grid\" d=\"M" + cam.pt({g, y0, z0}) + "L" + cam.pt({g, ey, z0}) + "\"/>\n";
    o += text(cam.sx({g, y0, z0}), cam.sy({g, y0, z0}) + 16.0, num(g, 0), "tick", "middle");
  }
  for (const double g : ticks(w.lo[1], w.hi[1], step)) {
    o += "<path class=\"grid\" d=\"M" + cam.pt({x0, g, z0}) + "L" + cam.pt({ex, g, z0}) + "\"/>\n";
    o += text(cam.sx({ex, g, z0}) + 8.0, cam.sy({ex, g, z0}) + 12.0, num(g, 0), "tick", "start");
  }
  // Vertical axis on the corner nearest the left edge of the picture, where
  // no obstacle can stand in front of it.
  const P3 zb = {x0, y0, z0}, zt = {x0, y0, ez};
  o += "<path class=\"axis\" d=\"M" + cam.pt(zb) + "L" + cam.pt(zt) + "\"/>\n";
  for (const double g : ticks(w.lo[2], w.hi[2], step)) {
    const P3 p = {x0, y0, g};
    o += "<path class=\"axis\" d=\"M" + cam.pt(p) + "l-6 0\"/>\n";
    o += text(cam.sx(p) - 10.0, cam.sy(p) + 4.0, num(g, 0), "tick", "end");
  }
  const double xm = (x0 + ex) / 2.0, ym = (y0 + ey) / 2.0;
  o += text(cam.sx({xm, y0, z0}) - 14.0, cam.sy({xm, y0, z0}) + 36.0, "x", "axl", "middle");
  o += text(cam.sx({ex, ym, z0}) + 34.0, cam.sy({ex, ym, z0}) + 30.0, "y", "axl", "middle");
  // Beside the top tick it would collide with three-digit labels; above the axis it never does.
  o += text(cam.sx(zt), cam.sy(zt) - 12.0, "z", "axl", "middle");
  const std::vector<P3> pts = path_points(r);
  if (pts.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i) d += (i == 0 ? "M" : "L") + cam.pt({pts[i][0], pts[i][1], z0});
    o += "<path class=\"shadow\" d=\"" + d + "\"/>\n";
  }
  for (const mpso::Cell& c : {s.start, s.goal}) {
    const P3 top = {static_cast<double>(c.x), static_cast<double>(c.y), static_cast<double>(c.z)};
    const P3 foot = {top[0], top[1], z0};
    o += "<path class=\"drop\" d=\"M" + cam.pt(top) + "L" + cam.pt(foot) + "\"/>\n";
  }
  // Obstacles and path in exact back-to-front order.
  std::vector<Item> items;
  add_faces(v, cam, items);
  add_path(pts, cam, items);
  // Start and goal cells are free, so they sort like path pieces.
  {
    const P3 sp = {static_cast<double>(s.start.x), static_cast<double>(s.start.y), static_cast<double>(s.start.z)};
    const P3 gp = {static_cast<double>(s.goal.x), static_cast<double>(s.goal.y), static_cast<double>(s.goal.z)};
    const auto key_of = [&cam](const mpso::Cell& c) {
      return static_cast<long>(cam.sign[0]) * c.x + static_cast<long>(cam.sign[1]) * c.y +
             static_cast<long>(cam.sign[2]) * c.z;
    };
    const std::string both = endpoint_marks(cam.sx(sp), cam.sy(sp), cam.sx(gp), cam.sy(gp), 9.0);
    const std::size_t split = both.find("<circle", 1);  // start's circle+label, then goal's
    items.push_back({key_of(s.start), Kind::kOther, both.substr(0, split)});
    items.push_back({key_of(s.goal), Kind::kOther, both.substr(split)});
  }
  o += draw_items(items);
  // The whole path once more, thin and dashed, so hidden stretches still show.
  if (pts.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i) d += (i == 0 ? "M" : "L") + cam.pt(pts[i]);
    o += "<path class=\"ghost\" d=\"" + d + "\"/>\n";
  }
  // Start and goal: an outline on top, so a hidden one is still found.
  for (const mpso::Cell& c : {s.start, s.goal}) {
    const P3 p = {static_cast<double>(c.x), static_cast<double>(c.y), static_cast<double>(c.z)};
    o += "<circle cx=\"" + num(cam.sx(p)) + "\" cy=\"" + num(cam.sy(p)) + "\" r=\"13\" class=\"ghostmark\"/>\n";
  }
  return o;
}

// --- flat views -------------------------------------------------------------

// Maps the cells [xlo, xlo + w) x [ylo, ylo + h) of a plane onto a rectangle, y up.
struct Plane {
  double x0 = 0.0, y0 = 0.0, cs = 1.0;
  int xlo = 0, ylo = 0, w = 1, h = 1;
  Plane(int cx, int cy, int cw, int ch, const Rect& r) : xlo(cx), ylo(cy), w(cw), h(ch) {
    cs = std::min(r.w / cw, r.h / ch);
    x0 = r.x + (r.w - cs * cw) / 2.0;
    y0 = r.y + (r.h - cs * ch) / 2.0;
  }
  double px(double x) const { return x0 + (x - xlo + 0.5) * cs; }
  double py(double y) const { return y0 + (h - 0.5 - (y - ylo)) * cs; }
};

std::string plane_axes(const Plane& pl, const char* xl, const char* yl) {
  std::string o = "<rect x=\"" + num(pl.x0) + "\" y=\"" + num(pl.y0) + "\" width=\"" + num(pl.cs * pl.w) +
                  "\" height=\"" + num(pl.cs * pl.h) + "\" class=\"frame\"/>\n";
  const double sx = nice_step(pl.w, 5), sy = nice_step(pl.h, 5);
  const double bottom = pl.y0 + pl.cs * pl.h;
  for (const double g : ticks(pl.xlo, pl.xlo + pl.w - 1, sx)) {
    o += line(pl.px(g), bottom, pl.px(g), bottom + 5.0, "axis");
    o += text(pl.px(g), bottom + 18.0, num(g, 0), "tick", "middle");
  }
  std::size_t widest = 1;
  for (const double g : ticks(pl.ylo, pl.ylo + pl.h - 1, sy)) {
    o += line(pl.x0 - 5.0, pl.py(g), pl.x0, pl.py(g), "axis");
    o += text(pl.x0 - 8.0, pl.py(g) + 4.0, num(g, 0), "tick", "end");
    widest = std::max(widest, num(g, 0).size());
  }
  o += text(pl.x0 + pl.cs * pl.w / 2.0, bottom + 36.0, xl, "axl", "middle");
  // Clear of the widest tick label (about 7 px a digit at 11 px).
  o += text(pl.x0 - 20.0 - 7.0 * static_cast<double>(widest), pl.y0 + pl.cs * pl.h / 2.0, yl, "axl", "middle");
  return o;
}

std::string ground_rect(const Plane& pl) {
  return rect({pl.x0, pl.y0, pl.cs * pl.w, pl.cs * pl.h}, "class=\"ground\"");
}

// Cells of a 2D field drawn as rectangles: runs of equal value along x,
// merged with identical runs in the rows above, and one path per colour, so a
// large field stays a small file without seams. Value 0 is not drawn.
template <class Value, class Colour>
std::string field_runs(const Plane& pl, int nx, int ny, int block, const Value& value, const Colour& colour) {
  struct Run {
    int x0, x1, val, y0;
  };
  std::map<std::string, std::string> by_colour;
  const auto emit = [&](const Run& r, int y_end) {
    const double left = pl.x0 + r.x0 * block * pl.cs;
    const double right = std::min(pl.x0 + r.x1 * block * pl.cs, pl.x0 + pl.w * pl.cs);
    const double top = pl.y0 + (pl.h - std::min(y_end * block, pl.h)) * pl.cs;
    const double bot = pl.y0 + (pl.h - r.y0 * block) * pl.cs;
    by_colour[colour(r.val)] += "M" + num(left, 2) + " " + num(top, 2) + "h" + num(right - left, 2) + "v" +
                                num(bot - top, 2) + "h" + num(left - right, 2) + "z";
  };
  std::vector<Run> open;  // runs still growing upwards
  for (int y = 0; y <= ny; ++y) {
    std::vector<Run> row;
    if (y < ny) {
      int x = 0;
      while (x < nx) {
        const int val = value(x, y);
        int end = x + 1;
        while (end < nx && value(end, y) == val) ++end;
        if (val > 0) row.push_back({x, end, val, y});
        x = end;
      }
    }
    std::vector<Run> next;
    for (Run r : row) {
      const auto same = std::find_if(open.begin(), open.end(), [&r](const Run& q) {
        return q.x0 == r.x0 && q.x1 == r.x1 && q.val == r.val;
      });
      if (same != open.end()) {
        r.y0 = same->y0;
        same->val = -1;  // continued, not closed
      }
      next.push_back(r);
    }
    for (const Run& q : open) {
      if (q.val >= 0) emit(q, y);
    }
    open = next;
  }
  std::string o;
  for (const auto& kv : by_colour) {
    o += "<path fill=\"" + kv.first + "\" stroke=\"" + kv.first + "\" stroke-width=\"0.6\" d=\"" + kv.second + "\"/>\n";
  }
  return o;
}

// A polyline of points in a flat view's plane.
std::string flat_polyline(const Plane& pl, const std::vector<std::array<float, 3>>& pts, int ax, int ay) {
  std::string d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d += (i == 0 ? "M" : "L") + num(pl.px(static_cast<double>(pts[i][static_cast<std::size_t>(ax)]))) + " " +
         num(pl.py(static_cast<double>(pts[i][static_cast<std::size_t>(ay)])));
  }
  return d;
}

// mpso-plan --events: each replan's flown part (dark, under), its new path
// (blue) and the vehicle where the change became known; the first plan's
// path stays drawn, so the old path ahead of each vehicle shows too.
std::string flat_replans(const Plane& pl, const PlanResult& r, int ax, int ay) {
  std::string o;
  for (const ReplanRecord& rp : r.replans) {
    if (rp.flown.size() >= 2) o += "<path class=\"flown\" d=\"" + flat_polyline(pl, rp.flown, ax, ay) + "\"/>\n";
    if (rp.waypoints.size() >= 2) o += "<path class=\"replan\" d=\"" + flat_polyline(pl, rp.waypoints, ax, ay) + "\"/>\n";
    const int from[3] = {rp.from[0], rp.from[1], rp.from[2]};
    o += "<circle cx=\"" + num(pl.px(from[ax])) + "\" cy=\"" + num(pl.py(from[ay])) + "\" r=\"4.5\" class=\"vehicle\"/>\n";
  }
  return o;
}

std::string flat_path(const Plane& pl, const PlanResult& r, int ax, int ay, const Scenario& s, double mark_r) {
  std::string o;
  if (r.waypoints.size() >= 2) {
    const std::string d = flat_polyline(pl, r.waypoints, ax, ay);
    o += "<path class=\"halo\" d=\"" + d + "\"/><path class=\"path\" d=\"" + d + "\"/>\n";
    for (std::size_t i = 1; i + 1 < r.waypoints.size(); ++i) {
      o += "<circle cx=\"" + num(pl.px(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ax)]))) + "\" cy=\"" +
           num(pl.py(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ay)]))) + "\" r=\"3.2\" class=\"wp\"/>\n";
    }
  }
  o += flat_replans(pl, r, ax, ay);
  const int sc[3] = {s.start.x, s.start.y, s.start.z}, gc[3] = {s.goal.x, s.goal.y, s.goal.z};
  o += endpoint_marks(pl.px(sc[ax]), pl.py(sc[ay]), pl.px(gc[ax]), pl.py(gc[ay]), mark_r);
  return o;
}

std::string legend_bar(double x, double y, double w, int vmin, int vmax, const char* label) {
  std::string o = "<defs><linearGradient id=\"hg\"><stop offset=\"0\" stop-color=\"" + ramp(0.0) +
                  "\"/><stop offset=\"1\" stop-color=\"" + ramp(1.0) + "\"/></linearGradient></defs>\n";
  o += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"9\" fill=\"url(#hg)\" stroke=\"#7d8894\"/>\n";
  o += text(x - 6.0, y + 9.0, std::to_string(vmin), "tick", "end");
  o += text(x + w + 6.0, y + 9.0, std::to_string(vmax), "tick", "start");
  o += text(x + w + 34.0, y + 9.0, label, "tick", "start");
  return o;
}

std::string top_view(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area,
                     const std::string& caption) {
  std::string o = "<g id=\"topview\">\n" + panel(area, caption);
  const int block = std::max(1, (std::max(w.n(0), w.n(1)) + 399) / 400);
  const HeightMap hm = height_map(s, w, block);
  const Rect inner{area.x + 58.0, area.y + 40.0, area.w - 78.0, area.h - 100.0};
  const Plane pl(w.lo[0], w.lo[1], w.n(0), w.n(1), inner);
  o += ground_rect(pl);
  const double vmax = w.n(2);
  o += field_runs(pl, hm.nx, hm.ny, block, [&hm](int x, int y) { return hm.at(x, y); },
                  [vmax](int val) { return ramp(val / vmax); });
  o += plane_axes(pl, "x", "y");
  o += flat_path(pl, r, 0, 1, s, pl.cs > 14.0 ? 8.0 : 7.0);
  o += legend_bar(area.x + area.w - 230.0, area.y + area.h - 22.0, 120.0, w.lo[2] + 1, w.hi[2] + 1, "top height z");
  return o + "</g>\n";
}

// Side elevation (x-z), obstacles projected along y: for the height-map layout.
std::string side_view(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area) {
  std::string o = "<g id=\"sideview\">\n" + panel(area, "Side view (x-z), obstacles projected along y");
  const int block = std::max(1, (std::max(w.n(0), w.n(2)) + 399) / 400);
  const int nx = (w.n(0) + block - 1) / block, nz = (w.n(2) + block - 1) / block;
  std::vector<int> depth(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz), 0);
  const auto mark = [&](int x, int z) {
    depth[static_cast<std::size_t>((z - w.lo[2]) / block) * static_cast<std::size_t>(nx) +
          static_cast<std::size_t>((x - w.lo[0]) / block)] = 1;
  };
  for (const auto& b : s.boxes) {
    if (b.max.y < w.lo[1] || b.min.y > w.hi[1]) continue;
    for (int z = std::max(b.min.z, w.lo[2]); z <= std::min(b.max.z, w.hi[2]); ++z)
      for (int x = std::max(b.min.x, w.lo[0]); x <= std::min(b.max.x, w.hi[0]); ++x) mark(x, z);
  }
  for (const auto& c : s.cells) {
    if (w.contains(c.x, c.y, c.z)) mark(c.x, c.z);
  }
  const Rect inner{area.x + 58.0, area.y + 40.0, area.w - 78.0, area.h - 90.0};
  const Plane pl(w.lo[0], w.lo[2], w.n(0), w.n(2), inner);
  o += ground_rect(pl);
  o += field_runs(pl, nx, nz, block,
                  [&](int x, int z) { return depth[static_cast<std::size_t>(z) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x)] * 2; },
                  [](int val) { return ramp(val / 3.0); });
  o += plane_axes(pl, "x", "z");
  o += flat_path(pl, r, 0, 2, s, 7.0);
  return o + "</g>\n";
}

// The whole map from above with the zoomed window outlined. Heights come in
// six bands only: the overview says where, not how high, and bands merge into
// far fewer shapes than exact heights on a map of a hundred thousand cells.
std::string overview(const Scenario& s, const Window& w, const PlanResult& r, const Rect& area) {
  std::string o = "<g id=\"overview\">\n" + panel(area, "Overview (x-y): the whole map, the zoomed box outlined");
  const Window all = whole_map(s);
  const int block = std::max(1, (std::max(all.n(0), all.n(1)) + 199) / 200);
  const HeightMap hm = height_map(s, all, block);
  const Rect inner{area.x + 58.0, area.y + 40.0, area.w - 78.0, area.h - 92.0};
  const Plane pl(0, 0, all.n(0), all.n(1), inner);
  o += ground_rect(pl);
  constexpr int kBands = 6;
  const int ez = all.n(2);
  o += field_runs(
      pl, hm.nx, hm.ny, block,
      [&hm, ez](int x, int y) {
        const int top = hm.at(x, y);
        return top == 0 ? 0 : 1 + (top - 1) * kBands / ez;
      },
      [](int band) { return ramp(static_cast<double>(band) / kBands); });
  o += plane_axes(pl, "x", "y");
  if (r.waypoints.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
      d += (i == 0 ? "M" : "L") + num(pl.px(static_cast<double>(r.waypoints[i][0]))) + " " +
           num(pl.py(static_cast<double>(r.waypoints[i][1])));
    }
    o += "<path class=\"paththin\" d=\"" + d + "\"/>\n";
  }
  // A window of a few cells is still outlined visibly.
  const double min_px = 8.0;
  double bx = pl.x0 + w.lo[0] * pl.cs, by = pl.y0 + (pl.h - 1 - w.hi[1]) * pl.cs;
  double bw = w.n(0) * pl.cs, bh = w.n(1) * pl.cs;
  if (bw < min_px) {
    bx -= (min_px - bw) / 2.0;
    bw = min_px;
  }
  if (bh < min_px) {
    by -= (min_px - bh) / 2.0;
    bh = min_px;
  }
  // Cased in white: the box often sits on dark obstacles, as does its label.
  o += rect({bx, by, bw, bh}, "class=\"zoomcase\"");
  o += rect({bx, by, bw, bh}, "class=\"zoombox\"");
  o += text(bx + bw / 2.0, by - 6.0, "zoomed", "zlabel", "middle");
  return o + "</g>\n";
}

// --- the profile -------------------------------------------------------------

// One stretch of the highest obstacle top under the path, cells; `top` is
// the floor where the column below the path is free.
struct GroundStep {  // from where the previous step ends (0 for the first) to d1
  double d1, top;
};

// Samples the path every quarter cell of horizontal distance (coarser on
// very long paths) and finds, in each sampled column, the top of the highest
// occupied cell entirely below the path. Only the sampled columns are looked
// at, so a map of millions of cells costs one hash look-up per cell.
std::vector<GroundStep> ground_under(const Scenario& s, const PlanResult& r, const FlightProfile& p, double floor_z) {
  std::vector<GroundStep> out;
  const std::size_t n = r.waypoints.size();
  if (n < 2) return out;
  struct Sample {
    double d1, z;  // the sample ends at d1 (it starts where the previous one ends)
    long col;
  };
  std::vector<Sample> samples;
  const double step = std::max(0.25, p.dist.back() / 3000.0);
  const auto col_key = [](int x, int y) { return static_cast<long>(x) * 65536L + static_cast<long>(y); };
  std::unordered_map<long, std::vector<std::pair<int, int>>> columns;  // z ranges occupied
  int cx0 = s.extent[0], cx1 = -1, cy0 = s.extent[1], cy1 = -1;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = p.dist[i + 1] - p.dist[i];
    const int parts = std::max(1, static_cast<int>(std::ceil(h / step)));
    for (int k = 0; k < parts; ++k) {
      const double t = (k + 0.5) / parts;
      double q[3];
      for (std::size_t a = 0; a < 3; ++a) {
        q[a] = static_cast<double>(r.waypoints[i][a]) +
               (static_cast<double>(r.waypoints[i + 1][a]) - static_cast<double>(r.waypoints[i][a])) * t;
      }
      const int x = std::max(0, std::min(s.extent[0] - 1, static_cast<int>(std::lround(q[0]))));
      const int y = std::max(0, std::min(s.extent[1] - 1, static_cast<int>(std::lround(q[1]))));
      samples.push_back({p.dist[i] + h * (k + 1) / parts, q[2], col_key(x, y)});
      columns[col_key(x, y)];
      cx0 = std::min(cx0, x);
      cx1 = std::max(cx1, x);
      cy0 = std::min(cy0, y);
      cy1 = std::max(cy1, y);
    }
  }
  for (const auto& b : s.boxes) {
    const int x0 = std::max(b.min.x, cx0), x1 = std::min(b.max.x, cx1);
    const int y0 = std::max(b.min.y, cy0), y1 = std::min(b.max.y, cy1);
    if (x0 > x1 || y0 > y1) continue;
    const double area = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1);
    // Whichever is fewer: the box's footprint or the sampled columns.
    if (area <= static_cast<double>(columns.size())) {
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const auto it = columns.find(col_key(x, y));
          if (it != columns.end()) it->second.push_back({b.min.z, b.max.z});
        }
    } else {
      for (auto& kv : columns) {
        const auto x = static_cast<int>(kv.first / 65536L), y = static_cast<int>(kv.first % 65536L);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) kv.second.push_back({b.min.z, b.max.z});
      }
    }
  }
  for (const auto& c : s.cells) {
    const auto it = columns.find(col_key(c.x, c.y));
    if (it != columns.end()) it->second.push_back({c.z, c.z});
  }
  for (const Sample& q : samples) {
    double top = floor_z;
    // Cell c lies entirely below the path when its top c + 0.5 is at most z.
    const auto highest = static_cast<int>(std::floor(q.z - 0.5 + 1e-9));
    for (const auto& zr : columns[q.col]) {
      const int c = std::min(zr.second, highest);
      if (c >= zr.first) top = std::max(top, c + 0.5);
    }
    if (!out.empty() && out.back().top == top) {
      out.back().d1 = q.d1;
    } else {
      out.push_back({q.d1, top});
    }
  }
  return out;
}

// Units of the profile's axes: metres from the scenario's frame, else cells.
struct Units {
  double dist_scale = 1.0;  // per cell
  double alt_base = 0.0, alt_scale = 1.0;
  std::string dist_label, alt_label;
};

Units units_of(const Frame& f) {
  Units u;
  if (f.has_metres()) {
    u.dist_scale = f.cell_size;
    u.alt_scale = f.cell_size;
    // The geodetic origin is the centre of cell (0, 0, 0), so AMSL counts from it.
    u.alt_base = f.has_geodetic ? f.origin_alt_m : f.map_offset_m[2];
    u.dist_label = "horizontal distance along the path (m)";
    u.alt_label = f.has_geodetic ? "altitude AMSL (m)" : "altitude z (m)";
  } else {
    u.dist_label = "horizontal distance along the path (cells)";
    u.alt_label = "altitude z (cells)";
  }
  return u;
}

std::string deg(double v, int decimals = 1) { return num(v, decimals) + "\u00b0"; }

std::string limit_text(const char* what, double limit) {
  return limit > 0.0 ? std::string(what) + " limit " + deg(limit) : std::string("no ") + what + " limit";
}

std::string rotated_label(double x, double y, const std::string& t) {
  return "<text transform=\"translate(" + num(x) + " " + num(y) + ") rotate(-90)\" class=\"axs\" text-anchor=\"middle\">" +
         esc(t) + "</text>\n";
}

std::string clip_rect(const char* id, const Rect& r) {
  return "<defs><clipPath id=\"" + std::string(id) + "\">" + rect(r, "") + "</clipPath></defs>\n";
}

std::string profile_panel(const Scenario& s, const PlanResult& r, const SvgCaption& cap, const Window& w,
                          const Rect& area) {
  std::string o = "<g id=\"profile\">\n" +
                  panel(area, "Profile along the path: altitude, climb angle per segment, turn angle per waypoint");
  if (r.waypoints.size() < 2) {
    o += text(area.x + area.w / 2.0, area.y + area.h / 2.0, "no path: nothing to profile", "note", "middle");
    return o + "</g>\n";
  }
  const FlightProfile p = flight_profile(r, cap.max_climb_deg, cap.max_descent_deg, cap.max_turn_deg);
  const Units u = units_of(s.frame);
  const double lim_climb = flight_limit_deg(cap.max_climb_deg, 90.0);
  const double lim_descent = flight_limit_deg(cap.max_descent_deg, 90.0);
  const double lim_turn = flight_limit_deg(cap.max_turn_deg, 180.0);
  const std::size_t segs = p.climb.size();
  const std::vector<bool>& seg_over = p.seg_over;

  // Three strips over one distance axis; the right margin holds each strip's extremes.
  const double left = area.x + 86.0, right = area.x + area.w - 190.0;
  const Rect alt{left, area.y + 44.0, right - left, 116.0};
  const Rect clb{left, alt.y + alt.h + 8.0, alt.w, 88.0};
  const Rect trn{left, clb.y + clb.h + 8.0, alt.w, 52.0};
  const double total = p.dist.back() > 1e-9 ? p.dist.back() : 1.0;
  // Inset so that the start and goal marks at both ends stay inside the plot.
  const double inset = 12.0;
  const auto X = [&](double d) { return left + inset + (alt.w - 2.0 * inset) * d / total; };
  const double note_x = right + 12.0;

  // Distance ticks through every strip, labels under the last.
  const double dspan = total * u.dist_scale;
  const double ds = nice_step(dspan, 8);
  for (const Rect* strip : {&alt, &clb, &trn}) o += rect(*strip, "class=\"plot\"");
  for (const double g : ticks(0.0, dspan, ds)) {
    const double x = X(g / u.dist_scale);
    for (const Rect* strip : {&alt, &clb, &trn}) o += line(x, strip->y, x, strip->y + strip->h, "grid");
    o += line(x, trn.y + trn.h, x, trn.y + trn.h + 5.0, "axis");
    o += text(x, trn.y + trn.h + 18.0, num(g, step_decimals(ds)), "tick", "middle");
  }
  o += text(left + alt.w / 2.0, trn.y + trn.h + 36.0, u.dist_label, "axl", "middle");

  // Altitude over the highest obstacle below the path.
  const double floor_z = w.lo[2] - 0.5;
  const std::vector<GroundStep> ground = ground_under(s, r, p, floor_z);
  double zlo = *std::min_element(p.z.begin(), p.z.end()), zhi = *std::max_element(p.z.begin(), p.z.end());
  for (const GroundStep& g : ground) zlo = std::min(zlo, g.top);
  const double zpad = std::max(1.0, (zhi - zlo) * 0.1);
  zhi += zpad;
  zlo = std::max(floor_z, zlo - zpad);
  const auto YA = [&](double z) { return alt.y + alt.h * (1.0 - (z - zlo) / (zhi - zlo)); };
  o += clip_rect("profclip", alt);
  {
    std::string d = "M" + num(X(0.0)) + " " + num(alt.y + alt.h);
    for (const GroundStep& g : ground) d += "V" + num(YA(g.top)) + "H" + num(X(g.d1));
    d += "V" + num(alt.y + alt.h) + "Z";
    o += "<path class=\"gnd\" clip-path=\"url(#profclip)\" d=\"" + d + "\"/>\n";
  }
  const double as = nice_step((zhi - zlo) * u.alt_scale, 4);
  for (const double g : ticks(u.alt_base + zlo * u.alt_scale, u.alt_base + zhi * u.alt_scale, as)) {
    const double y = YA((g - u.alt_base) / u.alt_scale);
    o += line(left - 5.0, y, left, y, "axis");
    o += text(left - 8.0, y + 4.0, num(g, step_decimals(as)), "tick", "end");
  }
  o += rotated_label(area.x + 22.0, alt.y + alt.h / 2.0, u.alt_label);
  {
    std::string d;
    for (std::size_t i = 0; i < p.z.size(); ++i) d += (i == 0 ? "M" : "L") + num(X(p.dist[i])) + " " + num(YA(p.z[i]));
    // Segments over a limit are underlined before the line is drawn over them.
    for (std::size_t i = 0; i < segs; ++i) {
      if (!seg_over[i]) continue;
      o += "<path class=\"warnband\" d=\"M" + num(X(p.dist[i])) + " " + num(YA(p.z[i])) + "L" + num(X(p.dist[i + 1])) +
           " " + num(YA(p.z[i + 1])) + "\"/>\n";
    }
    o += "<path class=\"alt\" d=\"" + d + "\"/>\n";
    for (std::size_t i = 1; i + 1 < p.z.size(); ++i) {
      o += "<circle cx=\"" + num(X(p.dist[i])) + "\" cy=\"" + num(YA(p.z[i])) + "\" r=\"3\" class=\"wp\"/>\n";
    }
    o += endpoint_marks(X(0.0), YA(p.z.front()), X(p.dist.back()), YA(p.z.back()), 7.0);
  }
  o += text(note_x, alt.y + 16.0, "altitude " + num(u.alt_base + p.z.front() * u.alt_scale, 1) + " \u2192 " +
                                       num(u.alt_base + p.z.back() * u.alt_scale, 1), "note");
  o += text(note_x, alt.y + 32.0, "range " + num(u.alt_base + (*std::min_element(p.z.begin(), p.z.end())) * u.alt_scale, 1) +
                                       " \u2013 " + num(u.alt_base + (*std::max_element(p.z.begin(), p.z.end())) * u.alt_scale, 1), "note");
  o += "<rect x=\"" + num(note_x) + "\" y=\"" + num(alt.y + 46.0) + "\" width=\"14\" height=\"9\" class=\"gnd\"/>\n";
  o += text(note_x + 20.0, alt.y + 55.0, "obstacle below the path", "note");

  // Climb angle per segment, a step over the segment's horizontal extent.
  double cmax = 10.0;
  for (const double c : p.climb) cmax = std::max(cmax, std::fabs(c));
  cmax = std::max(cmax, std::max(lim_climb, lim_descent));
  cmax = std::min(90.0, cmax * 1.15);
  const auto YC = [&](double c) { return clb.y + clb.h * (0.5 - 0.5 * c / cmax); };
  if (lim_climb > 0.0 && lim_climb < cmax) o += rect({left, clb.y, clb.w, YC(lim_climb) - clb.y}, "class=\"overlim\"");
  if (lim_descent > 0.0 && lim_descent < cmax) {
    o += rect({left, YC(-lim_descent), clb.w, clb.y + clb.h - YC(-lim_descent)}, "class=\"overlim\"");
  }
  const double cs = nice_step(2.0 * cmax, 4);
  // Ticks kept off the strip's edges, where they would run into the altitude labels above.
  for (const double g : ticks(-0.9 * cmax, 0.9 * cmax, cs)) {
    o += line(left - 5.0, YC(g), left, YC(g), "axis");
    o += text(left - 8.0, YC(g) + 4.0, deg(g, 0), "tick", "end");
  }
  o += line(left, YC(0.0), right, YC(0.0), "axis");
  if (lim_climb > 0.0) {
    o += "<line id=\"limit-climb\" x1=\"" + num(left) + "\" y1=\"" + num(YC(lim_climb)) + "\" x2=\"" + num(right) +
         "\" y2=\"" + num(YC(lim_climb)) + "\" class=\"limit\"/>\n";
  }
  if (lim_descent > 0.0) {
    o += "<line id=\"limit-descent\" x1=\"" + num(left) + "\" y1=\"" + num(YC(-lim_descent)) + "\" x2=\"" + num(right) +
         "\" y2=\"" + num(YC(-lim_descent)) + "\" class=\"limit\"/>\n";
  }
  {
    std::string d;
    for (std::size_t i = 0; i < segs; ++i) {
      d += (i == 0 ? "M" + num(X(p.dist[0])) + " " : "V") + num(YC(p.climb[i])) + "H" + num(X(p.dist[i + 1]));
    }
    o += "<path class=\"step\" d=\"" + d + "\"/>\n";
    for (std::size_t i = 0; i < segs; ++i) {
      if (!seg_over[i]) continue;
      const double x0 = X(p.dist[i]), x1 = X(p.dist[i + 1]), y = YC(p.climb[i]);
      // A vertical segment has no horizontal extent: a dot instead of a run.
      if (x1 - x0 < 1.5) {
        o += "<circle cx=\"" + num((x0 + x1) / 2.0) + "\" cy=\"" + num(y) + "\" r=\"3.5\" class=\"climbwarn\"/>\n";
      } else {
        o += "<path class=\"climbwarn\" d=\"M" + num(x0) + " " + num(y) + "H" + num(x1) + "\"/>\n";
      }
    }
  }
  o += rotated_label(area.x + 22.0, clb.y + clb.h / 2.0, "climb");
  {
    double up = 0.0, down = 0.0;
    for (const double c : p.climb) {
      up = std::max(up, c);
      down = std::max(down, -c);
    }
    o += text(note_x, clb.y + 16.0, "steepest climb " + deg(up), "note");
    o += text(note_x, clb.y + 30.0, limit_text("climb", lim_climb), "note");
    o += text(note_x, clb.y + 50.0, "steepest descent " + deg(down), "note");
    o += text(note_x, clb.y + 64.0, limit_text("descent", lim_descent), "note");
  }

  // Turn angle at each interior waypoint, a stem up to the angle.
  double tmax = 30.0;
  for (const FlightProfile::Turn& t : p.turns) tmax = std::max(tmax, t.deg);
  tmax = std::min(180.0, std::max(tmax, lim_turn) * 1.15);
  const auto YT = [&](double t) { return trn.y + trn.h * (1.0 - t / tmax); };
  if (lim_turn > 0.0 && lim_turn < tmax) o += rect({left, trn.y, trn.w, YT(lim_turn) - trn.y}, "class=\"overlim\"");
  const double ts = nice_step(tmax, 2);
  for (const double g : ticks(0.0, tmax, ts)) {
    o += line(left - 5.0, YT(g), left, YT(g), "axis");
    o += text(left - 8.0, YT(g) + 4.0, deg(g, 0), "tick", "end");
  }
  if (lim_turn > 0.0) {
    o += "<line id=\"limit-turn\" x1=\"" + num(left) + "\" y1=\"" + num(YT(lim_turn)) + "\" x2=\"" + num(right) +
         "\" y2=\"" + num(YT(lim_turn)) + "\" class=\"limit\"/>\n";
  }
  double turn_max = 0.0;
  for (const FlightProfile::Turn& t : p.turns) {
    turn_max = std::max(turn_max, t.deg);
    const double x = X(p.dist[t.at]);
    o += "<path class=\"stem\" d=\"M" + num(x) + " " + num(YT(0.0)) + "V" + num(YT(t.deg)) + "\"/>\n";
    o += "<circle cx=\"" + num(x) + "\" cy=\"" + num(YT(t.deg)) + "\" r=\"3.5\" class=\"" +
         (t.over ? "turnwarn" : "turn") + "\"/>\n";
  }
  o += rotated_label(area.x + 22.0, trn.y + trn.h / 2.0, "turn");
  o += text(note_x, trn.y + 16.0, "sharpest turn " + deg(turn_max), "note");
  o += text(note_x, trn.y + 30.0, limit_text("turn", lim_turn), "note");
  if (cap.min_turn_radius > 0.0F) {
    // Fixed wings: the path's tightest corner against the radius asked for.
    const std::string fit = p.tightest_radius >= 0.0 ? num(p.tightest_radius) + " cells" : std::string("no corner");
    o += text(note_x, trn.y + 44.0,
              "tightest radius " + fit + " (limit " + num(static_cast<double>(cap.min_turn_radius)) + ")", "note");
  }
  return o + "</g>\n";
}

// --- convergence ----------------------------------------------------------------

std::string convergence(const PlanResult& r, const SvgCaption& cap, const Rect& area) {
  std::string o = "<g id=\"convergence\">\n" + panel(area, "Convergence: gbest path length per iteration");
  const double line_length = static_cast<double>(cap.straight_line);
  const Rect pr{area.x + 70.0, area.y + 44.0, area.w - 96.0, area.h - 96.0};
  if (r.convergence.empty()) {
    o += text(pr.x + pr.w / 2.0, pr.y + pr.h / 2.0,
              r.status == "unreachable" ? "no search: the goal is proven unreachable" : "no samples", "note", "middle");
    return o + "</g>\n";
  }
  double lo = line_length, hi = line_length;
  for (const auto& c : r.convergence) {
    if (c.blocked_cells == 0U) {
      lo = std::min(lo, static_cast<double>(c.length));
      hi = std::max(hi, static_cast<double>(c.length));
    }
  }
  // A poor first path (often twice the final length) would squash the part
  // worth reading; clip the scale at a few times the final excess instead.
  float final_length = -1.0F;
  for (const auto& c : r.convergence) {
    if (c.blocked_cells == 0U) final_length = c.length;
  }
  bool clipped = false;
  if (final_length > 0.0F) {
    const double excess = static_cast<double>(final_length) - line_length;
    const double cap_hi = line_length + std::max(4.0 * excess, 0.12 * line_length);
    if (hi > cap_hi) {
      hi = cap_hi;
      clipped = true;
    }
  }
  const double pad = std::max(0.5, (hi - lo) * 0.08);
  lo = std::max(0.0, lo - 2.5 * pad);
  hi += pad;
  const double it_max = std::max(1.0, static_cast<double>(r.convergence.back().iteration));
  const auto X = [&](double it) { return pr.x + pr.w * it / it_max; };
  const auto Y = [&](double len) { return pr.y + pr.h * (1.0 - (len - lo) / (hi - lo)); };
  o += rect(pr, "class=\"plot\"");
  const double ys = nice_step(hi - lo, 5);
  for (const double g : ticks(lo, hi, ys)) {
    o += line(pr.x, Y(g), pr.x + pr.w, Y(g), "grid");
    o += text(pr.x - 8.0, Y(g) + 4.0, num(g, ys < 1.0 ? 1 : 0), "tick", "end");
  }
  const double xs = std::max(1.0, nice_step(it_max, 6));
  for (const double g : ticks(0.0, it_max, xs)) {
    o += line(X(g), pr.y + pr.h, X(g), pr.y + pr.h + 5.0, "axis");
    o += text(X(g), pr.y + pr.h + 18.0, num(g, 0), "tick", "middle");
  }
  o += text(pr.x + pr.w / 2.0, pr.y + pr.h + 38.0, "iteration", "axl", "middle");
  o += "<text transform=\"translate(" + num(area.x + 20.0) + " " + num(pr.y + pr.h / 2.0) +
       ") rotate(-90)\" class=\"axl\" text-anchor=\"middle\">gbest length (cells)</text>\n";
  // Iterations whose gbest still collides: shaded, since they have no length to plot.
  std::uint32_t first_feasible = UINT32_MAX;
  for (const auto& c : r.convergence) {
    if (c.blocked_cells == 0U) {
      first_feasible = c.iteration;
      break;
    }
  }
  if (first_feasible > 0U) {
    const double end = first_feasible == UINT32_MAX ? it_max : static_cast<double>(first_feasible);
    o += rect({pr.x, pr.y, X(end) - pr.x, pr.h}, "class=\"infeasible\"");
    o += text(pr.x + 6.0, pr.y + 16.0, "gbest collides", "note", "start");
  }
  o += line(pr.x, Y(line_length), pr.x + pr.w, Y(line_length), "bound");
  o += text(pr.x + pr.w - 6.0, Y(line_length) + 15.0, "straight line " + num(line_length, 2), "note", "end");
  std::string d;
  double last_y = 0.0;
  bool started = false;
  for (const auto& c : r.convergence) {
    if (c.blocked_cells != 0U) continue;
    const double y = Y(static_cast<double>(c.length));
    if (!started) d = "M" + num(X(c.iteration)) + " " + num(y);
    else d += "H" + num(X(c.iteration)) + "V" + num(y);
    last_y = y;
    started = true;
  }
  if (started) {
    d += "H" + num(X(it_max));
    o += clip_rect("plotclip", pr);
    o += "<path class=\"conv\" clip-path=\"url(#plotclip)\" d=\"" + d + "\"/>\n";
    if (clipped) o += text(pr.x + pr.w - 6.0, pr.y + 16.0, "scale clipped: early gbest lengths are off the top", "note", "end");
    o += "<circle cx=\"" + num(X(it_max)) + "\" cy=\"" + num(last_y) + "\" r=\"4\" class=\"convend\"/>\n";
  }
  return o + "</g>\n";
}

constexpr const char* kStyle =
    "<style>\n"
    "text{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;fill:#1d2733}\n"
    ".title{font-size:24px;font-weight:bold}.sub{font-size:15px;fill:#4a5868}\n"
    ".cap{font-size:15px;font-weight:bold;fill:#34414f}.tick{font-size:11px;fill:#56606b}\n"
    ".axl{font-size:14px;font-style:italic;fill:#34414f}.axs{font-size:12px;font-style:italic;fill:#34414f}\n"
    ".note{font-size:12px;fill:#6a5a48}\n"
    ".mark{font-size:11px;font-weight:bold;fill:#fff}\n"
    ".panel{fill:#fff;stroke:#d5d9de;stroke-width:1}.frame{fill:none;stroke:#7d8894;stroke-width:1}\n"
    ".ground{fill:#f7f5f0}.plot{fill:#fbfbfa;stroke:#7d8894;stroke-width:1}\n"
    ".floor{fill:#f1eee6;stroke:#a29c90;stroke-width:1}.grid{stroke:#d9d4c8;stroke-width:0.8;fill:none}\n"
    ".axis{stroke:#7d8894;stroke-width:1;fill:none}\n"
    ".fz{fill:#dfe6ee;stroke:#dfe6ee;stroke-width:1}.fx{fill:#a9b9cb;stroke:#a9b9cb;stroke-width:1}\n"
    ".fy{fill:#7d92aa;stroke:#7d92aa;stroke-width:1}\n"
    ".drop{stroke:#8c8577;stroke-width:1;stroke-dasharray:1 3;fill:none}\n"
    ".ed{stroke:#33475c;stroke-width:0.9;stroke-linecap:round;fill:none}\n"
    ".path{stroke:#d7301f;stroke-width:3.2;stroke-linecap:round;stroke-linejoin:round;fill:none}\n"
    ".halo{stroke:#fff;stroke-width:6;stroke-linecap:round;stroke-linejoin:round;fill:none;opacity:0.85}\n"
    ".ghost{stroke:#d7301f;stroke-width:1.4;stroke-dasharray:5 4;fill:none;opacity:0.75}\n"
    ".shadow{stroke:#8c8577;stroke-width:2;stroke-dasharray:2 3;fill:none;opacity:0.8}\n"
    ".paththin{stroke:#d7301f;stroke-width:2;stroke-linejoin:round;fill:none}\n"
    ".zoombox{fill:none;stroke:#1d2733;stroke-width:1.6}.zoomcase{fill:none;stroke:#fff;stroke-width:4.5}\n"
    ".zlabel{font-size:12px;font-weight:bold;fill:#1d2733;paint-order:stroke;stroke:#fff;stroke-width:3px;stroke-linejoin:round}\n"
    ".wp{fill:#111;stroke:#fff;stroke-width:1.2}\n"
    ".ghostmark{fill:none;stroke:#555;stroke-width:1;stroke-dasharray:2 2;opacity:0.7}\n"
    ".start{fill:#1a9641;stroke:#fff;stroke-width:2}.goal{fill:#7b3294;stroke:#fff;stroke-width:2}\n"
    ".legend{fill:#fff;stroke:#d5d9de;stroke-width:1;opacity:0.92}\n"
    ".infeasible{fill:#f6dcd7;opacity:0.7}.bound{stroke:#2b83ba;stroke-width:1.2;stroke-dasharray:6 4}\n"
    ".conv{stroke:#d7301f;stroke-width:2.2;fill:none}.convend{fill:#d7301f}\n"
    ".gnd{fill:#c3ccd6;stroke:none}.alt{stroke:#d7301f;stroke-width:2.4;stroke-linejoin:round;fill:none}\n"
    ".step{stroke:#34414f;stroke-width:1.8;fill:none}.stem{stroke:#34414f;stroke-width:1.4}\n"
    ".turn{fill:#34414f;stroke:#fff;stroke-width:1}\n"
    ".limit{stroke:#b35806;stroke-width:1.3;stroke-dasharray:6 4}.overlim{fill:#fbe6d4;opacity:0.8}\n"
    ".warnband{stroke:#f1a340;stroke-width:9;stroke-linecap:round;fill:none;opacity:0.8}\n"
    "path.climbwarn{stroke:#e66101;stroke-width:3.6;fill:none}circle.climbwarn,.turnwarn{fill:#e66101;stroke:#fff;stroke-width:1}\n"
    "</style>\n";

// Only in a picture with replans, so that every other picture stays the same bytes.
constexpr const char* kReplanStyle =
    "<style>\n"
    ".flown{stroke:#333;stroke-width:5;stroke-linecap:round;stroke-linejoin:round;fill:none;opacity:0.55}\n"
    ".replan{stroke:#2166ac;stroke-width:2.6;stroke-linecap:round;stroke-linejoin:round;fill:none}\n"
    ".vehicle{fill:#2166ac;stroke:#fff;stroke-width:1.5}\n"
    "</style>\n";

}  // namespace

std::string render_svg(const Scenario& s, const PlanResult& r, const SvgCaption& cap) {
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
                  "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\">\n";
  o += kStyle;
  if (!r.replans.empty()) o += kReplanStyle;
  o += "<rect width=\"100%\" height=\"100%\" fill=\"#f3f4f6\"/>\n";
  std::string headline = s.name + " \u2014 MPSO, preset " + cap.preset + ", seed " + std::to_string(cap.seed);
  headline += r.status == "ok" ? " \u2014 length " + num(static_cast<double>(r.length), 3) : " \u2014 " + r.status;
  o += text(24.0, 38.0, headline, "title");
  std::string sub = "grid " + std::to_string(s.extent[0]) + "\u00d7" + std::to_string(s.extent[1]) + "\u00d7" +
                    std::to_string(s.extent[2]) + ", start (" + std::to_string(s.start.x) + "," +
                    std::to_string(s.start.y) + "," + std::to_string(s.start.z) + ") \u2192 goal (" +
                    std::to_string(s.goal.x) + "," + std::to_string(s.goal.y) + "," + std::to_string(s.goal.z) +
                    "), straight line " + num(static_cast<double>(cap.straight_line), 3) + ", " + std::to_string(r.iterations) +
                    " iterations, " + std::to_string(r.evaluations) + " evaluations";
  if (r.waypoints.size() >= 2) sub += ", " + std::to_string(r.waypoints.size() - 2) + " intermediate waypoints";
  o += text(24.0, 62.0, sub, "sub");

  const Rect main_area{16.0, 80.0, 900.0, 804.0};
  const Rect right_top{932.0, 80.0, 552.0, 470.0};
  const Rect right_bottom{932.0, 562.0, 552.0, 322.0};
  const Rect bottom_left{16.0, 896.0, 900.0, 364.0};
  const Rect bottom_right{932.0, 896.0, 552.0, 364.0};
  const Rect bottom_row{16.0, 896.0, 1468.0, 364.0};

  bool zoomed = false;
  const Window win = path_window(s, r, zoomed);
  bool voxel_view = win.cells() <= kMaxVoxelCells;
  Voxels v;
  if (voxel_view) {
    v = rasterize(s, win);
    // Count exposed faces cheaply first: a city of a million faces is no picture.
    voxel_view = count_faces(v, Camera(-58.0, 26.0), kMaxFaces) <= kMaxFaces;
  }
  if (voxel_view) {
    o += "<g id=\"view3d\">\n";
    o += panel(main_area, zoomed ? "3D view (oblique projection), zoomed to " + range_text(win)
                                 : std::string("3D view (oblique projection)"));
    o += view_3d(s, v, r, main_area);
    o += legend_3d(main_area.x + main_area.w - 210.0, main_area.y + 44.0);
    o += "</g>\n";
    o += top_view(s, win, r, right_top, std::string(zoomed ? "Top view (x-y), zoomed" : "Top view (x-y)") + ", shaded by obstacle height");
  } else {
    o += top_view(s, win, r, main_area, std::string(zoomed ? "Top view (x-y), zoomed" : "Top view (x-y)") + ": height map of the obstacles, path projected");
    o += side_view(s, win, r, right_top);
  }
  o += convergence(r, cap, right_bottom);
  if (zoomed) {
    o += profile_panel(s, r, cap, win, bottom_left);
    o += overview(s, win, r, bottom_right);
  } else {
    o += profile_panel(s, r, cap, win, bottom_row);
  }
  o += "</svg>\n";
  return o;
}

}  // namespace mpso_host
