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
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "mpso_host/svg.hpp"

namespace mpso_host {
namespace {

using P3 = std::array<double, 3>;

constexpr double kWidth = 1500.0;
constexpr double kHeight = 900.0;
constexpr double kPi = 3.14159265358979323846;
// Worlds above this many cells, or with more exposed faces, get a height map.
constexpr std::size_t kMaxVoxelCells = std::size_t{256} * 256U * 256U;
constexpr std::size_t kMaxFaces = 120000U;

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

std::string esc(const std::string& t) {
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

// Occupancy of the scenario, independent of any compiled grid capacity.
struct Voxels {
  int ex = 0, ey = 0, ez = 0;
  std::vector<std::uint8_t> occ;
  bool in(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < ex && y < ey && z < ez; }
  bool at(int x, int y, int z) const {
    return in(x, y, z) && occ[(static_cast<std::size_t>(z) * static_cast<std::size_t>(ey) + static_cast<std::size_t>(y)) *
                                  static_cast<std::size_t>(ex) +
                              static_cast<std::size_t>(x)] != 0U;
  }
};

Voxels rasterize(const Scenario& s) {
  Voxels v;
  v.ex = s.extent[0];
  v.ey = s.extent[1];
  v.ez = s.extent[2];
  v.occ.assign(static_cast<std::size_t>(v.ex) * static_cast<std::size_t>(v.ey) * static_cast<std::size_t>(v.ez), 0U);
  const auto mark = [&v](int x, int y, int z) {
    if (v.in(x, y, z)) {
      v.occ[(static_cast<std::size_t>(z) * static_cast<std::size_t>(v.ey) + static_cast<std::size_t>(y)) *
                static_cast<std::size_t>(v.ex) +
            static_cast<std::size_t>(x)] = 1U;
    }
  };
  for (const auto& b : s.boxes)
    for (int z = b.min.z; z <= b.max.z; ++z)
      for (int y = b.min.y; y <= b.max.y; ++y)
        for (int x = b.min.x; x <= b.max.x; ++x) mark(x, y, z);
  for (const auto& c : s.cells) mark(c.x, c.y, c.z);
  return v;
}

// Column heights (top occupied z + 1, 0 when free), downsampled by `block`
// cells per side taking the maximum, so a huge map stays a readable file.
struct HeightMap {
  int nx = 0, ny = 0, block = 1;
  std::vector<int> h;
  int at(int x, int y) const { return h[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x)]; }
};

HeightMap height_map(const Scenario& s, int block) {
  HeightMap m;
  m.block = block;
  m.nx = (s.extent[0] + block - 1) / block;
  m.ny = (s.extent[1] + block - 1) / block;
  m.h.assign(static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny), 0);
  const auto raise = [&m](int x, int y, int top) {
    if (x < 0 || y < 0) return;
    const std::size_t i = static_cast<std::size_t>(y / m.block) * static_cast<std::size_t>(m.nx) +
                          static_cast<std::size_t>(x / m.block);
    if (i < m.h.size() && m.h[i] < top) m.h[i] = top;
  };
  for (const auto& b : s.boxes)
    for (int y = b.min.y; y <= b.max.y; ++y)
      for (int x = b.min.x; x <= b.max.x; ++x) raise(x, y, b.max.z + 1);
  for (const auto& c : s.cells) raise(c.x, c.y, c.z + 1);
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

struct Rect {
  double x, y, w, h;
};

// Panel frame with a caption above it.
std::string panel(const Rect& r, const std::string& caption) {
  return "<rect x=\"" + num(r.x) + "\" y=\"" + num(r.y) + "\" width=\"" + num(r.w) + "\" height=\"" + num(r.h) +
         "\" class=\"panel\"/>\n" + text(r.x + 12.0, r.y + 24.0, caption, "cap");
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

  // Scale and offset so that the whole grid volume fits the rectangle.
  void fit(const int extent[3], const Rect& r) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int k = 0; k < 8; ++k) {
      const P3 c = {(k & 1) ? extent[0] - 0.5 : -0.5, (k & 2) ? extent[1] - 0.5 : -0.5,
                    (k & 4) ? extent[2] - 0.5 : -0.5};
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

// One drawable, sorted by the depth key of the cell it belongs to.
struct Item {
  long key;
  std::string svg;
};

void add_faces(const Voxels& v, const Camera& cam, std::vector<Item>& items) {
  static const char* kFaceClass[3] = {"fx", "fy", "fz"};
  for (int z = 0; z < v.ez; ++z)
    for (int y = 0; y < v.ey; ++y)
      for (int x = 0; x < v.ex; ++x) {
        if (!v.at(x, y, z)) continue;
        const int c[3] = {x, y, z};
        const long key = static_cast<long>(cam.sign[0]) * x + static_cast<long>(cam.sign[1]) * y +
                         static_cast<long>(cam.sign[2]) * z;
        std::string faces, edges;
        for (int a = 0; a < 3; ++a) {
          int n[3] = {x, y, z};
          n[a] += cam.sign[a];
          if (v.at(n[0], n[1], n[2])) continue;  // hidden behind its neighbour
          const int b = (a + 1) % 3, d = (a + 2) % 3;
          // Corners of the face, going round: (b,d) = (-,-), (+,-), (+,+), (-,+).
          P3 q[4];
          const double sb[4] = {-0.5, 0.5, 0.5, -0.5}, sd[4] = {-0.5, -0.5, 0.5, 0.5};
          for (int k = 0; k < 4; ++k) {
            P3 p = {static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
            p[static_cast<std::size_t>(a)] += 0.5 * cam.sign[a];
            p[static_cast<std::size_t>(b)] += sb[k];
            p[static_cast<std::size_t>(d)] += sd[k];
            q[k] = p;
          }
          faces += "<path class=\"" + std::string(kFaceClass[a]) + "\" d=\"M" + cam.pt(q[0]) + "L" + cam.pt(q[1]) +
                   "L" + cam.pt(q[2]) + "L" + cam.pt(q[3]) + "Z\"/>\n";
          // Edge k joins q[k] and q[k+1]; its coplanar neighbour lies across it.
          const int across_axis[4] = {d, b, d, b};
          const int across_dir[4] = {-1, 1, 1, -1};
          for (int k = 0; k < 4; ++k) {
            int m[3] = {c[0], c[1], c[2]};
            m[across_axis[k]] += across_dir[k];
            int mf[3] = {m[0], m[1], m[2]};
            mf[a] += cam.sign[a];
            const bool continues = v.at(m[0], m[1], m[2]) && !v.at(mf[0], mf[1], mf[2]);
            if (!continues) edges += "<path class=\"ed\" d=\"M" + cam.pt(q[k]) + "L" + cam.pt(q[(k + 1) % 4]) + "\"/>\n";
          }
        }
        if (!faces.empty()) items.push_back({key, faces + edges});
      }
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
      items.push_back({key, std::move(svg)});
    }
  }
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    long key = 0;
    for (std::size_t ax = 0; ax < 3; ++ax) {
      const double cell = cam.sign[ax] > 0 ? std::ceil(pts[i][ax] - 0.5) : std::floor(pts[i][ax] + 0.5);
      key += cam.sign[ax] * static_cast<long>(cell);
    }
    items.push_back({key, "<circle cx=\"" + num(cam.sx(pts[i])) + "\" cy=\"" + num(cam.sy(pts[i])) +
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
  const Rect inner{area.x + 30.0, area.y + 50.0, area.w - 60.0, area.h - 80.0};
  cam.fit(s.extent, inner);
  std::string o;
  const double ex = s.extent[0] - 0.5, ey = s.extent[1] - 0.5, ez = s.extent[2] - 0.5;
  // Floor at the bottom of the volume, with a grid and the path's shadow.
  const P3 f00 = {-0.5, -0.5, -0.5}, f10 = {ex, -0.5, -0.5}, f11 = {ex, ey, -0.5}, f01 = {-0.5, ey, -0.5};
  o += "<path class=\"floor\" d=\"M" + cam.pt(f00) + "L" + cam.pt(f10) + "L" + cam.pt(f11) + "L" + cam.pt(f01) + "Z\"/>\n";
  const int big = std::max(s.extent[0], std::max(s.extent[1], s.extent[2]));
  const double step = nice_step(big, 5);
  for (const double g : ticks(0.0, s.extent[0] - 1, step)) {
    o += "<path class=\"grid\" d=\"M" + cam.pt({g, -0.5, -0.5}) + "L" + cam.pt({g, ey, -0.5}) + "\"/>\n";
    o += text(cam.sx({g, -0.5, -0.5}), cam.sy({g, -0.5, -0.5}) + 16.0, num(g, 0), "tick", "middle");
  }
  for (const double g : ticks(0.0, s.extent[1] - 1, step)) {
    o += "<path class=\"grid\" d=\"M" + cam.pt({-0.5, g, -0.5}) + "L" + cam.pt({ex, g, -0.5}) + "\"/>\n";
    o += text(cam.sx({ex, g, -0.5}) + 8.0, cam.sy({ex, g, -0.5}) + 12.0, num(g, 0), "tick", "start");
  }
  // Vertical axis on the corner nearest the left edge of the picture, where
  // no obstacle can stand in front of it.
  const P3 zb = {-0.5, -0.5, -0.5}, zt = {-0.5, -0.5, ez};
  o += "<path class=\"axis\" d=\"M" + cam.pt(zb) + "L" + cam.pt(zt) + "\"/>\n";
  for (const double g : ticks(0.0, s.extent[2] - 1, step)) {
    const P3 p = {-0.5, -0.5, g};
    o += "<path class=\"axis\" d=\"M" + cam.pt(p) + "l-6 0\"/>\n";
    o += text(cam.sx(p) - 10.0, cam.sy(p) + 4.0, num(g, 0), "tick", "end");
  }
  o += text(cam.sx({ex / 2.0, -0.5, -0.5}) - 14.0, cam.sy({ex / 2.0, -0.5, -0.5}) + 36.0, "x", "axl", "middle");
  o += text(cam.sx({ex, ey / 2.0, -0.5}) + 34.0, cam.sy({ex, ey / 2.0, -0.5}) + 30.0, "y", "axl", "middle");
  o += text(cam.sx(zt) - 30.0, cam.sy(zt) + 4.0, "z", "axl", "middle");
  const std::vector<P3> pts = path_points(r);
  if (pts.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i) d += (i == 0 ? "M" : "L") + cam.pt({pts[i][0], pts[i][1], -0.5});
    o += "<path class=\"shadow\" d=\"" + d + "\"/>\n";
  }
  for (const mpso::Cell& c : {s.start, s.goal}) {
    const P3 top = {static_cast<double>(c.x), static_cast<double>(c.y), static_cast<double>(c.z)};
    const P3 foot = {top[0], top[1], -0.5};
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
    items.push_back({key_of(s.start), both.substr(0, split)});
    items.push_back({key_of(s.goal), both.substr(split)});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
  for (const Item& it : items) o += it.svg;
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

// Maps cell coordinates of a (w x h)-cell plane onto a rectangle, y up.
struct Plane {
  double x0 = 0.0, y0 = 0.0, cs = 1.0;
  int w = 1, h = 1;
  Plane(int cw, int ch, const Rect& r) : w(cw), h(ch) {
    cs = std::min(r.w / cw, r.h / ch);
    x0 = r.x + (r.w - cs * cw) / 2.0;
    y0 = r.y + (r.h - cs * ch) / 2.0;
  }
  double px(double x) const { return x0 + (x + 0.5) * cs; }
  double py(double y) const { return y0 + (h - 0.5 - y) * cs; }
};

std::string plane_axes(const Plane& pl, const char* xl, const char* yl) {
  std::string o = "<rect x=\"" + num(pl.x0) + "\" y=\"" + num(pl.y0) + "\" width=\"" + num(pl.cs * pl.w) +
                  "\" height=\"" + num(pl.cs * pl.h) + "\" class=\"frame\"/>\n";
  const double sx = nice_step(pl.w, 5), sy = nice_step(pl.h, 5);
  const double bottom = pl.y0 + pl.cs * pl.h;
  for (const double g : ticks(0.0, pl.w - 1, sx)) {
    o += line(pl.px(g), bottom, pl.px(g), bottom + 5.0, "axis");
    o += text(pl.px(g), bottom + 18.0, num(g, 0), "tick", "middle");
  }
  for (const double g : ticks(0.0, pl.h - 1, sy)) {
    o += line(pl.x0 - 5.0, pl.py(g), pl.x0, pl.py(g), "axis");
    o += text(pl.x0 - 8.0, pl.py(g) + 4.0, num(g, 0), "tick", "end");
  }
  o += text(pl.x0 + pl.cs * pl.w / 2.0, bottom + 36.0, xl, "axl", "middle");
  o += text(pl.x0 - 34.0, pl.y0 + pl.cs * pl.h / 2.0, yl, "axl", "middle");
  return o;
}

// Cells of a 2D field drawn as rectangles: runs of equal value along x,
// merged with identical runs in the rows above (few elements, no seams).
template <class Value>
std::string field_runs(const Plane& pl, int nx, int ny, int block, const Value& value, int vmax) {
  struct Run {
    int x0, x1, val, y0;
  };
  std::string o;
  const auto emit = [&](const Run& r, int y_end) {
    const std::string colour = ramp(static_cast<double>(r.val) / vmax);
    const double left = pl.x0 + r.x0 * block * pl.cs;
    const double right = std::min(pl.x0 + r.x1 * block * pl.cs, pl.x0 + pl.w * pl.cs);
    const double top = pl.y0 + (pl.h - std::min(y_end * block, pl.h)) * pl.cs;
    const double bot = pl.y0 + (pl.h - r.y0 * block) * pl.cs;
    o += "<rect x=\"" + num(left, 2) + "\" y=\"" + num(top, 2) + "\" width=\"" + num(right - left, 2) +
         "\" height=\"" + num(bot - top, 2) + "\" fill=\"" + colour + "\" stroke=\"" + colour +
         "\" stroke-width=\"0.6\"/>\n";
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
  return o;
}

std::string flat_path(const Plane& pl, const PlanResult& r, int ax, int ay, const Scenario& s, double mark_r) {
  std::string o;
  if (r.waypoints.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
      d += (i == 0 ? "M" : "L") + num(pl.px(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ax)]))) + " " +
           num(pl.py(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ay)])));
    }
    o += "<path class=\"halo\" d=\"" + d + "\"/><path class=\"path\" d=\"" + d + "\"/>\n";
    for (std::size_t i = 1; i + 1 < r.waypoints.size(); ++i) {
      o += "<circle cx=\"" + num(pl.px(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ax)]))) + "\" cy=\"" +
           num(pl.py(static_cast<double>(r.waypoints[i][static_cast<std::size_t>(ay)]))) + "\" r=\"3.2\" class=\"wp\"/>\n";
    }
  }
  const int sc[3] = {s.start.x, s.start.y, s.start.z}, gc[3] = {s.goal.x, s.goal.y, s.goal.z};
  o += endpoint_marks(pl.px(sc[ax]), pl.py(sc[ay]), pl.px(gc[ax]), pl.py(gc[ay]), mark_r);
  return o;
}

