// Loading the world a command line names (cli_options.hpp's MapOptions), for
// mpso-plan and mpso-convert alike: the format by the file's name, the
// options checked against it, one line of error text (empty = success).
// The path "-" reads a JSON scenario from standard input; every other path
// must name a regular file within its format's cap (scenario.hpp, InputFile).
#pragma once

#include <cstddef>
#include <string>

#include "cli_options.hpp"
#include "mpso_host/scenario.hpp"

namespace mpso_host {

// "-" names standard input: a JSON scenario, read up to this many bytes (more is refused).
constexpr std::size_t kMaxStdinBytes = std::size_t{256} << 20;

// The input's name for messages: the path, or "standard input" for "-".
std::string input_name(const MapOptions& m);

// `need_endpoints`: a map without start and goal is an error (planning, a
// JSON scenario); else a map alone is read with start/goal kNoCell.
// `optimal_length` (may be null) gets a Moving AI row's listed optimum.
std::string load_map(const MapOptions& m, bool need_endpoints, Scenario& out, double* optimal_length);

}  // namespace mpso_host
