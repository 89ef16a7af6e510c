// The compiled grid capacities of the host tools, in one table: mpso-plan
// dispatches on it, names it in --help and in its messages, and mpso-bench
// plans on it. Smallest (by cell count) first: cubes, wide flat grids for
// maps (512 x 512 and 1024 x 1024 cells of ground at 64 cells of height) and
// the Moving AI A1 map. A target compiles in only the capacity it needs.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "mpso_host/scenario.hpp"

namespace mpso_host {

template <int X, int Y, int Z>
struct GridShape {
  static constexpr int x = X;
  static constexpr int y = Y;
  static constexpr int z = Z;
};

// Adding a capacity here adds it to every tool.
template <class F>
constexpr void for_each_capacity(F&& f) {
  f(GridShape<25, 25, 25>{});
  f(GridShape<64, 64, 64>{});
  f(GridShape<128, 128, 128>{});
  f(GridShape<256, 256, 256>{});
  f(GridShape<512, 512, 64>{});
  f(GridShape<1024, 1024, 64>{});
  f(GridShape<896, 390, 255>{});
}

// "25x25x25, 64x64x64, ...": the capacities for messages and --help.
inline std::string capacity_list() {
  std::string s;
  for_each_capacity([&s](auto shape) {
    if (!s.empty()) s += ", ";
    s += std::to_string(shape.x) + "x" + std::to_string(shape.y) + "x" + std::to_string(shape.z);
  });
  return s;
}

// The line both tools' --help print about it.
inline std::string capacity_help_line() {
  return "Grid capacities compiled in (x by y by z cells; a world runs on the smallest that holds it): " +
         capacity_list() + ".\n";
}

// Calls f(GridShape<...>{}) for the first (smallest) capacity that holds the
// scenario. False, with f not called, when none does.
template <class F>
bool with_smallest_capacity(const Scenario& s, F&& f) {
  bool done = false;
  for_each_capacity([&](auto shape) {
    if (done || !fits(s, shape.x, shape.y, shape.z)) return;
    done = true;
    f(shape);
  });
  return done;
}

}  // namespace mpso_host
