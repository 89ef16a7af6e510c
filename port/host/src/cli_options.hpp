// Command line of mpso-plan. Parsing is strict for the same reason the
// scenario reader is: a mistyped option must not silently plan something else.
#pragma once

#include <cstdint>
#include <string>

namespace mpso_host {

struct CliOptions {
  std::string scenario;
  std::uint32_t seed = 1;
  std::string preset = "tuned";
  bool json = false;
  bool help = false;
  std::string svg;
  long particles = -1;       // -1: keep the preset's value
  long waypoints = -1;
  long max_iterations = -1;
  long clearance = 0;
  std::string scen;          // Moving AI .3dscen, with index
  long index = -1;
};

// "" on success, else one line naming the offending argument.
std::string parse_cli(int argc, char** argv, CliOptions& out);

const char* cli_usage();

}  // namespace mpso_host
