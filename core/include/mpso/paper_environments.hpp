// The paper's two test environments, compiled in for targets without files.
// 25x25x25 cells, start (2,2,2), target (23,23,23). The paper shows them only
// as pictures (Fig. 2); these boxes are this project's reconstruction, and
// bench/scenarios/paper-env{1,2}.json hold the same worlds (a test checks).
#pragma once

#include <cstddef>

#include "mpso/cell.hpp"
#include "mpso/status.hpp"

namespace mpso {

struct EnvironmentSpec {
  const char* name;
  Cell extent;
  Cell start;
  Cell goal;
  const CellBox* boxes;
  std::size_t box_count;
};

namespace detail {
// Fig. 2(a): one column of obstacles standing across the diagonal S-D.
constexpr CellBox kPaperEnv1Boxes[] = {
    {{10, 10, 0}, {14, 14, 24}},
};
// Fig. 2(b): a field of cuboids of different footprints and heights, some
// floating, that block the diagonal and its obvious detours.
constexpr CellBox kPaperEnv2Boxes[] = {
    {{10, 10, 0}, {14, 14, 20}},  // central tower on the diagonal
    {{4, 12, 0}, {8, 16, 14}},
    {{12, 4, 0}, {16, 8, 16}},
    {{18, 10, 0}, {21, 14, 18}},
    {{10, 18, 0}, {14, 21, 22}},
    {{6, 6, 8}, {9, 9, 12}},      // floating block over the start
    {{15, 15, 10}, {18, 18, 15}}, // floating block past the tower
    {{17, 17, 18}, {21, 21, 21}}, // floating slab below the target
};
}  // namespace detail

constexpr EnvironmentSpec kPaperEnv1{"paper-env1", {25, 25, 25}, {2, 2, 2}, {23, 23, 23},
                                     detail::kPaperEnv1Boxes, sizeof(detail::kPaperEnv1Boxes) / sizeof(CellBox)};
constexpr EnvironmentSpec kPaperEnv2{"paper-env2", {25, 25, 25}, {2, 2, 2}, {23, 23, 23},
                                     detail::kPaperEnv2Boxes, sizeof(detail::kPaperEnv2Boxes) / sizeof(CellBox)};

// Loads an environment into a grid (extent set, cells cleared, boxes filled).
template <class Grid>
Status load_environment(const EnvironmentSpec& env, Grid& grid) {
  const Status s = grid.reset(env.extent.x, env.extent.y, env.extent.z);
  if (s != Status::kOk) return s;
  for (std::size_t i = 0; i < env.box_count; ++i) grid.fill_box(env.boxes[i]);
  return Status::kOk;
}

}  // namespace mpso
