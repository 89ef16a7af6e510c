// The SVG picture: well formed, a profile panel that draws the flight limits
// only when they are set and flags what breaks them, metres from a frame, and
// a zoom with an overview on a map much larger than the path.
#include <doctest/doctest.h>

#include <cstddef>
#include <string>

#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/svg.hpp"

namespace {

using mpso_host::PlanResult;
using mpso_host::Scenario;
using mpso_host::SvgCaption;

// Look for attributes ("class=\"x\""), not bare names: the style sheet names every class.
bool has(const std::string& svg, const std::string& what) { return svg.find(what) != std::string::npos; }

std::size_t count(const std::string& svg, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + what.size())) ++n;
  return n;
}

// How many times the profile draws each limit line, as "climb descent turn"
// ("0 0 0": none; "1 1 1": each once).
std::string limit_line_counts(const std::string& svg) {
  return std::to_string(count(svg, "id=\"limit-climb\"")) + " " + std::to_string(count(svg, "id=\"limit-descent\"")) +
         " " + std::to_string(count(svg, "id=\"limit-turn\""));
}

// Every "<g" closed by a "</g>", and never a close before its open.
bool balanced_groups(const std::string& svg) {
  long depth = 0;
  for (std::size_t i = 0; i + 2 < svg.size(); ++i) {
    if (svg.compare(i, 3, "<g ") == 0 || svg.compare(i, 3, "<g>") == 0) ++depth;
    if (svg.compare(i, 4, "</g>") == 0 && --depth < 0) return false;
  }
  return depth == 0;
}

bool well_formed(const std::string& svg) {
  const std::string tail = "</svg>\n";
  return svg.rfind("<svg ", 0) == 0 && svg.size() > tail.size() &&
         svg.compare(svg.size() - tail.size(), tail.size(), tail) == 0 && count(svg, "<svg ") == 1 &&
         balanced_groups(svg);
}

// A 25^3 world with one tower, flown over by a path that climbs at 45
// degrees, then levels off: a 45 degree turn at the middle waypoint.
Scenario small_world() {
  Scenario s;
  s.name = "tower";
  s.extent[0] = s.extent[1] = s.extent[2] = 25;
  s.start = {0, 0, 0};
  s.goal = {20, 0, 10};
  s.boxes.push_back({{12, 3, 0}, {15, 6, 8}});
  return s;
}

PlanResult climb_then_level() {
  PlanResult r;
  r.status = "ok";
  r.waypoints = {{0.0F, 0.0F, 0.0F}, {10.0F, 0.0F, 10.0F}, {20.0F, 0.0F, 10.0F}};
  r.length = 24.142136F;
  r.iterations = 2;
  r.evaluations = 20;
  r.convergence = {{0, 0, 26.0F}, {1, 0, 25.0F}, {2, 0, 24.142136F}};
  return r;
}

SvgCaption caption(float climb, float descent, float turn) {
  SvgCaption c;
  c.preset = "tuned";
  c.seed = 1;
  c.straight_line = 22.36068F;
  c.max_climb_deg = climb;
  c.max_descent_deg = descent;
  c.max_turn_deg = turn;
  return c;
}

// A 400x300x100 map, a path of some 20 cells in it, an obstacle beside the
// path and, when asked, one far away.
Scenario large_map(bool near_box, bool far_box) {
  Scenario s;
  s.name = "large";
  s.extent[0] = 400;
  s.extent[1] = 300;
  s.extent[2] = 100;
  s.start = {100, 100, 20};
  s.goal = {120, 110, 25};
  if (near_box) s.boxes.push_back({{108, 96, 0}, {112, 100, 30}});
  if (far_box) s.boxes.push_back({{300, 250, 0}, {320, 270, 60}});
  return s;
}

PlanResult short_path(const Scenario& s) {
  PlanResult r;
  r.status = "ok";
  r.waypoints = {{static_cast<float>(s.start.x), static_cast<float>(s.start.y), static_cast<float>(s.start.z)},
                 {110.0F, 104.0F, 22.0F},
                 {static_cast<float>(s.goal.x), static_cast<float>(s.goal.y), static_cast<float>(s.goal.z)}};
  r.length = 23.0F;
  r.convergence = {{0, 0, 23.0F}};
  return r;
}

}  // namespace

