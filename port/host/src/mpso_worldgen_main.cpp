// mpso-worldgen FAMILY EDGE SEED [OUT.json]
// Writes a generated world (worldgen.hpp) as a JSON scenario: to OUT.json,
// whole or not at all, or to stdout. Exit 0 written, 1 the output could not
// be written, 2 bad arguments or not enough memory (one line on stderr).
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "mpso_host/atomic_file.hpp"
#include "mpso_host/scenario.hpp"
#include "mpso_host/worldgen.hpp"

namespace {

namespace cli = mpso_host::cli;
constexpr const char* kTool = "mpso-worldgen";

int run(int argc, char** argv) {
  CLI::App app{"mpso-worldgen: writes a generated world (a seeded family of obstacle fields) as a JSON scenario",
               "mpso-worldgen"};
  app.set_version_flag("--version", mpso_host::cli::version_line("mpso-worldgen"), "Print the version and exit");
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.footer(
      "Exit status: 0 written, 1 the output (OUT.json or standard output) could not be written, 2 bad\n"
      "arguments or not enough memory.\n");
  std::vector<std::string> families;
  for (const char* f : mpso_host::kWorldFamilies) families.emplace_back(f);
  std::string family, out;
  int edge = 0;
  std::uint32_t seed = 0;
  app.add_option("FAMILY", family, "one of " + mpso_host::cli::join(families))
      ->type_name("NAME")
      ->required()
      ->check(mpso_host::cli::OneOf(families, "family"));
  app.add_option("EDGE", edge, "the world is EDGE^3 cells")
      ->type_name("INT")
      ->required()
      ->transform(mpso_host::cli::Integer(mpso_host::kWorldMinEdge, mpso_host::kWorldMaxEdge));
  app.add_option("SEED", seed, "random seed")
      ->type_name("S")
      ->required()
      ->transform(mpso_host::cli::Integer(0, 4294967295LL));
  app.add_option("OUT", out, "file to write (default, or '-': standard output)")->type_name("OUT.json");

  const mpso_host::cli::Parsed p = mpso_host::cli::parse(app, argc, argv, "output file");
  if (p.stop && p.exit_code == 0) {  // --help, --version; guarded_main checks that they arrived
    (void)std::fputs(p.text.c_str(), stdout);
    return cli::kExitOk;
  }
  if (p.stop) {
    cli::print_error(kTool, p.text);
    return cli::kExitBadInput;
  }
  mpso_host::Scenario world;
  const std::string e = mpso_host::generate_world(family, edge, seed, world);
  if (!e.empty()) {
    cli::print_error(kTool, e);
    return cli::kExitBadInput;
  }
  const std::string json = mpso_host::scenario_to_json(world);
  if (!out.empty() && out != "-") {
    const std::string we = mpso_host::write_file_atomic(out, json);
    if (we.empty()) return cli::kExitOk;
    cli::print_error(kTool, we);
    return cli::kExitOutputFailed;
  }
  (void)std::fputs(json.c_str(), stdout);  // checked by guarded_main
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return cli::guarded_main(kTool, run, argc, argv); }
