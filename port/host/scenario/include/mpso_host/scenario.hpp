// The host's one model of a world: a grid of cells, obstacles as boxes and
// single cells, start, goal and a Frame (metres, geodesy). The front end
// (mpso-plan), the converter (mpso-convert), the world generator and the bench
// all read and fill worlds through this header; octomap.hpp and worldgen.hpp
// make Scenarios from octrees and from seeds.
//
// The readers never throw: every problem comes back as one line of text that
// names what is wrong, and an empty string means success; the output is left
// untouched on failure. The structure is host-only (it uses the heap);
// fill_grid() moves it into any grid (the core's, the bench's).
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "mpso/cell.hpp"
#include "mpso/paper_environments.hpp"
#include "mpso/status.hpp"
#include "mpso_host/frame.hpp"

namespace mpso_host {

// Start/goal of a scenario that has none (a map read on its own).
constexpr mpso::Cell kNoCell{-1, -1, -1};

struct Scenario {
  std::string name;
  int extent[3] = {0, 0, 0};
  // A map alone (Moving AI without a row, OctoMap without --start/--goal)
  // carries no start/goal: both are kNoCell then.
  mpso::Cell start = kNoCell;
  mpso::Cell goal = kNoCell;
  std::vector<mpso::CellBox> boxes;  // inclusive cell ranges, inside the extent
  std::vector<mpso::Cell> cells;     // single occupied cells, inside the extent
  Frame frame;                       // metres and geodesy; cell_size 0 when the source has none
};

// Largest extent accepted per axis by the readers (the core's exact segment
// arithmetic allows 8192); larger worlds are refused before any allocation.
constexpr int kMaxScenarioExtent = 8192;

// Strict JSON reader: unknown or duplicate keys, wrong types, non-integer
// coordinates, extents below 1, boxes/cells/start/goal outside the grid,
// inverted boxes and a bad "frame" are all errors. The optional frame is
//   "frame": {"cell_size": 2.0, "geodetic_origin": [lat, lon, alt]}
// (geodetic_origin optional; cell_size > 0 and finite, latitude in [-90, 90],
// longitude in [-180, 180], altitude finite); map_offset_m stays zero.
// The reader streams (SAX events straight into the Scenario's vectors, no
// document tree): its memory is the scenario itself plus a few bytes per open
// object key; running out of memory is an error line like any other.
// When a text has several problems, the one reported is: malformed JSON
// anywhere, then a duplicate key anywhere, then the first of (top-level keys,
// name, grid, start, goal, obstacles in order, cells in order, frame).
std::string parse_scenario_json(const std::string& text, Scenario& out);

// The JSON format, one obstacle per line; parse_scenario_json reads it back,
// the frame included (doubles in the shortest text that reads back exactly).
// map_offset_m is not part of the format and is not written.
std::string scenario_to_json(const Scenario& s);

// One row of a Moving AI .3dscen: start, goal, the listed optimal
// 26-connected grid length and its ratio to the straight-line heuristic.
struct MovingAiRow {
  mpso::Cell start;
  mpso::Cell goal;
  double optimal;
  double heuristic_ratio;
};

// Reads a Moving AI .3dmap ("voxel X Y Z", then one "x y z" per blocked
// voxel) into blocked cells; start/goal are kNoCell; the name is the file's.
// Both Moving AI readers are as strict as the JSON one: only whitespace is
// free (runs of spaces/tabs between fields, CRLF line ends, blank lines);
// the header words, the version, the field count of every line and every
// number (whole field, no overflow, inside the map) are checked, and errors
// name the file's line ("path:LINE: ...").
std::string load_movingai_map(const std::string& map_path, Scenario& out);
// The same from the file's text (`map_path` names it in messages and the scenario).
std::string parse_movingai_map(const std::string& text, const std::string& map_path, Scenario& out);

// Every row of a .3dscen ("version 1", the map name, then "sx sy sz gx gy gz
// optimal ratio" lines), each start/goal checked against `extent`, optimal
// and ratio finite and >= 0. The map name on the second line must name the
// map file: its last path component equals map_path's (case-sensitive).
std::string load_movingai_rows(const std::string& scen_path, const std::string& map_path, const int extent[3],
                               std::vector<MovingAiRow>& rows);
std::string parse_movingai_rows(const std::string& text, const std::string& scen_path, const std::string& map_path,
                                const int extent[3], std::vector<MovingAiRow>& rows);

// A Moving AI map plus row `index` of its .3dscen (0 = the first row after the
// two header lines). `optimal_length`, when not null, receives the row's
// optimal 26-connected grid length.
std::string load_movingai(const std::string& map_path, const std::string& scen_path, int index, Scenario& out,
                          double* optimal_length);

// The format of a map file, by its name: ".3dmap" Moving AI, ".bt" or ".ot"
// OctoMap, anything else the JSON scenario. One rule for every reader and tool.
enum class MapKind { kJson, kMovingAi, kOctomap };
MapKind map_kind(const std::string& path);
bool has_suffix(const std::string& path, const std::string& suffix);

// What an input file is, for every reader of the host (scenarios, maps,
// missions), in one place: a regular file (a directory, FIFO, device or
// socket is refused at once, before anything is read, and a FIFO cannot
// block the open), of at most a size per format. The caps follow from the
// largest compiled capacity (capacities.hpp, 896 x 390 x 255 = 89.1 million
// cells) with room to spare, and scenario_files.cpp checks them against it:
//   scenario JSON   2048 MiB (every cell listed as scenario_to_json writes it: 1445 MiB)
//   Moving AI map   1536 MiB (every cell on its own "x y z" CRLF line: 1105 MiB)
//   Moving AI scen    64 MiB (rows are not bounded by a grid; about 900,000 rows)
//   OctoMap .bt      256 MiB (a tree with a leaf per cell: 25 MiB)
//   OctoMap .ot     1024 MiB (the same tree with every node's value: 487 MiB)
//   other (missions)  16 MiB (a mission file holds one plan's waypoints)
// Standard input ("-", map_input.hpp) has its own cap of 256 MiB.
enum class InputKind { kScenarioJson, kMovingAiMap, kMovingAiScen, kOctomapBinary, kOctomapFull, kOther };
// By the file's name, as map_kind() does; ".3dscen" is a Moving AI scen file,
// and "other" is what is none of them (map_kind's JSON, for the JSON reader
// passes its kind itself).
InputKind input_kind(const std::string& path);
unsigned long long max_input_bytes(InputKind kind);
// "scenario JSON", "Moving AI map", ...: for messages.
const char* input_kind_name(InputKind kind);

// An input file opened for reading after those checks. Reading stops with an
// error, not silently, if the file grows past its cap while it is read.
class InputFile {
 public:
  InputFile() = default;
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  InputFile(InputFile&&) = delete;
  InputFile& operator=(InputFile&&) = delete;
  // "" or the one line that refuses `path` ("cannot open", "is a FIFO, not a
  // regular file", "scenario JSON larger than 2048 MiB; refused", ...).
  std::string open(const std::string& path, InputKind kind);
  // Up to `n` bytes into `buf`; 0 at the end of the file or after an error,
  // which error() then names.
  std::size_t read(char* buf, std::size_t n);
  const std::string& error() const { return error_; }
  unsigned long long size() const { return size_; }  // at open

