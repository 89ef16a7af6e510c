// libFuzzer target for the host front end's scenario reader
// (mpso_host::parse_scenario_json): any bytes in, never a crash, never an
// exception out, and whatever is accepted is a world the core can take:
// extents 1..kMaxScenarioExtent, start/goal and every box and cell inside the
// grid, boxes not inverted, a frame with a positive finite cell size and an
// origin on Earth; the writer's output reads back to the same scenario (the
// frame to the bit), and fill_grid() loads it into a core grid when it fits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "mpso/mpso.hpp"
#include "mpso_host/scenario.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_scenario";

namespace {

using mpso_fuzz::require;

bool inside(const mpso::Cell& c, const int e[3]) {
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < e[0] && c.y < e[1] && c.z < e[2];
}

bool same(const mpso_host::Scenario& a, const mpso_host::Scenario& b) {
  if (a.name != b.name || a.start != b.start || a.goal != b.goal) return false;
  for (int i = 0; i < 3; ++i)
    if (a.extent[i] != b.extent[i]) return false;
  if (a.boxes.size() != b.boxes.size() || a.cells.size() != b.cells.size()) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i)
    if (a.boxes[i].min != b.boxes[i].min || a.boxes[i].max != b.boxes[i].max) return false;
  for (std::size_t i = 0; i < a.cells.size(); ++i)
    if (a.cells[i] != b.cells[i]) return false;
  const mpso_host::Frame& f = a.frame;
  const mpso_host::Frame& g = b.frame;
  return f.cell_size == g.cell_size && f.has_geodetic == g.has_geodetic && f.origin_lat_deg == g.origin_lat_deg &&
         f.origin_lon_deg == g.origin_lon_deg && f.origin_alt_m == g.origin_alt_m;
}

using Grid = mpso::OccupancyGrid<25, 25, 25>;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mpso_host::Scenario s;
  s.name = "untouched";
  const std::string err = mpso_host::parse_scenario_json(text, s);
  if (!err.empty()) {
    require(s.name == "untouched" && s.boxes.empty() && s.cells.empty(), "a refused scenario changed the output");
    require(err.find('\n') == std::string::npos, "an error message is more than one line");
    return 0;
  }
  for (int i = 0; i < 3; ++i) {
    require(s.extent[i] >= 1 && s.extent[i] <= mpso_host::kMaxScenarioExtent, "accepted extent out of range");
  }
  require(inside(s.start, s.extent), "accepted start outside the grid");
  require(inside(s.goal, s.extent), "accepted goal outside the grid");
  for (const mpso::CellBox& b : s.boxes) {
    require(inside(b.min, s.extent) && inside(b.max, s.extent), "accepted box outside the grid");
    require(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z, "accepted inverted box");
  }
  for (const mpso::Cell& c : s.cells) require(inside(c, s.extent), "accepted cell outside the grid");
  const mpso_host::Frame& f = s.frame;
  require(f.cell_size == 0.0 || (std::isfinite(f.cell_size) && f.cell_size > 0.0), "accepted a bad cell size");
  require(!f.has_geodetic || f.has_metres(), "accepted a geodetic origin without a cell size");
  require(!f.has_geodetic || (f.origin_lat_deg >= -90.0 && f.origin_lat_deg <= 90.0 && f.origin_lon_deg >= -180.0 &&
                              f.origin_lon_deg <= 180.0 && std::isfinite(f.origin_alt_m)),
          "accepted a geodetic origin off the Earth");
  require(f.map_offset_m[0] == 0.0 && f.map_offset_m[1] == 0.0 && f.map_offset_m[2] == 0.0,
          "a JSON scenario got a map offset");

  // Writer and reader agree.
  mpso_host::Scenario back;
  const std::string again = mpso_host::parse_scenario_json(mpso_host::scenario_to_json(s), back);
  require(again.empty(), "the writer's output does not read back");
  require(same(s, back), "the writer's output reads back to a different scenario");

  // Into a core grid: exactly when it fits, and then start/goal are in it.
  static Grid grid;
  const mpso::Status st = mpso_host::fill_grid(s, grid);
  const bool fits = mpso_host::fits(s, Grid::kCapacityX, Grid::kCapacityY, Grid::kCapacityZ);
  require((st == mpso::Status::kOk) == fits, "fill_grid() refuses exactly the scenarios that do not fit");
  if (st == mpso::Status::kOk) {
    require(grid.contains(s.start) && grid.contains(s.goal), "start/goal not inside the filled grid");
    for (const mpso::CellBox& b : s.boxes) require(grid.blocked(b.min) && grid.blocked(b.max), "box not filled");
  } else {
    require(st == mpso::Status::kInvalidExtent, "fill_grid() refuses with kInvalidExtent");
  }
  return 0;
}