TEST_CASE("svg: the picture is well formed and has every panel") {
  const std::string svg = mpso_host::render_svg(small_world(), climb_then_level(), caption(0, 0, 0));
  CHECK(well_formed(svg));
  CHECK(has(svg, "<g id=\"view3d\">"));
  CHECK(has(svg, "<g id=\"topview\">"));
  CHECK(has(svg, "<g id=\"convergence\">"));
  CHECK(has(svg, "<g id=\"profile\">"));
  CHECK(has(svg, "horizontal distance along the path (cells)"));
  CHECK(has(svg, "steepest climb 45\u00b0"));
  CHECK(has(svg, "sharpest turn 45\u00b0"));
  // Without a path the profile says so instead of plotting nothing.
  PlanResult none;
  none.status = "no_path";
  const std::string empty = mpso_host::render_svg(small_world(), none, caption(40, 40, 40));
  CHECK(well_formed(empty));
  CHECK(has(empty, "no path: nothing to profile"));
  CHECK_FALSE(has(empty, "limit-climb"));
}

TEST_CASE("svg profile: limit lines only when limits are set") {
  const std::string off = mpso_host::render_svg(small_world(), climb_then_level(), caption(0, 0, 0));
  CHECK(limit_line_counts(off) == "0 0 0");
  CHECK(has(off, "no climb limit"));
  CHECK(has(off, "no turn limit"));
  // 90 degrees and more is no slope limit, 180 and more no turn limit, as in FlightLimits.
  const std::string beyond = mpso_host::render_svg(small_world(), climb_then_level(), caption(90, 95, 180));
  CHECK_FALSE(has(beyond, "class=\"limit\""));

  const std::string on = mpso_host::render_svg(small_world(), climb_then_level(), caption(50, 30, 60));
  CHECK(well_formed(on));
  CHECK(limit_line_counts(on) == "1 1 1");
  CHECK(has(on, "climb limit 50\u00b0"));
  CHECK(has(on, "descent limit 30\u00b0"));
  // Within every limit: nothing flagged.
  CHECK_FALSE(has(on, "class=\"climbwarn\""));
  CHECK_FALSE(has(on, "class=\"turnwarn\""));
  CHECK_FALSE(has(on, "class=\"warnband\""));

  const std::string climb_only = mpso_host::render_svg(small_world(), climb_then_level(), caption(50, 0, 0));
  CHECK(limit_line_counts(climb_only) == "1 0 0");
}

TEST_CASE("svg profile: a segment over a limit is drawn in the warning colour") {
  // (0,0,0) -> (10,0,10) climbs at 45 degrees: over 40, the level segment is not.
  const std::string svg = mpso_host::render_svg(small_world(), climb_then_level(), caption(40, 0, 0));
  CHECK(count(svg, "<path class=\"climbwarn\"") == 1);
  CHECK(count(svg, "class=\"warnband\"") == 1);
  CHECK_FALSE(has(svg, "class=\"turnwarn\""));
  // The flagged run is the first segment's: it starts where the plot starts.
  const auto first_point = [&svg](const std::string& prefix) {
    const std::size_t at = svg.find(prefix);
    if (at == std::string::npos) return std::string("absent");
    const std::size_t from = at + prefix.size();
    return svg.substr(from, svg.find('H', from) - from);
  };
  const std::string warn_start = first_point("<path class=\"climbwarn\" d=\"M");
  CHECK(warn_start != "absent");
  CHECK(warn_start == first_point("<path class=\"step\" d=\"M"));

  // The 45 degree turn at the middle waypoint against a 30 degree limit.
  const std::string turn = mpso_host::render_svg(small_world(), climb_then_level(), caption(0, 0, 30));
  CHECK(count(turn, "class=\"turnwarn\"") == 1);
  CHECK_FALSE(has(turn, "class=\"climbwarn\""));

  // A descent is held to the descent limit, not the climb limit.
  PlanResult down = climb_then_level();
  down.waypoints = {{0.0F, 0.0F, 10.0F}, {10.0F, 0.0F, 0.0F}, {20.0F, 0.0F, 0.0F}};
  Scenario s = small_world();
  s.start = {0, 0, 10};
  s.goal = {20, 0, 0};
  CHECK_FALSE(has(mpso_host::render_svg(s, down, caption(40, 0, 0)), "class=\"climbwarn\""));
  CHECK(count(mpso_host::render_svg(s, down, caption(0, 40, 0)), "<path class=\"climbwarn\"") == 1);
  CHECK(has(mpso_host::render_svg(s, down, caption(0, 40, 0)), "steepest descent 45\u00b0"));
}

