// Moving AI 3D voxel benchmark files (.3dmap, .3dscen), read for the bench.
// Format: /work/shared/data/movingai/README.md. The map is read once into a
// World holding its blocked voxels; each scenario row gives start, goal and
// the listed optimal 26-connected length.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mpso_bench/world.hpp"

namespace mpso_bench {

struct MovingAiRow {
  mpso::Cell start;
  mpso::Cell goal;
  double optimal;
  double heuristic_ratio;
};

// Reads `voxel X Y Z` then one `x y z` per blocked voxel. False on a bad file.
inline bool load_movingai_map(const std::string& path, World& w) {
  std::ifstream in(path);
  std::string tag;
  if (!(in >> tag >> w.extent[0] >> w.extent[1] >> w.extent[2]) || tag != "voxel") return false;
  w.boxes.clear();
  w.cells.clear();
  int x = 0, y = 0, z = 0;
  while (in >> x >> y >> z) w.cells.push_back(mpso::Cell{x, y, z});
  w.family = "movingai";
  w.name = path.substr(path.find_last_of('/') + 1);
  return true;
}

// All rows after the two header lines, in file order (row 0 first).
inline bool load_movingai_scen(const std::string& path, std::vector<MovingAiRow>& rows) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || !std::getline(in, line)) return false;
  rows.clear();
  while (std::getline(in, line)) {
    std::istringstream s(line);
    MovingAiRow r{};
    if (s >> r.start.x >> r.start.y >> r.start.z >> r.goal.x >> r.goal.y >> r.goal.z >> r.optimal >> r.heuristic_ratio)
      rows.push_back(r);
  }
  return !rows.empty();
}

}  // namespace mpso_bench