std::string legend_bar(double x, double y, double w, int vmax, const char* label) {
  std::string o = "<defs><linearGradient id=\"hg\"><stop offset=\"0\" stop-color=\"" + ramp(0.0) +
                  "\"/><stop offset=\"1\" stop-color=\"" + ramp(1.0) + "\"/></linearGradient></defs>\n";
  o += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"9\" fill=\"url(#hg)\" stroke=\"#7d8894\"/>\n";
  o += text(x - 6.0, y + 9.0, "1", "tick", "end");
  o += text(x + w + 6.0, y + 9.0, std::to_string(vmax), "tick", "start");
  o += text(x + w + 34.0, y + 9.0, label, "tick", "start");
  return o;
}

std::string top_view(const Scenario& s, const PlanResult& r, const Rect& area, const char* caption) {
  std::string o = panel(area, caption);
  const int block = std::max(1, (std::max(s.extent[0], s.extent[1]) + 399) / 400);
  const HeightMap hm = height_map(s, block);
  const Rect inner{area.x + 58.0, area.y + 40.0, area.w - 78.0, area.h - 100.0};
  const Plane pl(s.extent[0], s.extent[1], inner);
  o += "<rect x=\"" + num(pl.x0) + "\" y=\"" + num(pl.y0) + "\" width=\"" + num(pl.cs * pl.w) + "\" height=\"" +
       num(pl.cs * pl.h) + "\" class=\"ground\"/>\n";
  o += field_runs(pl, hm.nx, hm.ny, block, [&hm](int x, int y) { return hm.at(x, y); }, s.extent[2]);
  o += plane_axes(pl, "x", "y");
  o += flat_path(pl, r, 0, 1, s, pl.cs > 14.0 ? 8.0 : 7.0);
  o += legend_bar(area.x + area.w - 230.0, area.y + area.h - 22.0, 120.0, s.extent[2], "top height z");
  return o;
}