TEST_CASE("svg profile: metres and altitude above sea level from the frame") {
  Scenario s = small_world();
  const std::string cells = mpso_host::render_svg(s, climb_then_level(), caption(0, 0, 0));
  CHECK(has(cells, "altitude z (cells)"));
  CHECK_FALSE(has(cells, "(m)"));

  s.frame.cell_size = 2.0;
  s.frame.map_offset_m[2] = 5.0;
  const std::string metres = mpso_host::render_svg(s, climb_then_level(), caption(0, 0, 0));
  CHECK(has(metres, "horizontal distance along the path (m)"));
  CHECK(has(metres, "altitude z (m)"));
  CHECK(has(metres, "altitude 5 \u2192 25"));  // 5 + 0 * 2 and 5 + 10 * 2

  s.frame.has_geodetic = true;
  s.frame.origin_alt_m = 312.5;
  const std::string amsl = mpso_host::render_svg(s, climb_then_level(), caption(0, 0, 0));
  CHECK(has(amsl, "altitude AMSL (m)"));
  CHECK(has(amsl, "altitude 312.5 \u2192 332.5"));
  // Angles do not depend on the unit.
  CHECK(has(amsl, "steepest climb 45\u00b0"));
}

TEST_CASE("svg zoom: a short path on a large map gets a zoom and an overview") {
  const Scenario s = large_map(true, true);
  const std::string svg = mpso_host::render_svg(s, short_path(s), caption(0, 0, 0));
  CHECK(well_formed(svg));
  CHECK(count(svg, "<g id=\"overview\">") == 1);
  CHECK(count(svg, "class=\"zoombox\"") == 1);
  // Bounding box x 100-120, y 100-110, z 20-25 grown by max(8, 20 / 2) = 10 cells.
  CHECK(has(svg, "zoomed to x 90\u2013130, y 90\u2013120, z 10\u201335"));
  CHECK(has(svg, "<g id=\"view3d\">"));  // the window is small enough for faces
  CHECK(has(svg, "class=\"fz\""));

  // Obstacles outside the window are not drawn in the 3D view.
  const Scenario far_only = large_map(false, true);
  const std::string far = mpso_host::render_svg(far_only, short_path(far_only), caption(0, 0, 0));
  CHECK(has(far, "<g id=\"overview\">"));
  CHECK_FALSE(has(far, "class=\"fz\""));
  CHECK_FALSE(has(far, "class=\"fx\""));
  CHECK_FALSE(has(far, "class=\"fy\""));

  // Clipped to the map at a corner: a margin of 8 cells, nothing below zero.
  Scenario corner = large_map(false, false);
  corner.start = {2, 2, 2};
  corner.goal = {12, 8, 4};
  PlanResult r = short_path(corner);
  r.waypoints = {{2.0F, 2.0F, 2.0F}, {12.0F, 8.0F, 4.0F}};
  CHECK(has(mpso_host::render_svg(corner, r, caption(0, 0, 0)), "zoomed to x 0\u201320, y 0\u201316, z 0\u201312"));
}

TEST_CASE("svg zoom: no zoom where the path covers the world") {
  const std::string svg = mpso_host::render_svg(small_world(), climb_then_level(), caption(0, 0, 0));
  CHECK_FALSE(has(svg, "id=\"overview\""));
  CHECK_FALSE(has(svg, "class=\"zoombox\""));
  CHECK(has(svg, ">3D view (oblique projection)</text>"));
  // The profile then takes the whole bottom row.
  CHECK(has(svg, "<g id=\"profile\">\n<rect x=\"16\" y=\"896\" width=\"1468\""));
}