 private:
  int fd_ = -1;
  unsigned long long size_ = 0, cap_ = 0, done_ = 0;
  InputKind kind_ = InputKind::kOther;
  std::string path_, error_;
};

// The whole of an input file, checked as above; the kind by its name, or given.
std::string read_text_file(const std::string& path, std::string& out);
std::string read_text_file(const std::string& path, InputKind kind, std::string& out);

// The JSON scenario reader on a file, streaming: the text is never held
// whole, only the scenario's vectors grow. Errors start with the path.
std::string load_scenario_json(const std::string& path, Scenario& out);

// Reads a file by its name: a Moving AI map for ".3dmap", an OctoMap octree
// for ".bt"/".ot" (default options of octomap.hpp: unknown space occupied,
// the bounding box of the known voxels), both without start/goal (kNoCell);
// the JSON format otherwise.
std::string load_scenario_file(const std::string& path, Scenario& out);

// A compiled-in environment (mpso/paper_environments.hpp) as a Scenario.
Scenario scenario_from_environment(const mpso::EnvironmentSpec& env);

// `b` clipped to the extent [0, extent); false when nothing of it is left
// (outside, or inverted).
inline bool clip_box(const mpso::CellBox& b, const int extent[3], mpso::CellBox& out) {
  const int lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
  int c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    c0[a] = lo[a] < 0 ? 0 : lo[a];
    c1[a] = hi[a] >= extent[a] ? extent[a] - 1 : hi[a];
    if (c0[a] > c1[a]) return false;
  }
  out = mpso::CellBox{{c0[0], c0[1], c0[2]}, {c1[0], c1[1], c1[2]}};
  return true;
}

