// libFuzzer target for the Moving AI map reader (mpso_host::parse_movingai_map):
// any bytes in, never a crash, never an exception out, one line of error for
// whatever is refused (and the output untouched), and whatever is accepted is
// a map the core can take: extents 1..kMaxScenarioExtent, every voxel inside,
// no start/goal, the file's name. The voxels written back one per line
// ("voxel X Y Z" and "x y z", the format's plainest form) read back the same.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "mpso_host/scenario.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_movingai_map";

namespace {

using mpso_fuzz::require;

bool inside(const mpso::Cell& c, const int e[3]) {
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < e[0] && c.y < e[1] && c.z < e[2];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mpso_host::Scenario s;
  s.name = "untouched";
  const std::string err = mpso_host::parse_movingai_map(text, "maps/fuzz.3dmap", s);
  if (!err.empty()) {
    require(s.name == "untouched" && s.cells.empty() && s.extent[0] == 0, "a refused map changed the output");
    require(err.find('\n') == std::string::npos && err.find('\r') == std::string::npos,
            "an error message is more than one line");
    require(err.rfind("maps/fuzz.3dmap", 0) == 0, "an error message does not start with the file's name");
    return 0;
  }
  require(s.name == "fuzz.3dmap", "the map is not named after its file");
  for (int i = 0; i < 3; ++i) {
    require(s.extent[i] >= 1 && s.extent[i] <= mpso_host::kMaxScenarioExtent, "accepted extent out of range");
  }
  require(s.start == mpso_host::kNoCell && s.goal == mpso_host::kNoCell && s.boxes.empty(), "a map has a start");
  for (const mpso::Cell& c : s.cells) require(inside(c, s.extent), "accepted voxel outside the map");

  std::string again = "voxel " + std::to_string(s.extent[0]) + " " + std::to_string(s.extent[1]) + " " +
                      std::to_string(s.extent[2]) + "\n";
  for (const mpso::Cell& c : s.cells) {
    again += std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z) + "\n";
  }
  mpso_host::Scenario back;
  require(mpso_host::parse_movingai_map(again, "maps/fuzz.3dmap", back).empty(), "the plain form does not read back");
  require(back.cells == s.cells, "the plain form reads back to other voxels");
  for (int i = 0; i < 3; ++i) require(back.extent[i] == s.extent[i], "the plain form reads back to another extent");
  return 0;
}
