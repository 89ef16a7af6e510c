// What the views draw: the window of the world they show and its cells, as
// occupancy for the 3D view and as column heights for the flat views.
//
// On a map much larger than the path the views draw a window: the path's
// bounding box grown by a margin. Only cells inside it are rasterised, so
// nothing outside is drawn and the painter's-order argument (view_3d.cpp)
// holds on the subset as it is; an obstacle cut by the window shows its cut
// face, as a cutaway should.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mpso_host/result.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host::svg {

// Inclusive cell ranges per axis: the part of the world the 3D and top views draw.
struct Window {
  int lo[3] = {0, 0, 0};
  int hi[3] = {0, 0, 0};
  int n(int a) const { return hi[a] - lo[a] + 1; }
  bool contains(int x, int y, int z) const {
    return x >= lo[0] && y >= lo[1] && z >= lo[2] && x <= hi[0] && y <= hi[1] && z <= hi[2];
  }
  std::size_t cells() const {
    return static_cast<std::size_t>(n(0)) * static_cast<std::size_t>(n(1)) * static_cast<std::size_t>(n(2));
  }
};

Window whole_map(const Scenario& s);
Window path_window(const Scenario& s, const PlanResult& r, bool& zoomed);
// "x 0–24, y 0–24, z 0–24", for a caption.
std::string range_text(const Window& w);

// Occupancy of the window, independent of any compiled grid capacity;
// coordinates are the map's.
struct Voxels {
  Window win;
  std::vector<std::uint8_t> occ;
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z - win.lo[2]) * static_cast<std::size_t>(win.n(1)) +
            static_cast<std::size_t>(y - win.lo[1])) *
               static_cast<std::size_t>(win.n(0)) +
           static_cast<std::size_t>(x - win.lo[0]);
  }
  bool at(int x, int y, int z) const { return win.contains(x, y, z) && occ[index(x, y, z)] != 0U; }
};

Voxels rasterize(const Scenario& s, const Window& w);

// Column heights inside a window (top occupied z + 1 - window bottom, 0 when
// free), downsampled by `block` cells per side taking the maximum, so a huge
// map stays a readable file. Columns are counted from the window's corner.
struct HeightMap {
  int nx = 0, ny = 0, block = 1;
  std::vector<int> h;
  int at(int x, int y) const { return h[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x)]; }
};

HeightMap height_map(const Scenario& s, const Window& w, int block);

}  // namespace mpso_host::svg