// Side elevation (x-z), obstacles projected along y: for the height-map layout.
std::string side_view(const Scenario& s, const PlanResult& r, const Rect& area) {
  std::string o = panel(area, "Side view (x-z), obstacles projected along y");
  const int block = std::max(1, (std::max(s.extent[0], s.extent[2]) + 399) / 400);
  const int nx = (s.extent[0] + block - 1) / block, nz = (s.extent[2] + block - 1) / block;
  std::vector<int> depth(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz), 0);
  const auto mark = [&](int x, int z) {
    depth[static_cast<std::size_t>(z / block) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x / block)] = 1;
  };
  for (const auto& b : s.boxes)
    for (int z = b.min.z; z <= b.max.z; ++z)
      for (int x = b.min.x; x <= b.max.x; ++x) mark(x, z);
  for (const auto& c : s.cells) mark(c.x, c.z);
  const Rect inner{area.x + 58.0, area.y + 40.0, area.w - 78.0, area.h - 90.0};
  const Plane pl(s.extent[0], s.extent[2], inner);
  o += "<rect x=\"" + num(pl.x0) + "\" y=\"" + num(pl.y0) + "\" width=\"" + num(pl.cs * pl.w) + "\" height=\"" +
       num(pl.cs * pl.h) + "\" class=\"ground\"/>\n";
  o += field_runs(pl, nx, nz, block,
                  [&](int x, int z) { return depth[static_cast<std::size_t>(z) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x)] * 2; },
                  3);
  o += plane_axes(pl, "x", "z");
  o += flat_path(pl, r, 0, 2, s, 7.0);
  return o;
}

