// mpso-bench's command line (CLI11, port/host/src/cli_support.hpp).
#pragma once

#include "bench_config.hpp"

namespace mpso_bench {

// Strict numbers, --help and --version exit 0, anything unknown is exit 2
// with one line. --quick sets smaller counts; an option given beside it
// still wins. Returns -1 to go on, else the exit status.
int parse_command_line(int argc, char** argv, Config& cfg);

}  // namespace mpso_bench