// Every box, clipped, one grid.fill_box() each: the cost is the boxes' total
// clipped volume (less on a grid that fills whole words).
template <class Grid>
void fill_boxes_one_by_one(const std::vector<mpso::CellBox>& boxes, const int extent[3], Grid& grid) {
  mpso::CellBox c{};
  for (const mpso::CellBox& b : boxes) {
    if (clip_box(b, extent, c)) grid.fill_box(c);
  }
}

// The same cells in one sweep over z, whatever the boxes overlap: the boxes
// are bucketed by the plane they start on and the plane after their last;
// on each plane a 2D difference array of the live boxes' corners, summed
// row by row, gives every cell's cover count, and each row's covered runs
// are one grid.fill_box() each. Cost: O(boxes + Z) for the buckets, X*Y
// additions per plane that has a live box (at most X*Y*Z in all), at most
// one fill_box() per run; memory (X+1)*(Y+1) + X counters and two entries per box.
template <class Grid>
void fill_boxes_by_sweep(const std::vector<mpso::CellBox>& boxes, const int extent[3], Grid& grid) {
  const std::size_t nx = static_cast<std::size_t>(extent[0]), ny = static_cast<std::size_t>(extent[1]);
  const int nz = extent[2];
  // events[first[z] .. first[z + 1]) are plane z's: box index * 2, + 1 for "ended on z - 1".
  std::vector<std::size_t> first(static_cast<std::size_t>(nz) + 2U, 0U);
  mpso::CellBox c{};
  for (const mpso::CellBox& b : boxes) {
    if (!clip_box(b, extent, c)) continue;
    ++first[static_cast<std::size_t>(c.min.z) + 1U];
    if (c.max.z + 1 < nz) ++first[static_cast<std::size_t>(c.max.z) + 2U];
  }
  for (std::size_t z = 1; z < first.size(); ++z) first[z] += first[z - 1];
  std::vector<std::size_t> events(first.back());
  {
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (!clip_box(boxes[i], extent, c)) continue;
      events[next[static_cast<std::size_t>(c.min.z)]++] = i * 2U;
      if (c.max.z + 1 < nz) events[next[static_cast<std::size_t>(c.max.z) + 1U]++] = i * 2U + 1U;
    }
  }
  // A cell's cover count is at most the number of boxes, and so is every
  // partial sum below (each box adds +1 and -1 along any row or column).
  using Count = long long;
  const std::size_t w = nx + 1U;
  std::vector<Count> diff(w * (ny + 1U), 0);
  std::vector<Count> column(nx, 0);  // sums of the rows above, per x
  std::size_t live = 0;
  for (int z = 0; z < nz; ++z) {
    for (std::size_t e = first[static_cast<std::size_t>(z)]; e < first[static_cast<std::size_t>(z) + 1U]; ++e) {
      (void)clip_box(boxes[events[e] / 2U], extent, c);
      const bool ends = (events[e] & 1U) != 0U;
      const Count d = ends ? -1 : 1;
      live = ends ? live - 1U : live + 1U;
      const std::size_t x0 = static_cast<std::size_t>(c.min.x), x1 = static_cast<std::size_t>(c.max.x) + 1U;
      const std::size_t y0 = static_cast<std::size_t>(c.min.y), y1 = static_cast<std::size_t>(c.max.y) + 1U;
      diff[y0 * w + x0] += d;
      diff[y0 * w + x1] -= d;
      diff[y1 * w + x0] -= d;
      diff[y1 * w + x1] += d;
    }
    if (live == 0U) continue;  // every difference is back to zero: nothing on this plane
    std::fill(column.begin(), column.end(), 0);
    for (std::size_t y = 0; y < ny; ++y) {
      Count row = 0;
      std::size_t run = nx;  // start of the covered run being walked, nx when none
      for (std::size_t x = 0; x < nx; ++x) {
        row += diff[y * w + x];
        column[x] += row;
        if (column[x] > 0) {
          if (run == nx) run = x;
        } else if (run != nx) {
          grid.fill_box(mpso::CellBox{{static_cast<int>(run), static_cast<int>(y), z},
                                      {static_cast<int>(x) - 1, static_cast<int>(y), z}});
          run = nx;
        }
      }
      if (run != nx) {
        grid.fill_box(mpso::CellBox{{static_cast<int>(run), static_cast<int>(y), z},
                                    {static_cast<int>(nx) - 1, static_cast<int>(y), z}});
      }
    }
  }
}

