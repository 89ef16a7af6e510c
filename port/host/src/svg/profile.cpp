// The profile panel: altitude over the obstacles below the path, climb angle
// per segment and turn angle per waypoint against horizontal distance, with
// the flight limits when they are set and what breaks them in orange.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "elements.hpp"
#include "mpso_host/flight_profile.hpp"
#include "panels.hpp"

namespace mpso_host::svg {

namespace {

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

}  // namespace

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

}  // namespace mpso_host::svg
