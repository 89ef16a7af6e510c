// The flat views: the top view (obstacles shaded by height), the side view
// of the height-map layout, and the overview of the whole map when the other
// views are zoomed.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "elements.hpp"
#include "panels.hpp"

namespace mpso_host::svg {

namespace {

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

}  // namespace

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

}  // namespace mpso_host::svg
