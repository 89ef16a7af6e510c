// Random test worlds for the planner, deterministic from (edge, seed): the same
// arguments give the same scenario on every machine (mpso::Xorshift32 only).
//
//  urban  : the paper's Fig. 1 city: square buildings of random footprint and
//           height standing on the ground, overlaps allowed; start near the
//           ground on one side, goal across the city; the top layer is always
//           free and start/goal have a free column above them, so a path exists.
//  walls  : parallel walls across the route, each a full y-z plane with one
//           small square window at a random place; a path exists through the windows.
//  sealed : a small city whose goal sits inside a closed shell: no path exists
//           (the planner's reachability proof must say "unreachable").
#pragma once

#include <cstdint>

#include "mpso_host/scenario.hpp"

namespace mpso_worldgen {

// Smallest edge the generators accept (smaller worlds leave no room for the layout).
constexpr int kMinEdge = 12;
constexpr int kMaxEdge = 1024;

// edge is clamped into [kMinEdge, kMaxEdge]; the world is edge^3 cells.
mpso_host::Scenario generate_urban(int edge, std::uint32_t seed);
mpso_host::Scenario generate_walls(int edge, std::uint32_t seed);
mpso_host::Scenario generate_sealed(int edge, std::uint32_t seed);

}  // namespace mpso_worldgen