// Sets the grid's extent and marks every box and cell. Any grid with
// `mpso::Status reset(x, y, z)`, `fill_box(CellBox)` and `set(Cell)` will do.
// kInvalidExtent when the scenario does not fit the grid's capacity (nothing
// is truncated).
//
// The cost is bounded by the grid, not by what the boxes claim: while the
// boxes' clipped volumes add up to at most the grid's X*Y*Z cells they are
// filled one by one (at most X*Y*Z cell writes), else by one sweep
// (fill_boxes_by_sweep: at most X*Y*Z additions and X*Y*Z cell writes).
// Either way at most about 2*X*Y*Z steps, plus O(boxes + Z) and one set()
// per entry of `cells`.
template <class Grid>
mpso::Status fill_grid(const Scenario& s, Grid& grid) {
  const mpso::Status st = grid.reset(s.extent[0], s.extent[1], s.extent[2]);
  if (st != mpso::Status::kOk) return st;
  const unsigned long long cells = static_cast<unsigned long long>(s.extent[0]) *
                                   static_cast<unsigned long long>(s.extent[1]) *
                                   static_cast<unsigned long long>(s.extent[2]);
  unsigned long long volume = 0;
  mpso::CellBox c{};
  for (const mpso::CellBox& b : s.boxes) {
    if (!clip_box(b, s.extent, c)) continue;
    volume += static_cast<unsigned long long>(c.max.x - c.min.x + 1) *
              static_cast<unsigned long long>(c.max.y - c.min.y + 1) *
              static_cast<unsigned long long>(c.max.z - c.min.z + 1);
    if (volume > cells) break;
  }
  if (volume > cells) {
    fill_boxes_by_sweep(s.boxes, s.extent, grid);
  } else {
    fill_boxes_one_by_one(s.boxes, s.extent, grid);
  }
  for (const mpso::Cell& cell : s.cells) grid.set(cell);
  return mpso::Status::kOk;
}

// Does the scenario fit a grid of capacity (nx, ny, nz)?
inline bool fits(const Scenario& s, int nx, int ny, int nz) {
  return s.extent[0] <= nx && s.extent[1] <= ny && s.extent[2] <= nz;
}

}  // namespace mpso_host
