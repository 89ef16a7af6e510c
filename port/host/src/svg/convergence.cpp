// The convergence plot: gbest's length after every iteration against the
// straight line, the iterations whose gbest still collides shaded.
#include <algorithm>
#include <cstdint>
#include <string>

#include "elements.hpp"
#include "panels.hpp"

namespace mpso_host::svg {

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

}  // namespace mpso_host::svg
