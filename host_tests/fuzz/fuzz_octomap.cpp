// libFuzzer target for the OctoMap reader (mpso_host::parse_octomap): any
// bytes in, never a crash, never an exception out, never a word from OctoMap
// on std::cerr, one line of error for whatever is refused (and the output
// untouched), and whatever is accepted is a world the core can take: extents
// 1..kMaxScenarioExtent and at most kMaxOctomapCells cells, every box and
// cell inside and not inverted, start/goal inside (or absent), a frame of
// positive finite cell size and finite offset. A small accepted world
// written back as a .bt (scenario_to_octomap) reads back to the same cells.
//
// Input: one byte of options (bit 0 unknown space free, bit 1 a box of
// [-2, 2] m per axis, bit 2 start (0.1, 0.1, 0.1) m and goal (0.6, 0.6, 0.6) m),
// then the file's bytes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "mpso/mpso.hpp"
#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_octomap";

namespace {

using mpso_fuzz::require;

bool inside(const mpso::Cell& c, const int e[3]) {
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < e[0] && c.y < e[1] && c.z < e[2];
}

using Grid = mpso::OccupancyGrid<32, 32, 32>;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned flags = data[0];
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  mpso_host::OctomapOptions opt;
  opt.unknown_free = (flags & 1U) != 0U;
  if ((flags & 2U) != 0U) {
    opt.has_bbox = true;
    for (int a = 0; a < 3; ++a) {
      opt.bbox_min_m[a] = -2.0;
      opt.bbox_max_m[a] = 2.0;
    }
  }
  if ((flags & 4U) != 0U) {
    opt.has_start = opt.has_goal = true;
    for (int a = 0; a < 3; ++a) {
      opt.start_m[a] = 0.1;
      opt.goal_m[a] = 0.6;
    }
  }

  mpso_host::Scenario s;
  s.name = "untouched";
  std::ostringstream heard;
  std::streambuf* old = std::cerr.rdbuf(heard.rdbuf());
  const std::string err = mpso_host::parse_octomap(bytes, "fuzz.bt", opt, s);
  std::cerr.rdbuf(old);
  require(heard.str().empty(), "OctoMap wrote to std::cerr");
  if (!err.empty()) {
    require(s.name == "untouched" && s.boxes.empty() && s.cells.empty(), "a refused map changed the output");
    require(err.find('\n') == std::string::npos, "an error message is more than one line");
    return 0;
  }
  long long cells = 1;
  for (int i = 0; i < 3; ++i) {
    require(s.extent[i] >= 1 && s.extent[i] <= mpso_host::kMaxScenarioExtent, "accepted extent out of range");
    cells *= s.extent[i];
  }
  require(cells <= mpso_host::kMaxOctomapCells, "accepted more cells than the reader's limit");
  for (const mpso::CellBox& b : s.boxes) {
    require(inside(b.min, s.extent) && inside(b.max, s.extent), "box outside the grid");
    require(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z, "inverted box");
  }
  for (const mpso::Cell& c : s.cells) require(inside(c, s.extent), "cell outside the grid");
  require(opt.has_start == (s.start != mpso_host::kNoCell), "start given exactly when asked for");
  require(!opt.has_start || (inside(s.start, s.extent) && inside(s.goal, s.extent)), "start/goal outside the grid");
  require(std::isfinite(s.frame.cell_size) && s.frame.cell_size > 0.0 && !s.frame.has_geodetic, "bad frame");
  for (const double o : s.frame.map_offset_m) require(std::isfinite(o), "map offset not finite");

  // Small worlds (up to 32^3): written as a .bt and read back, the same cells.
  if (s.extent[0] <= Grid::kCapacityX && s.extent[1] <= Grid::kCapacityY && s.extent[2] <= Grid::kCapacityZ) {
    std::string bt;
    require(mpso_host::scenario_to_octomap(s, s.frame.cell_size, bt).empty(), "an accepted world cannot be written");
    mpso_host::Scenario back;
    require(mpso_host::parse_octomap(bt, "back.bt", {}, back).empty(), "the writer's octree does not read back");
    static Grid a, b;
    require(mpso_host::fill_grid(s, a) == mpso::Status::kOk && mpso_host::fill_grid(back, b) == mpso::Status::kOk,
            "fill_grid refused a world that fits");
    require(a.extent() == b.extent(), "the written octree has another extent");
    for (int z = 0; z < s.extent[2]; ++z)
      for (int y = 0; y < s.extent[1]; ++y)
        for (int x = 0; x < s.extent[0]; ++x) require(a.blocked(x, y, z) == b.blocked(x, y, z), "a cell changed");
  }
  return 0;
}
