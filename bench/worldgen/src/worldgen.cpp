#include "mpso_worldgen/worldgen.hpp"

#include <string>

#include "mpso/xorshift.hpp"

namespace mpso_worldgen {
namespace {

using mpso::Cell;
using mpso::CellBox;
using mpso_host::Scenario;

int clamp_edge(int edge) { return edge < kMinEdge ? kMinEdge : (edge > kMaxEdge ? kMaxEdge : edge); }

// Uniform integer in [lo, hi] (hi >= lo).
int pick(mpso::Xorshift32& rng, int lo, int hi) {
  return lo + static_cast<int>(rng.below(static_cast<std::uint32_t>(hi - lo + 1)));
}

Scenario empty_world(const char* kind, int edge, std::uint32_t seed) {
  Scenario s;
  s.name = std::string(kind) + "-" + std::to_string(edge) + "-s" + std::to_string(seed);
  s.extent[0] = s.extent[1] = s.extent[2] = edge;
  return s;
}

bool footprint_near(const CellBox& b, const Cell& c, int margin) {
  return c.x >= b.min.x - margin && c.x <= b.max.x + margin && c.y >= b.min.y - margin && c.y <= b.max.y + margin;
}

// Largest building side: footprints grow with the city, as in Fig. 1.
int max_side(int edge) { return edge / 6 + 2; }

// Buildings for a city of `area` ground cells: the summed footprints are
// kDensity times the area (so about 1 - e^-0.55 = 42% of the ground is built
// over, at every edge), which blocks the straight line yet leaves streets.
int city_count(int edge, int area) {
  constexpr double kDensity = 0.55;
  const int m = max_side(edge);
  double mean_footprint = 0.0;  // sides are uniform in [2, m]
  for (int side = 2; side <= m; ++side) mean_footprint += static_cast<double>(side * side);
  mean_footprint /= static_cast<double>(m - 1);
  return static_cast<int>(kDensity * static_cast<double>(area) / mean_footprint) + 3;
}

// Buildings on the ground between x = lo and x = hi; none stands on or next to
// the columns of the cells in `keep_free`, and none reaches the top layer.
void add_city(Scenario& s, mpso::Xorshift32& rng, int lo, int hi, int count, const Cell* keep_free, int n_keep) {
  const int edge = s.extent[0];
  for (int tries = 0, placed = 0; placed < count && tries < count * 20; ++tries) {
    const int side = pick(rng, 2, max_side(edge));
    const int x0 = pick(rng, lo, hi - side + 1);
    const int y0 = pick(rng, 1, edge - 1 - side);
    const int height = pick(rng, edge / 5, (edge * 4) / 5);
    const CellBox b{{x0, y0, 0}, {x0 + side - 1, y0 + side - 1, height - 1}};
    bool ok = true;
    for (int k = 0; k < n_keep; ++k) ok = ok && !footprint_near(b, keep_free[k], 1);
    if (!ok) continue;
    s.boxes.push_back(b);
    ++placed;
  }
}

}  // namespace

Scenario generate_urban(int edge_in, std::uint32_t seed) {
  const int edge = clamp_edge(edge_in);
  Scenario s = empty_world("urban", edge, seed);
  mpso::Xorshift32 rng(seed);
  // Start low on the x = 1 side, goal low-to-mid across the city at x = edge - 2.
  s.start = Cell{1, pick(rng, 1, edge - 2), 1};
  s.goal = Cell{edge - 2, pick(rng, 1, edge - 2), pick(rng, 1, edge / 3)};
  const Cell keep[2] = {s.start, s.goal};
  add_city(s, rng, 3, edge - 4, city_count(edge, (edge - 6) * (edge - 2)), keep, 2);
  return s;
}

Scenario generate_walls(int edge_in, std::uint32_t seed) {
  const int edge = clamp_edge(edge_in);
  Scenario s = empty_world("walls", edge, seed);
  mpso::Xorshift32 rng(seed);
  s.start = Cell{1, pick(rng, 1, edge - 2), pick(rng, 1, edge - 2)};
  s.goal = Cell{edge - 2, pick(rng, 1, edge - 2), pick(rng, 1, edge - 2)};
  const int walls = edge >= 64 ? 4 : 3;
  const int window = edge / 8 > 2 ? edge / 8 : 2;  // side of the square hole, in cells
  const int thickness = edge >= 64 ? 2 : 1;
  for (int w = 0; w < walls; ++w) {
    const int x0 = 2 + ((edge - 4) * (w + 1)) / (walls + 1) - thickness / 2;
    const int x1 = x0 + thickness - 1;
    const int wy = pick(rng, 1, edge - 1 - window);
    const int wz = pick(rng, 1, edge - 1 - window);
    const int top = edge - 1, y_end = wy + window - 1, z_end = wz + window - 1;
    // The wall minus its window, as up to four disjoint boxes.
    s.boxes.push_back({{x0, 0, 0}, {x1, top, wz - 1}});                // below the window
    if (z_end < top) s.boxes.push_back({{x0, 0, z_end + 1}, {x1, top, top}});  // above
    s.boxes.push_back({{x0, 0, wz}, {x1, wy - 1, z_end}});             // left of it
    if (y_end < top) s.boxes.push_back({{x0, y_end + 1, wz}, {x1, top, z_end}});  // right of it
  }
  return s;
}

Scenario generate_sealed(int edge_in, std::uint32_t seed) {
  const int edge = clamp_edge(edge_in);
  Scenario s = empty_world("sealed", edge, seed);
  mpso::Xorshift32 rng(seed);
  const int r = 2;  // shell at Chebyshev distance r around the goal, one cell thick
  s.start = Cell{1, pick(rng, 1, edge - 2), 1};
  s.goal = Cell{pick(rng, (2 * edge) / 3, edge - 2 - r), pick(rng, r + 1, edge - 2 - r), pick(rng, r + 1, edge - 2 - r)};
  const Cell keep[1] = {s.start};
  add_city(s, rng, 3, edge / 2, city_count(edge, (edge / 2 - 3) * (edge - 2)), keep, 1);
  const Cell g = s.goal;
  const int x0 = g.x - r, x1 = g.x + r, y0 = g.y - r, y1 = g.y + r, z0 = g.z - r, z1 = g.z + r;
  // Six faces: floor and roof whole, then the four sides between them.
  s.boxes.push_back({{x0, y0, z0}, {x1, y1, z0}});
  s.boxes.push_back({{x0, y0, z1}, {x1, y1, z1}});
  s.boxes.push_back({{x0, y0, z0 + 1}, {x1, y0, z1 - 1}});
  s.boxes.push_back({{x0, y1, z0 + 1}, {x1, y1, z1 - 1}});
  s.boxes.push_back({{x0, y0 + 1, z0 + 1}, {x0, y1 - 1, z1 - 1}});
  s.boxes.push_back({{x1, y0 + 1, z0 + 1}, {x1, y1 - 1, z1 - 1}});
  return s;
}

}  // namespace mpso_worldgen