std::string convergence(const PlanResult& r, const SvgCaption& cap, const Rect& area) {
  std::string o = panel(area, "Convergence: gbest path length per iteration");
  const double line_length = static_cast<double>(cap.straight_line);
  const Rect pr{area.x + 70.0, area.y + 44.0, area.w - 96.0, area.h - 96.0};
  if (r.convergence.empty()) {
    o += text(pr.x + pr.w / 2.0, pr.y + pr.h / 2.0,
              r.status == "unreachable" ? "no search: the goal is proven unreachable" : "no samples", "note", "middle");
    return o;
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
  o += "<rect x=\"" + num(pr.x) + "\" y=\"" + num(pr.y) + "\" width=\"" + num(pr.w) + "\" height=\"" + num(pr.h) +
       "\" class=\"plot\"/>\n";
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
    o += "<rect x=\"" + num(pr.x) + "\" y=\"" + num(pr.y) + "\" width=\"" + num(X(end) - pr.x) + "\" height=\"" +
         num(pr.h) + "\" class=\"infeasible\"/>\n";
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
    o += "<defs><clipPath id=\"plotclip\"><rect x=\"" + num(pr.x) + "\" y=\"" + num(pr.y) + "\" width=\"" +
         num(pr.w) + "\" height=\"" + num(pr.h) + "\"/></clipPath></defs>\n";
    o += "<path class=\"conv\" clip-path=\"url(#plotclip)\" d=\"" + d + "\"/>\n";
    if (clipped) o += text(pr.x + pr.w - 6.0, pr.y + 16.0, "scale clipped: early gbest lengths are off the top", "note", "end");
    o += "<circle cx=\"" + num(X(it_max)) + "\" cy=\"" + num(last_y) + "\" r=\"4\" class=\"convend\"/>\n";
  }
  return o;
}

