// mpso-convert INPUT -o OUTPUT: any world mpso-plan reads (JSON, Moving AI,
// OctoMap, with the same options) as a JSON scenario to inspect and edit, or
// a scenario as an OctoMap .bt (--help, from cli_options.cpp, has the
// conventions); INPUT "-" is a JSON scenario on standard input. The output is
// written to a temporary file beside it and renamed, so a failure leaves no
// partial file. Exit 0 written, 1 the output could not be written, 2 bad
// input or not enough memory (one line on stderr, nothing written).
#include <cstdio>
#include <exception>
#include <string>

#include "cli_options.hpp"
#include "cli_support.hpp"
#include "map_input.hpp"
#include "mpso_host/atomic_file.hpp"
#include "mpso_host/octomap.hpp"
#include "mpso_host/scenario.hpp"

namespace {

constexpr const char* kTool = "mpso-convert";
constexpr int kExitWritten = mpso_host::cli::kExitOk;
constexpr int kExitOutputFailed = mpso_host::cli::kExitOutputFailed;
constexpr int kExitBadInput = mpso_host::cli::kExitBadInput;

int fail(int code, const std::string& message) {
  mpso_host::cli::print_error(kTool, message);
  return code;
}

int run(int argc, char** argv) {
  mpso_host::ConvertOptions opt;
  const std::string cli_error = mpso_host::parse_convert_cli(argc, argv, opt);
  if (!cli_error.empty()) return fail(kExitBadInput, cli_error);
  if (!opt.print.empty()) {  // --help, --version; guarded_main checks that they arrived
    (void)std::fputs(opt.print.c_str(), stdout);
    return kExitWritten;
  }
  const bool to_json = mpso_host::has_suffix(opt.output, ".json");
  if (!to_json && !mpso_host::has_suffix(opt.output, ".bt")) {
    return fail(kExitBadInput, "output " + opt.output + ": name it NAME.json (scenario) or NAME.bt (OctoMap)");
  }
  if (to_json && opt.resolution > 0.0) return fail(kExitBadInput, "--resolution is for a .bt output only");

  // A JSON scenario must have start and goal; an octree holds occupancy only.
  mpso_host::Scenario s;
  const std::string e = mpso_host::load_map(opt.map, /*need_endpoints=*/to_json, s, nullptr);
  if (!e.empty()) return fail(kExitBadInput, e);

  std::string content;
  if (to_json) {
    content = mpso_host::scenario_to_json(s);
  } else {
    const double resolution = opt.resolution > 0.0 ? opt.resolution : s.frame.cell_size;
    if (!(resolution > 0.0)) {
      return fail(kExitBadInput,
                  mpso_host::input_name(opt.map) + " has no cell size: give the octree's --resolution (metres)");
    }
    const std::string oe = mpso_host::scenario_to_octomap(s, resolution, content);
    if (!oe.empty()) return fail(kExitBadInput, mpso_host::input_name(opt.map) + ": " + oe);
  }
  const std::string we = mpso_host::write_file_atomic(opt.output, content);
  if (!we.empty()) return fail(kExitOutputFailed, we);
  return kExitWritten;
}

}  // namespace

int main(int argc, char** argv) { return mpso_host::cli::guarded_main(kTool, run, argc, argv); }
