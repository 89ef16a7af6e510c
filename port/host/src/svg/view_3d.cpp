// The 3D view: obstacles and path in exact painter's order.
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
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "camera.hpp"
#include "elements.hpp"
#include "faces.hpp"
#include "panels.hpp"

namespace mpso_host::svg {

namespace {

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

}  // namespace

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
  Camera cam = view_3d_camera();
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

}  // namespace mpso_host::svg