constexpr const char* kStyle =
    "<style>\n"
    "text{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;fill:#1d2733}\n"
    ".title{font-size:24px;font-weight:bold}.sub{font-size:15px;fill:#4a5868}\n"
    ".cap{font-size:15px;font-weight:bold;fill:#34414f}.tick{font-size:11px;fill:#56606b}\n"
    ".axl{font-size:14px;font-style:italic;fill:#34414f}.note{font-size:12px;fill:#6a5a48}\n"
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
    ".wp{fill:#111;stroke:#fff;stroke-width:1.2}\n"
    ".ghostmark{fill:none;stroke:#555;stroke-width:1;stroke-dasharray:2 2;opacity:0.7}\n"
    ".start{fill:#1a9641;stroke:#fff;stroke-width:2}.goal{fill:#7b3294;stroke:#fff;stroke-width:2}\n"
    ".legend{fill:#fff;stroke:#d5d9de;stroke-width:1;opacity:0.92}\n"
    ".infeasible{fill:#f6dcd7;opacity:0.7}.bound{stroke:#2b83ba;stroke-width:1.2;stroke-dasharray:6 4}\n"
    ".conv{stroke:#d7301f;stroke-width:2.2;fill:none}.convend{fill:#d7301f}\n"
    "</style>\n";

}  // namespace

