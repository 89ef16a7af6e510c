#include "cli_options.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

namespace mpso_host {
namespace {

// Whole string must be a decimal number in [lo, hi]: "12x", "", "-" and "1e3" are refused.
bool parse_long(const std::string& s, long lo, long hi, long& out) {
  if (s.empty() || s.size() > 18) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1U : 0U;
  if (i == s.size()) return false;
  for (std::size_t k = i; k < s.size(); ++k) {
    if (s[k] < '0' || s[k] > '9') return false;
  }
  errno = 0;
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  if (errno != 0 || v < lo || v > hi) return false;
  out = static_cast<long>(v);
  return true;
}

}  // namespace

const char* cli_usage() {
  return "usage: mpso-plan SCENARIO [--seed S] [--preset paper|tuned|plain-pso] [--json] [--svg FILE]\n"
         "                 [--particles N] [--waypoints N] [--max-iterations N] [--clearance K]\n"
         "                 [--scen FILE.3dscen --index K]\n"
         "SCENARIO is a JSON scenario or a Moving AI .3dmap (which needs --scen and --index).\n"
         "The tuned preset traces its guide routes on every world; a route with more turning points than\n"
         "--waypoints raises the waypoint count, up to this build's waypoint capacity.\n"
         "Exit status: 0 path found, 2 bad input, 3 no path (no_path, unreachable or route_over_capacity).\n";
}

std::string parse_cli(int argc, char** argv, CliOptions& out) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_inline_value = false;
    if (arg.rfind("--", 0) == 0) {
      const std::size_t eq = arg.find('=');
      if (eq != std::string::npos) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_inline_value = true;
      }
    }
    const auto take_value = [&](std::string& v) -> std::string {
      if (has_inline_value) {
        v = value;
        return {};
      }
      if (i + 1 >= argc) return "option " + arg + " needs a value";
      v = argv[++i];
      return {};
    };
    const auto take_number = [&](long lo, long hi, long& v) -> std::string {
      std::string text;
      std::string e = take_value(text);
      if (!e.empty()) return e;
      if (!parse_long(text, lo, hi, v)) {
        std::string m = "option " + arg;
        m += ": \"" + text + "\" is not an integer in [";
        m += std::to_string(lo) + ", " + std::to_string(hi) + "]";
        return m;
      }
      return {};
    };
    const bool is_flag = arg == "--json" || arg == "--help" || arg == "-h";
    if (is_flag && has_inline_value) return "option " + arg + " takes no value";

    std::string e;
    if (arg == "--json") {
      out.json = true;
    } else if (arg == "--help" || arg == "-h") {
      out.help = true;
    } else if (arg == "--seed") {
      long v = 0;
      e = take_number(0, 4294967295L, v);
      out.seed = static_cast<std::uint32_t>(v);
    } else if (arg == "--preset") {
      e = take_value(out.preset);
      if (e.empty() && out.preset != "paper" && out.preset != "tuned" && out.preset != "plain-pso") {
        e = "option --preset: unknown preset \"" + out.preset + "\" (paper, tuned, plain-pso)";
      }
    } else if (arg == "--svg") {
      e = take_value(out.svg);
      if (e.empty() && out.svg.empty()) e = "option --svg needs a file name";
    } else if (arg == "--particles") {
      e = take_number(1, 65535, out.particles);
    } else if (arg == "--waypoints") {
      e = take_number(1, 65535, out.waypoints);
    } else if (arg == "--max-iterations") {
      e = take_number(1, 65535, out.max_iterations);
    } else if (arg == "--clearance") {
      e = take_number(0, 64, out.clearance);
    } else if (arg == "--scen") {
      e = take_value(out.scen);
    } else if (arg == "--index") {
      e = take_number(0, 100000000, out.index);
    } else if (arg.size() > 1 && arg[0] == '-') {
      e = "unknown option " + arg + " (see --help)";
    } else if (out.scenario.empty()) {
      out.scenario = arg;
    } else {
      e = "unexpected argument \"" + arg + "\": only one scenario file is taken";
    }
    if (!e.empty()) return e;
  }
  if (out.help) return {};
  if (out.scenario.empty()) return "no scenario file given (see --help)";
  if (out.scen.empty() != (out.index < 0)) return "--scen and --index go together";
  return {};
}

}  // namespace mpso_host
