// libFuzzer target for the Moving AI scenario reader
// (mpso_host::parse_movingai_rows): any bytes in, never a crash, never an
// exception out, one line of error for whatever is refused (the rows
// untouched), and every accepted row has start and goal inside the map and a
// finite optimal length and ratio >= 0. The rows written back (%.17g, which
// reads back exactly) read back the same.
//
// Input: one byte picks the map's extent (1..8 x 1..8 x 1..4 from its bits, so
// that small coordinates are in and out of range), then the file's bytes. The
// map is "maps/fuzz.3dmap": a file naming it (fuzz.3dmap, any/dir/fuzz.3dmap)
// is accepted, any other name refused.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "mpso_host/scenario.hpp"

const char* const mpso_fuzz::kTargetName = "fuzz_movingai_scen";

namespace {

using mpso_fuzz::require;

bool inside(const mpso::Cell& c, const int e[3]) {
  return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < e[0] && c.y < e[1] && c.z < e[2];
}

std::string cell_text(const mpso::Cell& c) {
  return std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z);
}

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned pick = data[0];
  const int extent[3] = {1 + static_cast<int>(pick & 7U), 1 + static_cast<int>((pick >> 3U) & 7U),
                         1 + static_cast<int>((pick >> 6U) & 3U)};
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<mpso_host::MovingAiRow> rows(1);
  const std::string err = mpso_host::parse_movingai_rows(text, "fuzz.3dscen", "maps/fuzz.3dmap", extent, rows);
  if (!err.empty()) {
    require(rows.size() == 1U, "refused rows changed the output");
    require(err.find('\n') == std::string::npos && err.find('\r') == std::string::npos,
            "an error message is more than one line");
    require(err.rfind("fuzz.3dscen", 0) == 0, "an error message does not start with the file's name");
    return 0;
  }
  std::string again = "version 1\nfuzz.3dmap\n";
  for (const mpso_host::MovingAiRow& r : rows) {
    require(inside(r.start, extent) && inside(r.goal, extent), "accepted start or goal outside the map");
    require(std::isfinite(r.optimal) && r.optimal >= 0.0, "accepted optimal length not finite and >= 0");
    require(std::isfinite(r.heuristic_ratio) && r.heuristic_ratio >= 0.0, "accepted ratio not finite and >= 0");
    again += cell_text(r.start) + " " + cell_text(r.goal) + " " + number_text(r.optimal) + " " +
             number_text(r.heuristic_ratio) + "\n";
  }
  std::vector<mpso_host::MovingAiRow> back;
  require(mpso_host::parse_movingai_rows(again, "fuzz.3dscen", "fuzz.3dmap", extent, back).empty(),
          "the rows written back do not read back");
  require(back.size() == rows.size(), "the rows written back are a different number");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    require(back[i].start == rows[i].start && back[i].goal == rows[i].goal && back[i].optimal == rows[i].optimal &&
                back[i].heuristic_ratio == rows[i].heuristic_ratio,
            "a row written back reads back different");
  }
  return 0;
}