std::string render_svg(const Scenario& s, const PlanResult& r, const SvgCaption& cap) {
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
                  "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\">\n";
  o += kStyle;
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
  const std::size_t cells = static_cast<std::size_t>(s.extent[0]) * static_cast<std::size_t>(s.extent[1]) *
                            static_cast<std::size_t>(s.extent[2]);
  bool voxel_view = cells <= kMaxVoxelCells;
  Voxels v;
  if (voxel_view) {
    v = rasterize(s);
    // Count exposed faces cheaply first: a city of a million faces is no picture.
    std::size_t faces = 0;
    const Camera cam(-58.0, 26.0);
    for (int z = 0; z < v.ez && faces <= kMaxFaces; ++z)
      for (int y = 0; y < v.ey; ++y)
        for (int x = 0; x < v.ex; ++x) {
          if (!v.at(x, y, z)) continue;
          faces += v.at(x + cam.sign[0], y, z) ? 0U : 1U;
          faces += v.at(x, y + cam.sign[1], z) ? 0U : 1U;
          faces += v.at(x, y, z + cam.sign[2]) ? 0U : 1U;
        }
    voxel_view = faces <= kMaxFaces;
  }
  if (voxel_view) {
    o += panel(main_area, "3D view (oblique projection)");
    o += view_3d(s, v, r, main_area);
    o += legend_3d(main_area.x + main_area.w - 210.0, main_area.y + 44.0);
    o += top_view(s, r, right_top, "Top view (x-y), shaded by obstacle height");
  } else {
    o += top_view(s, r, main_area, "Top view (x-y): height map of the obstacles, path projected");
    o += side_view(s, r, right_top);
  }
  o += convergence(r, cap, right_bottom);
  o += "</svg>\n";
  return o;
}

}  // namespace mpso_host
